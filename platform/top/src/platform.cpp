// SPDX-License-Identifier: Apache-2.0
#include "gfx/top/platform.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <vector>

#include "gfx/cpu/cpu_system.h"
#include "gfx/log/log.h"
#include "gfx/register_bank/register_bank.h"
#include "trace_tracks.h"

namespace gfx::top {

pipeline::TimingLevel timing_level(config::Fidelity f) {
  switch (f) {
    case config::Fidelity::lt: return pipeline::TimingLevel::lt;
    case config::Fidelity::at: return pipeline::TimingLevel::at;
    case config::Fidelity::cycle: return pipeline::TimingLevel::cycle;
    case config::Fidelity::reference: break;
  }
  throw std::invalid_argument("the SystemC platform runs fidelity lt, at and cycle");
}

namespace {

std::uint64_t picoseconds(const sc_core::sc_time& t) {
  return static_cast<std::uint64_t>(std::llround(t / sc_core::sc_time(1, sc_core::SC_PS)));
}

template <class T>
PlatformRun run_format(const config::Config& cfg, const program::SceneProgram& program,
                            const PlatformOptions& options, const DrawnFrameSink& sink) {
  const pipeline::TimingLevel level = timing_level(cfg.platform.fidelity);
  const cpu::FirmwareSpec firmware = options.firmware ? *options.firmware : cpu::resolve_firmware(cfg, "");

  register_bank::BankOptions bank_opts;
  bank_opts.base = cfg.platform.register_base;

  // SystemC's own informational reports ("Info: (I703) tracing timescale
  // unit set") are not the user's business.
  gfx::log::take_systemc_reports();  // e.g. "stopped by user": level info of module systemc (--log systemc=info)

  std::unique_ptr<pipeline::TraceRecorder> trace;
  std::unique_ptr<CpuTrack> cpu_track;
  if (!options.trace_path.empty()) {
    pipeline::TraceOptions to = options.trace;
    for (const std::string& s : config::stage_names()) to.item_nouns.emplace(s, s == "rasterizer" ? "line" : "vertex");
    trace = std::make_unique<pipeline::TraceRecorder>(to);
    cpu_track = std::make_unique<CpuTrack>(
        *trace, sc_core::sc_time(1000.0 / cfg.platform.clocks.cpu_mhz, sc_core::SC_NS) *
                    static_cast<double>(cfg.platform.cpu.bus_cycles_per_access));
  }
  AcceleratorOptions accel_opts;
  accel_opts.trace = trace.get();
  accel_opts.cycle_skip_idle = cfg.platform.cycle_skip_idle;
  accel_opts.plan = cpu::elaboration_plan(firmware, cfg, program);
  accel_opts.on_scan_out = options.scan_out;
  Accelerator<T> accel("accelerator", cfg, level, accel_opts);
  register_bank::RegisterBank bank("register_bank", accel, bank_opts);
  // The CPU and its firmware (platform/cpu), bound to the bank's bus and irq.
  cpu::CpuSystemOptions cpu_opts;
  cpu_opts.timing = accel.fabric().temporally_decoupled() ? cpu::Timing::loosely_timed : cpu::Timing::strict;
  cpu_opts.gdb_port = options.gdb_port;
  cpu::CpuSystem cpu(cfg, firmware, program, bank, cpu_opts);
  cpu.cpu().set_posted_write(&register_bank::RegisterBank::post_vertex_write, &bank);

  int frame = 0;
  std::vector<std::uint64_t> frame_end_ps;
  accel.on_frame_drawn = [&](const DrawnFrame& f) {
    frame_end_ps.push_back(picoseconds(sc_core::sc_time_stamp()));
    if (sink) sink(frame, f);
    ++frame;
  };
  accel.on_frame_done = [&] { bank.notify_frame_done(); };
  if (cpu_track) bank.set_access_observer([&cpu_track](const register_bank::AccessRecord& a) { cpu_track->access(a); });
  if (options.on_progress)
    bank.set_access_counter(4096, [&accel, &options] { options.on_progress(accel.counters().vertices_in); });
  std::unique_ptr<ZbtTracks> zbt_tracks;
  if (trace) {
    zbt_tracks = std::make_unique<ZbtTracks>(*trace, accel.zbt().clock_period());
    accel.zbt().arbiter().set_grant_observer(
        [t = zbt_tracks.get()](zbt::Port p, zbt::Access a, std::uint64_t asked, std::uint64_t last, std::uint64_t n) {
          t->grant(p, a, asked, last, n);
        });
  }

  sc_core::sc_trace_file* vcd = nullptr;
  std::vector<std::unique_ptr<sc_core::sc_clock>> vcd_clocks;
  if (!options.vcd_path.empty()) {
    if (!accel.fabric().clocked())
      throw cfg.error_at("platform.fidelity", "--vcd needs fidelity cycle (the signals exist only at the cycle level)");
    std::string base = options.vcd_path;  // SystemC appends .vcd
    if (base.size() > 4 && base.compare(base.size() - 4, 4, ".vcd") == 0) base.resize(base.size() - 4);
    vcd = sc_core::sc_create_vcd_trace_file(base.c_str());
    vcd->set_time_unit(1, sc_core::SC_PS);
    accel.trace_vcd(vcd);
    // A clock a domain the run uses (clk.sys, clk.zbt, ...), high in the
    // first half of each period from time 0, as the stages' edges are.
    std::vector<std::string> domains{"cpu", "zbt"};
    for (const std::string& s : config::stage_names())
      if (std::find(domains.begin(), domains.end(), cfg.ip.stage(s).clock) == domains.end())
        domains.push_back(cfg.ip.stage(s).clock);
    if (cfg.display.mode == config::DisplayMode::timed && std::find(domains.begin(), domains.end(), "vga") == domains.end())
      domains.push_back("vga");
    for (const std::string& d : domains) {
      vcd_clocks.push_back(std::make_unique<sc_core::sc_clock>(
          ("clk_" + d).c_str(), sc_core::sc_time(1000.0 / cfg.platform.clocks.mhz(d), sc_core::SC_NS)));
      sc_core::sc_trace(vcd, *vcd_clocks.back(), "clk." + d);
    }
  }

  const cpu::RunOutcome outcome = cpu.run();
  accel.end_of_run();
  if (vcd) sc_core::sc_close_vcd_trace_file(vcd);
  if (trace) {
    zbt_tracks->flush();
    if (!trace->write(options.trace_path)) throw std::runtime_error(options.trace_path + ": cannot write the trace");
    if (trace->truncated())
      std::fprintf(stderr, "vp run: --trace %s: %s\n", options.trace_path.c_str(),
                   trace->cut_note(sc_core::sc_time_stamp().to_seconds() * 1e6).c_str());
  }

  output::RunStats stats;
  stats.fidelity = std::string(config::fidelity_name(cfg.platform.fidelity));
  stats.number_format = std::string(numeric::NumberFormat<T>::name);
  stats.timed = true;
  accel.fill_stats(stats);
  stats.frames = frame;
  stats.frame_end_ps = std::move(frame_end_ps);
  stats.sim_time_ps = picoseconds(sc_core::sc_time_stamp());
  // display.mode frame captures each finished frame (no scan-out, so no
  // underruns); timed fills dvi from the scan-out controller.
  if (!stats.dvi) stats.dvi = output::DviStats{static_cast<std::uint64_t>(frame), 0};
  stats.modules_elaborated.insert(stats.modules_elaborated.begin(), {"cpu", "register_bank"});
  stats.extra["display_mode"] = std::string(config::display_mode_name(cfg.display.mode));
  stats.extra["elaborate"] = std::string(config::elaborate_name(cfg.platform.elaborate));
  stats.extra["units_left_out"] = accel_opts.plan.left_out;
  cpu.fill_stats(stats);
  return PlatformRun{std::move(stats), outcome.exit_status, outcome.message};
}

}  // namespace

PlatformRun run_platform(const config::Config& cfg, const program::SceneProgram& program,
                              const PlatformOptions& options, const DrawnFrameSink& sink) {
  return numeric::dispatch_format(cfg.platform.number_format, [&](auto tag) {
    using T = typename decltype(tag)::type;
    return run_format<T>(cfg, program, options, sink);
  });
}

}  // namespace gfx::top
