// SPDX-License-Identifier: Apache-2.0
// `vp run`: load the config and scene, build the scene program, run it at the
// configured fidelity, write one PNG per frame and stats.json.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <system_error>
#include <tuple>

#include <fmt/format.h>

#include "cli_checks.h"
#include "commands.h"
#include "log_option.h"
#include "progress.h"
#include "run_output.h"
#include "gfx/config/config.h"
#include "gfx/cpu/cpu_system.h"
#include "gfx/cpu/firmware.h"
#include "gfx/output/png.h"
#include "gfx/output/stats.h"
#include "gfx/program/elaboration_plan.h"
#include "gfx/program/scene_program.h"
#include "gfx/reference/reference_pipeline.h"
#include "gfx/scene/mesh.h"
#include "gfx/frame_buffer/rgb666.h"
#include "gfx/log/log.h"
#include "gfx/top/platform.h"

namespace gfx::vp {

namespace {

struct RunOptions {
  std::string config;
  std::vector<std::string> overrides;  // --set key=value
  std::string out_dir = "out";
  bool log_registers = false;  // --log-regs (= --log regs=debug)
  std::vector<std::string> log;  // --log LEVEL | MODULE=LEVEL, in order
  std::string vcd;             // --vcd FILE (cycle)
  std::string trace;           // --trace FILE.json (at, cycle)
  std::size_t trace_max_events = pipeline::TraceRecorder::kDefaultMaxEvents;
  std::string firmware;  // --firmware FILE: an RV32 ELF or a host .so
  int gdb_port = -1;     // --gdb PORT
  std::string trace_window;  // --trace-window START_US:END_US
  std::string trace_stages;  // --trace-stages LIST
};

output::RgbImage to_image(const top::DrawnFrame& f) {
  output::RgbImage img{f.width, f.height, {}};
  img.rgb.reserve(f.rgb666.size() * 3);
  for (std::uint32_t c : f.rgb666) {
    img.rgb.push_back(frame_buffer::expand6to8(frame_buffer::red6(c)));
    img.rgb.push_back(frame_buffer::expand6to8(frame_buffer::green6(c)));
    img.rgb.push_back(frame_buffer::expand6to8(frame_buffer::blue6(c)));
  }
  return img;
}

// The one line vp run ends with: what ran, how long in simulated time, how
// fast, what bounds it, what came out, where it went.
std::string summary(const output::RunStats& s, const std::string& out_dir) {
  std::string timing = "no simulated time";
  if (s.sim_time_ps > 0) {
    const double ns = s.sim_time_ns();
    const std::string t = ns >= 1e6 ? fmt::format("{:.3f} ms", ns * 1e-6) : fmt::format("{:.3f} us", ns * 1e-3);
    timing = fmt::format("{} simulated, {:.4g} frames/s", t, s.frames_per_s());
    if (!s.bounding_stage.empty())
      timing += fmt::format(", bound by {} (busy {:.1f} %)", s.bounding_stage, s.bounding_stage_busy_pct);
  }
  return fmt::format("vp: {} frame{} at {}/{}: {}; {} lines in, {} drawn, {} rejected, {} pixels; wrote {}/frame_*.png, "
                     "stats.json and config.yaml",
                     s.frames, s.frames == 1 ? "" : "s", s.fidelity, s.number_format, timing, s.lines_in, s.lines_drawn,
                     s.lines_rejected, s.pixels_written, out_dir);
}

// START_US:END_US of simulated time, either side may be empty ("100:" from
// 100 us to the end). "" if fine, else why not.
std::string parse_trace_window(const std::string& text, pipeline::TraceOptions& t) {
  if (text.empty()) return "";
  const std::size_t colon = text.find(':');
  const std::string bad = "expected START_US:END_US (microseconds of simulated time, START < END; either may be left "
                          "out: 100: or :250.5)";
  if (colon == std::string::npos || text.find(':', colon + 1) != std::string::npos) return bad;
  auto number = [](const std::string& s, double& out) {
    if (s.empty()) return true;
    if (s.find_first_not_of("0123456789.eE+") != std::string::npos) return false;
    char* end = nullptr;
    out = std::strtod(s.c_str(), &end);
    return *end == '\0' && std::isfinite(out);
  };
  double start = 0.0, end = std::numeric_limits<double>::infinity();
  if (!number(text.substr(0, colon), start) || !number(text.substr(colon + 1), end) || !(start < end)) return bad;
  t.window_start_us = start;
  t.window_end_us = end;
  return "";
}

// A comma-separated list of stages (and cpu, zbt). "" if fine, else why not.
std::string parse_trace_stages(const std::string& text, pipeline::TraceOptions& t) {
  if (text.empty()) return "";
  std::vector<std::string> known = config::stage_names();
  known.insert(known.end(), {"cpu", "zbt"});
  std::string names;
  for (const std::string& k : known) names += (names.empty() ? "" : ", ") + k;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    const std::string name = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (std::find(known.begin(), known.end(), name) == known.end())
      return fmt::format("no track \"{}\" (a comma-separated list of {})", name, names);
    t.stages.push_back(name);
    if (comma == std::string::npos) return "";
    start = comma + 1;
  }
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  if (!f) throw std::runtime_error(path + ": cannot write");
}

int run_command(const RunOptions& o) {
  if (o.log_registers) gfx::log::apply("regs=debug");
  if (!apply_log(o.log, "run")) return 2;
  config::Config cfg;
  program::SceneProgram prog;
  if (!load_config_and_scene(o.config, o.overrides, cfg, prog)) return 2;
  const config::Fidelity level = cfg.platform.fidelity;
  if (!o.vcd.empty() && level != config::Fidelity::cycle) {
    std::fprintf(stderr, "vp run: --vcd needs platform.fidelity=cycle (the handshake signals exist only there); it is %s\n",
                 config::fidelity_name(level).c_str());
    return 2;
  }
  if (!o.trace.empty() && level != config::Fidelity::at && level != config::Fidelity::cycle) {
    std::fprintf(stderr, "vp run: --trace needs platform.fidelity=at or cycle (a per-stage timeline); it is %s\n",
                 config::fidelity_name(level).c_str());
    return 2;
  }

  // No firmware runs at reference: the options that are about it are refused.
  if (level == config::Fidelity::reference) {
    for (const auto& [given, option, what] :
         {std::tuple{o.log_registers, "--log-regs", "there are no register accesses"},
          std::tuple{!o.firmware.empty(), "--firmware", "the reference pipeline draws the scene itself"},
          std::tuple{o.gdb_port >= 0, "--gdb", "there is nothing to debug"}})
      if (given) {
        std::fprintf(stderr, "vp run: %s needs platform.fidelity=lt, at or cycle (no firmware runs at reference: %s)\n",
                     option, what);
        return 2;
      }
  }
  // The firmware, checked before anything is written (an unreadable ELF, a
  // .so without main, ... are bad input).
  std::optional<cpu::FirmwareSpec> firmware;
  try {
    firmware = cpu::resolve_firmware(cfg, o.firmware);
    cpu::check_debuggable(*firmware, o.gdb_port);
  } catch (const config::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }

  pipeline::TraceOptions trace_options;
  trace_options.max_events = o.trace_max_events;
  if (o.trace.empty() && (!o.trace_window.empty() || !o.trace_stages.empty())) {
    std::fprintf(stderr, "vp run: %s needs --trace FILE.json\n",
                 o.trace_window.empty() ? "--trace-stages" : "--trace-window");
    return 2;
  }
  if (const std::string why = parse_trace_window(o.trace_window, trace_options); !why.empty()) {
    std::fprintf(stderr, "vp run: --trace-window %s: %s\n", o.trace_window.c_str(), why.c_str());
    return 2;
  }
  if (const std::string why = parse_trace_stages(o.trace_stages, trace_options); !why.empty()) {
    std::fprintf(stderr, "vp run: --trace-stages %s: %s\n", o.trace_stages.c_str(), why.c_str());
    return 2;
  }

  // Ctrl-C from here on: the run writes what it has and exits 130.
  if (level != config::Fidelity::reference) cpu::catch_sigint();

  // --out is command-line input: a folder that cannot be made or written is
  // bad input (exit 2), found before any simulation time is spent. A write
  // that fails later (a full disk) is exit 1.
  const bool out_existed = std::filesystem::exists(o.out_dir);
  if (const std::string why = prepare_out_dir(o.out_dir); !why.empty()) {
    std::fprintf(stderr, "vp run: --out %s: cannot create output directory: %s\n", o.out_dir.c_str(), why.c_str());
    return 2;
  }
  // The other files the run will write (they may be in DIR), checked before
  // it starts; a folder made just now goes again.
  for (const auto& [option, path] : {std::pair<const char*, std::string>{"--vcd", vcd_file(o.vcd)}, {"--trace", o.trace}}) {
    if (path.empty()) continue;
    if (const std::string why = cannot_write(path); !why.empty()) {
      std::fprintf(stderr, "vp run: %s %s: cannot write: %s\n", option, path.c_str(), why.c_str());
      std::error_code ec;
      if (!out_existed) std::filesystem::remove(o.out_dir, ec);  // only if empty
      return 2;
    }
  }
  remove_earlier_frames(o.out_dir);
  {
    config::Config effective = cfg;  // --firmware is part of what ran
    if (!o.firmware.empty()) effective.platform.cpu.firmware = std::filesystem::absolute(o.firmware).string();
    write_text((std::filesystem::path(o.out_dir) / "config.yaml").string(), effective_config_yaml(effective, o.overrides));
  }

  Progress progress(static_cast<int>(prog.frames.size()), prog.vertices_per_frame() * prog.frames.size());
  auto write_frame = [&](int k, const frame_buffer::FrameBuffer& fb) {
    output::write_png((std::filesystem::path(o.out_dir) / output::frame_file_name(k)).string(), fb.width(),
                      fb.height(), [&fb](int y, std::uint8_t* row) { fb.row_rgb888(y, row); });
    progress.frame_done(k + 1);
  };

  const auto t0 = std::chrono::steady_clock::now();
  output::RunStats stats;
  if (cfg.platform.fidelity == config::Fidelity::reference) {
    const program::ElaborationPlan plan = program::plan_elaboration(cfg, prog);
    stats = reference::run_reference(prog, cfg.platform.number_format, write_frame, plan);
    stats.extra["elaborate"] = std::string(config::elaborate_name(cfg.platform.elaborate));
    stats.extra["units_left_out"] = plan.left_out;
  } else {
    top::PlatformOptions po;
    po.vcd_path = o.vcd;
    po.trace_path = o.trace;
    po.trace = trace_options;
    po.on_progress = [&](std::uint64_t vertices) { progress.vertices(vertices); };
    po.firmware = firmware;
    po.gdb_port = o.gdb_port;
    // A timed display: what it showed, frame by frame (scanout_NNNN.png).
    if (cfg.display.mode == config::DisplayMode::timed)
      po.scan_out = [&](const dvi::CapturedFrame& f) {
        output::RgbImage img{static_cast<int>(f.width), static_cast<int>(f.height), {}};
        img.rgb.reserve(f.pixels.size() * 3);
        for (std::uint32_t c : f.pixels) {
          img.rgb.push_back(frame_buffer::expand6to8(frame_buffer::red6(c)));
          img.rgb.push_back(frame_buffer::expand6to8(frame_buffer::green6(c)));
          img.rgb.push_back(frame_buffer::expand6to8(frame_buffer::blue6(c)));
        }
        output::write_png(
            (std::filesystem::path(o.out_dir) / fmt::format("scanout_{:04d}.png", f.index)).string(), img);
      };
    top::PlatformRun run;
    try {
      run = top::run_platform(cfg, prog, po, [&](int k, const top::DrawnFrame& f) {
        output::write_png((std::filesystem::path(o.out_dir) / output::frame_file_name(k)).string(), to_image(f));
        progress.frame_done(k + 1);
      });
    } catch (const config::InputError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return 2;
    }
    if (run.exit_status != 0) {
      // Cut short or failed: what it did so far, then one line.
      run.stats.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      add_run_facts(run.stats, cfg, o.overrides);
      progress.end();
      output::write_stats((std::filesystem::path(o.out_dir) / "stats.json").string(), run.stats);
      std::fprintf(stderr, "vp: %s (%d frame(s) and stats.json written to %s)\n", run.message.c_str(),
                   run.stats.frames, o.out_dir.c_str());
      return run.exit_status;
    }
    stats = std::move(run.stats);
  }
  stats.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  add_run_facts(stats, cfg, o.overrides);

  const std::string stats_path = (std::filesystem::path(o.out_dir) / "stats.json").string();
  output::write_stats(stats_path, stats);
  progress.end();
  std::printf("%s\n", summary(stats, o.out_dir).c_str());
  return 0;
}

}  // namespace

