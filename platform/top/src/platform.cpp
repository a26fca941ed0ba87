#include "gfx/top/platform.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <vector>

#include "draw_scene.h"
#include "gfx/cpu/cpu.h"
#include "gfx/register_bank/register_bank.h"
#include "gfx3d_regs.h"
#include "gfx3d_scene.h"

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

// The scene image the firmware reads (gfx3d_scene.h), over the program's data.
struct SceneImage {
  struct ObjectData {
    std::vector<float> positions;
    std::vector<std::uint32_t> edges, strip_starts, strip_indices;
  };
  std::vector<ObjectData> data;
  std::vector<gfx3d_object> objects;
  std::vector<std::vector<gfx3d_object_params>> object_params;  // per frame
  std::vector<gfx3d_frame_params> frames;
  std::vector<float> lines_2d;
  gfx3d_scene_image image{};

  explicit SceneImage(const program::SceneProgram& p) {
    auto copy = [](float (&dst)[4][4], const program::FloatRows& src) {
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) dst[r][c] = src[r][c];
    };
    data.resize(p.objects.size());
    for (std::size_t o = 0; o < p.objects.size(); ++o) {
      const program::SceneObject& so = p.objects[o];
      ObjectData& d = data[o];
      for (const auto& v : so.positions) d.positions.insert(d.positions.end(), {v.x, v.y, v.z});
      for (const auto& e : so.edges) d.edges.insert(d.edges.end(), {e[0], e[1]});
      d.strip_starts.push_back(0);
      for (const auto& strip : so.strips) {
        d.strip_indices.insert(d.strip_indices.end(), strip.begin(), strip.end());
        d.strip_starts.push_back(static_cast<std::uint32_t>(d.strip_indices.size()));
      }
      gfx3d_object ob{};
      ob.vertex_count = static_cast<std::uint32_t>(so.positions.size());
      ob.edge_count = static_cast<std::uint32_t>(so.edges.size());
      ob.positions = d.positions.data();
      ob.edges = d.edges.data();
      ob.strip_count = static_cast<std::uint32_t>(so.strips.size());
      ob.strip_starts = d.strip_starts.data();
      ob.strip_indices = d.strip_indices.data();
      objects.push_back(ob);
    }
    object_params.resize(p.frames.size());
    for (std::size_t k = 0; k < p.frames.size(); ++k) {
      const program::FrameSetup& f = p.frames[k];
      for (const program::ObjectSetup& os : f.objects) {
        gfx3d_object_params op{};
        copy(op.world, os.world);
        op.color = os.color;
        object_params[k].push_back(op);
      }
      gfx3d_frame_params fp{};
      if (!f.objects.empty()) {
        copy(fp.world, f.objects.front().world);
        fp.color = f.objects.front().color;
      }
      copy(fp.view, f.view);
      copy(fp.projection, f.projection);
      copy(fp.screen, f.screen);
      fp.background = f.background;
      switch (p.clip) {
        case program::ClipKind::parallel: fp.clip_volume = GFX3D_CLIP_PARALLEL; break;
        case program::ClipKind::perspective: fp.clip_volume = GFX3D_CLIP_PERSPECTIVE; break;
        case program::ClipKind::homogeneous: fp.clip_volume = GFX3D_CLIP_HOMOGENEOUS; break;
      }
      fp.clip_zmin = p.z_min;
      fp.color_2d = f.color_2d;
      fp.objects = object_params[k].data();
      frames.push_back(fp);
    }
    for (const auto& l : p.lines_2d) lines_2d.insert(lines_2d.end(), {l.x0, l.y0, l.x1, l.y1});
    image.line2d_count = static_cast<std::uint32_t>(p.lines_2d.size());
    image.lines_2d = lines_2d.data();
    image.frame_count = static_cast<std::uint32_t>(frames.size());
    image.normalize = p.normalize_projection ? GFX3D_CONTROL_NORM_PROJECTION : 0u;
    image.frames = frames.data();
    image.object_count = static_cast<std::uint32_t>(objects.size());
    image.objects = objects.data();
    image.line_strip = p.primitive == program::Primitive::line_strip ? 1u : 0u;
  }
};