Command register_run(CLI::App& app) {
  auto opts = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run the firmware on the platform; write frame PNGs and stats.json");
  add_config_options(cmd, opts->config, opts->overrides);
  add_out_option(cmd, opts->out_dir);
  cmd->add_flag("--log-regs", opts->log_registers,
                "Log every register access: time in ns, W/R, register, value (floats decoded); = --log regs=debug");
  add_log_option(cmd, opts->log);
  cmd->add_option("--firmware", opts->firmware,
                  "Run this firmware instead of the example: an RV32 ELF (instruction-set simulator) or a host .so "
                  "(firmware_stubs/build-firmware rv32|host)");
  cmd->add_option("--gdb", opts->gdb_port,
                  "RV32 firmware: wait for GDB on 127.0.0.1:PORT (0: any free port, printed) before the first "
                  "instruction")
      ->check(CLI::Range(0, 65535));
  cmd->add_option("--vcd", opts->vcd,
                  "fidelity cycle: write valid/ready, FIFO levels, ZBT grants and DVI syncs as VCD (FILE.vcd; "
                  "evaluates every clock edge)");
  cmd->add_option("--trace", opts->trace,
                  "fidelity at or cycle: write per-stage busy/stall intervals, FIFO levels, the CPU's bus accesses "
                  "and the ZBT's grants as Chrome trace-event JSON (open in Perfetto)");
  add_count_option(cmd, "--trace-max-events", opts->trace_max_events,
                   "--trace: stop recording after this many events (the file and stderr say it was cut)");
  cmd->add_option("--trace-window", opts->trace_window,
                  "--trace: only what overlaps START_US:END_US of simulated time (100:250, 100:, :250)");
  cmd->add_option("--trace-stages", opts->trace_stages,
                  "--trace: only these tracks, comma-separated: stages (their FIFOs too), cpu, zbt");
  cmd->footer(
      "Examples:\n"
      "  vp run configs/scenes/cube.yaml --out out/cube\n"
      "  vp run configs/scenes/bunny.yaml --set platform.fidelity=at --set 'ip.*.ii_cycles=1' --out out/bunny\n"
      "  vp run configs/scenes/teapot.yaml --set platform.fidelity=cycle --vcd out/teapot.vcd --trace out/teapot.json\n"
      "  vp run configs/scenes/cube.yaml --set platform.fidelity=cycle --log-regs --log cycle=debug\n"
      "The config keys (for the file and --set): vp keys [PATTERN]; configs/default.yaml sets every one.\n"
      "DIR gets frame_NNNN.png, stats.json (docs/stats.md names every field) and config.yaml (the effective config,\n"
      "which vp run takes back to repeat the run).");
  return Command{cmd, [opts] { return run_command(*opts); }};
}

}  // namespace gfx::vp