template <class T>
output::RunStats run_format(const config::Config& cfg, const program::SceneProgram& program,
                            const PlatformOptions& options, const CapturedFrameSink& sink) {
  const pipeline::TimingLevel level = timing_level(cfg.platform.fidelity);
  const SceneImage scene(program);

  cpu::CpuOptions cpu_opts;
  cpu_opts.clock_mhz = cfg.platform.clocks.cpu_mhz;
  cpu_opts.bus_cycles_per_access = static_cast<unsigned>(cfg.platform.cpu.bus_cycles_per_access);
  cpu_opts.timing = level == pipeline::TimingLevel::lt ? cpu::Timing::loosely_timed : cpu::Timing::strict;
  cpu_opts.quantum = sc_core::sc_time(cfg.platform.quantum_ns, sc_core::SC_NS);
  cpu_opts.stop_when_done = true;

  register_bank::BankOptions bank_opts;
  bank_opts.base = cfg.platform.register_base;
  bank_opts.log_registers = options.log_registers;

  std::unique_ptr<pipeline::TraceRecorder> trace;
  if (!options.trace_path.empty()) {
    if (level == pipeline::TimingLevel::lt)
      throw cfg.error_at("platform.fidelity", "--trace needs fidelity at or cycle (lt moves batches, not a timeline)");
    trace = std::make_unique<pipeline::TraceRecorder>(options.trace_max_events);
  }
  AcceleratorOptions accel_opts;
  accel_opts.trace = trace.get();
  accel_opts.cycle_skip_idle = cfg.platform.cycle_skip_idle;
  accel_opts.plan = program::plan_elaboration(cfg, program);
  accel_opts.on_scan_out = options.scan_out;
  Accelerator<T> accel("accelerator", cfg, level, accel_opts);
  register_bank::RegisterBank bank("register_bank", accel, bank_opts);
  cpu::Cpu cpu("cpu", cpu_opts);
  sc_core::sc_signal<bool> irq("irq");
  cpu.bus.bind(bank.bus);
  bank.irq(irq);
  cpu.irq(irq);

  int frame = 0;
  std::vector<std::uint64_t> frame_end_ps;
  accel.on_frame_captured = [&](const CapturedFrame& f) {
    frame_end_ps.push_back(picoseconds(sc_core::sc_time_stamp()));
    if (sink) sink(frame, f);
    ++frame;
  };
  accel.on_frame_done = [&] { bank.notify_frame_done(); };
  if (options.on_progress) {
    std::uint64_t accesses = 0;
    bank.set_access_observer([&accel, &options, accesses](const register_bank::AccessRecord&) mutable {
      if (++accesses % 4096 == 0) options.on_progress(accel.counters().vertices_in);
    });
  }

  int firmware_status = -1;
  const std::uint32_t base = cfg.platform.register_base;
  cpu.load_firmware([&] {
    firmware_status = draw_scene(&scene.image, base, GFX3D_WAIT_IRQ);
    return firmware_status;
  });

  sc_core::sc_trace_file* vcd = nullptr;
  if (!options.vcd_path.empty()) {
    if (level != pipeline::TimingLevel::cycle)
      throw cfg.error_at("platform.fidelity", "--vcd needs fidelity cycle (the signals exist only at the cycle level)");
    std::string base = options.vcd_path;  // SystemC appends .vcd
    if (base.size() > 4 && base.compare(base.size() - 4, 4, ".vcd") == 0) base.resize(base.size() - 4);
    vcd = sc_core::sc_create_vcd_trace_file(base.c_str());
    vcd->set_time_unit(1, sc_core::SC_PS);
    accel.trace_vcd(vcd);
  }

  sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);  // e.g. "stopped by user"
  sc_core::sc_start();
  accel.end_of_run();
  if (vcd) sc_core::sc_close_vcd_trace_file(vcd);
  if (trace && !trace->write(options.trace_path))
    throw std::runtime_error(options.trace_path + ": cannot write the trace");
  if (firmware_status != 0)
    throw std::runtime_error("the firmware (draw_scene) returned " + std::to_string(firmware_status));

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
  const auto& cs = cpu.stats();
  stats.extra["cpu"] = {{"reads", cs.reads}, {"writes", cs.writes}, {"bus_errors", cs.bus_errors},
                        {"irq_waits", cs.irq_waits}, {"syncs", cs.syncs}};
  return stats;
}

}  // namespace

output::RunStats run_platform(const config::Config& cfg, const program::SceneProgram& program,
                              const PlatformOptions& options, const CapturedFrameSink& sink) {
  return numeric::dispatch_format(cfg.platform.number_format, [&](auto tag) {
    using T = typename decltype(tag)::type;
    return run_format<T>(cfg, program, options, sink);
  });
}

}  // namespace gfx::top
