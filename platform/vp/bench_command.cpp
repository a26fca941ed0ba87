// SPDX-License-Identifier: Apache-2.0
// `vp bench [--out DIR] [--repeat N] [--levels ...] [--formats ...] [--scenes ...]`:
// the standard scenes at every fidelity level that is built, in float18 and
// float32, each run a child `vp run` process (SystemC elaborates once per
// process), repeated; medians of the wall time, the speed ratio, simulated
// sys-clock cycles per wall second and frames per wall second, and the speed
// goals as ratios from this one run. Writes DIR/bench.json and DIR/bench.md.
// At the timed levels the example firmware runs on each processor of
// --isas (host code, and its RV32 build on the instruction-set simulator);
// the goal for the simulator is its wall time over the host firmware's on
// the 70,000-triangle sphere at lt. With the reference level, Mesa's softpipe
// draws each scene's edges too (vp-softpipe, when built): the reference's
// goals are its wall time and whole process time against the simulated
// frame, and softpipe's frame over its own.
//
// Which wall time: `wall_s` is the pipeline run as `vp run` measures it
// (stats.json: the fidelity level's run, i.e. elaboration, simulation and
// PNG writing, without loading the config and building the mesh, which every
// level shares); the goals use it. Each run also records the child process's
// own wall time (spawn to exit) and CPU time (user + system, from wait4),
// since other load on the machine stretches wall times but not CPU time.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bench_point.h"
#include "bench_util.h"
#include "child_run.h"
#include "softpipe_bench.h"
#include "commands.h"
#include "gfx/config/config.h"
#include "gfx/config/processor_keys.h"
#include "gfx/output/png.h"

namespace gfx::vp {

namespace {

using namespace bench_util;
using namespace bench_data;  // BenchOptions, Point, the reports (bench_point.h)

int bench(const BenchOptions& o) {
  static const std::vector<std::string> known_levels = {"reference", "lt", "at", "cycle"};
  static const std::vector<std::string> known_formats = {"float18", "float32", "double"};
  for (const auto& l : o.levels)
    if (std::find(known_levels.begin(), known_levels.end(), l) == known_levels.end()) {
      std::fprintf(stderr, "vp bench: --levels: unknown level '%s' (reference, lt, at, cycle)\n", l.c_str());
      return 2;
    }
  for (const auto& f : o.formats)
    if (std::find(known_formats.begin(), known_formats.end(), f) == known_formats.end()) {
      std::fprintf(stderr, "vp bench: --formats: unknown number format '%s' (float18, float32, double)\n", f.c_str());
      return 2;
    }
  for (const auto& i : o.isas)
    if (i != "host" && i != "rv32") {
      std::fprintf(stderr, "vp bench: --isas: unknown processor '%s' (host, rv32)\n", i.c_str());
      return 2;
    }
  if (o.repeat < 1) {
    std::fprintf(stderr, "vp bench: --repeat: must be at least 1\n");
    return 2;
  }

  const fs::path out(o.out_dir);
  std::vector<Point> points;
  std::map<std::string, fs::path> scene_config;
  std::map<std::string, double> scene_mhz;
  for (const auto& s : o.scenes) {
    const auto path = find_scene(s);
    if (!path) {
      std::fprintf(stderr, "vp bench: --scenes: no scene '%s' (configs/scenes/%s.yaml or a config path)\n", s.c_str(),
                   s.c_str());
      return 2;
    }
    try {
      std::vector<std::string> set = o.overrides;  // the clock only: the processor's keys at their defaults
      for (const std::string& d : config::processor_default_overrides()) set.push_back(d);
      scene_mhz[s] = config::load_config(path->string(), set).platform.clocks.sys_mhz;
    } catch (const config::InputError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return 2;
    }
    scene_config[s] = *path;
  }
  for (const auto& s : o.scenes)
    for (const auto& l : o.levels)
      for (const auto& f : o.formats)
        for (const auto& isa : o.isas) {
          if (l == "reference" && isa != o.isas.front()) continue;  // no processor at reference
          Point p;
          p.scene = s;
          p.level = l;
          p.format = f;
          p.isa = l == "reference" ? "-" : isa;
          p.config = scene_config[s];
          p.dir = out / "runs" / fs::path(s).stem() / (l + "_" + f + (isa == "rv32" && l != "reference" ? "_rv32" : ""));
          p.sys_mhz = scene_mhz[s];
          points.push_back(p);
        }
  fs::create_directories(out / "runs");

  Json machine;
  machine["nproc"] = static_cast<int>(std::thread::hardware_concurrency());
  machine["cpu_model"] = cpu_model();
  machine["date"] = utc_now();
  machine["load_average_start"] = load_average();
  machine["vp"] = self_path();

  // Repeats interleaved (every point once per pass), so a burst of other load
  // on the machine stretches all points alike instead of one.
  std::map<std::string, std::string> absent;  // level -> what vp run said
  const bool tty = isatty(fileno(stderr));
  const auto t_start = std::chrono::steady_clock::now();
  const std::size_t total = points.size() * static_cast<std::size_t>(o.repeat);
  std::size_t done = 0;
  for (int rep = 0; rep < o.repeat; ++rep) {
    for (auto& p : points) {
      ++done;
      if (absent.count(p.level) || !p.failure.empty()) continue;
      std::vector<std::string> args = {"run", p.config.string()};
      for (const auto& s : o.overrides) args.insert(args.end(), {"--set", s});
      args.insert(args.end(), {"--set", "platform.fidelity=" + p.level, "--set", "platform.number_format=" + p.format,
                               "--out", p.dir.string()});
      if (p.timed()) args.insert(args.end(), {"--set", "platform.cpu.isa=" + p.isa});
      else  // no processor at reference: platform.cpu.* at their defaults
        for (const std::string& d : config::processor_default_overrides()) args.insert(args.end(), {"--set", d});
      if (tty) {
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
        std::fprintf(stderr, "\rvp bench: run %zu/%zu (pass %d/%d) %s %s/%s, %.0f s so far          ", done, total,
                     rep + 1, o.repeat, p.scene.c_str(), p.level.c_str(), p.format.c_str(), el);
        std::fflush(stderr);
      }
      const ChildResult c = run_vp_child(args);
      if (c.exit_status == 2 && c.output.find("not built") != std::string::npos) {
        absent[p.level] = first_line(c.output);
        continue;
      }
      if (c.exit_status != 0) {
        p.failure = c.signal ? fmt::format("killed by signal {}", c.signal)
                             : fmt::format("exit {}: {}", c.exit_status, first_line(c.output));
        std::fprintf(stderr, "%svp bench: %s at %s/%s failed: %s\n", tty ? "\n" : "", p.scene.c_str(),
                     p.level.c_str(), p.format.c_str(), p.failure.c_str());
        continue;
      }
      std::ifstream f(p.dir / "stats.json");
      const auto j = nlohmann::json::parse(f);
      p.wall_s.push_back(j.at("wall_s").get<double>());
      p.process_wall_s.push_back(c.wall_s);
      p.process_cpu_s.push_back(c.cpu_s);
      p.sim_time_ns = j.at("sim_time_ns").get<double>();
      p.frames = j.at("frames").get<int>();
      p.lines_in = j.at("lines_in").get<std::uint64_t>();
      p.pixels_written = j.at("pixels_written").get<std::uint64_t>();
      p.max_rss_kb = std::max(p.max_rss_kb, c.max_rss_kb);
    }
    if (!tty)
      std::printf("vp bench: pass %d/%d done, %.0f s\n", rep + 1, o.repeat,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count());
    std::fflush(stdout);
  }
  if (tty) std::fputc('\n', stderr);
  // In the same run, for the reference level to beat: Mesa's softpipe.
  const bool with_reference = std::find(o.levels.begin(), o.levels.end(), "reference") != o.levels.end();
  const SoftpipeRuns softpipe =
      with_reference ? measure_softpipe(o.scenes, scene_config, o.overrides, o.repeat) : SoftpipeRuns{};
  machine["load_average_end"] = load_average();
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();

  // The point of a scene, level and format: with the host firmware (or at
  // reference, with none), or on `isa`.
  auto find = [&](const std::string& s, const std::string& l, const std::string& f,
                  const std::string& isa = "host") -> const Point* {
    for (const auto& p : points)
      if (p.scene == s && p.level == l && p.format == f && !p.wall_s.empty() &&
          (l == "reference" || p.isa == isa))
        return &p;
    return nullptr;
  };
  for (auto& p : points) {  // the pixels must not depend on the level
    const Point* ref = find(p.scene, "reference", p.format);
    if (!ref || p.wall_s.empty() || &p == ref) continue;
    bool eq = true;
    for (int k = 0; k < p.frames && eq; ++k)
      eq = same_file(p.dir / output::frame_file_name(k), ref->dir / output::frame_file_name(k));
    p.frames_equal_reference = eq;
  }

  // The speed goals (README, "Speed against accuracy"), per format.
  std::vector<Goal> goals;
  for (const auto& f : o.formats) {
    Goal g1 = make_goal("lt wall time / reference wall time", "x", "<=", 3.0, f);
    Goal g2 = make_goal("lt speed ratio on sphere70k", "sim s / wall s", ">=", 1.0, f);
    Goal g3 = make_goal("at speed ratio", "sim s / wall s", ">=", 0.1, f);
    Goal g4 = make_goal("cycle simulated sys-clock cycles per wall second", "cycles/s", ">=", 2e6, f);
    Goal g5 = make_goal("lt wall time on the RV32 ISS / with the host firmware on sphere70k", "x", "<=", 2.0, f);
    // The fast end of the ladder, on the sphere: at a third of cycle's cost or less.
    Goal g6 = make_goal("at speed ratio on sphere70k", "sim s / wall s", ">=", 0.15, f);
    Goal g7 = make_goal("at wall time / cycle wall time on sphere70k", "x", "<=", 1.0 / 3.0, f);
    for (const auto& s : o.scenes) {
      const Point* ref = find(s, "reference", f);
      const Point* lt = find(s, "lt", f);
      const Point* at = find(s, "at", f);
      const Point* cy = find(s, "cycle", f);
      const Point* iss = find(s, "lt", f, "rv32");
      const bool sphere = fs::path(s).stem() == "sphere70k";
      if (ref && lt) g1.set(s, lt->wall() / ref->wall(), lt->cpu() / ref->cpu());
      if (lt && sphere) g2.set(s, lt->speed_ratio(), lt->cpu_speed_ratio());
      if (at) g3.set(s, at->speed_ratio(), at->cpu_speed_ratio());
      if (cy) g4.set(s, cy->cycles_per_s(), cy->cycles_per_cpu_s());
      if (lt && iss && sphere) g5.set(s, iss->wall() / lt->wall(), iss->cpu() / lt->cpu());
      if (at && sphere) g6.set(s, at->speed_ratio(), at->cpu_speed_ratio());
      if (at && cy && sphere) g7.set(s, at->wall() / cy->wall(), at->cpu() / cy->cpu());
    }
    // The reference level against real time (the simulated frame of a timed
    // level in the same run) and against Mesa's softpipe (float32).
    Goal g8 = make_goal("reference wall time / simulated time", "x", "<=", f == "float18" ? 0.5 : 0.25, f);
    Goal g9 = make_goal("reference whole process wall time / simulated time", "x", "<=", 2.0, f);
    Goal g10 = make_goal("softpipe frame / reference frame", "x", ">=", 10.0, f);
    for (const auto& s : o.scenes) {
      const Point* ref = find(s, "reference", f);
      const Point* timed = nullptr;
      for (const char* l : {"cycle", "at", "lt"})
        if (!timed) timed = find(s, l, f);
      if (ref && timed && timed->sim_time_ns > 0) {
        const double sim_s = timed->sim_time_ns * 1e-9;
        g8.set(s, ref->wall() / sim_s, ref->cpu() / sim_s);
        g9.by_scene[s] = median(ref->process_wall_s) / sim_s;
      }
      const auto sp = softpipe.by_scene.find(s);
      if (ref && ref->frames > 0 && sp != softpipe.by_scene.end())
        g10.by_scene[s] = sp->second.at("frame_s").get<double>() / (ref->wall() / ref->frames);
    }
    if (!softpipe.note.empty()) g10.note = softpipe.note;
    for (Goal* g : {&g1, &g2, &g3, &g4, &g5, &g6, &g7, &g8, &g9, &g10}) {
      if (g == &g10 && f != "float32") continue;  // measured against float32
      for (const auto& [level, why] : absent)
        if ((g == &g1 && (level == "lt" || level == "reference")) || (g == &g2 && level == "lt") ||
            (g == &g3 && level == "at") || (g == &g4 && level == "cycle") || (g == &g5 && level == "lt") ||
            ((g == &g6 || g == &g7) && level == "at") || (g == &g7 && level == "cycle") ||
            ((g == &g8 || g == &g9 || g == &g10) && level == "reference"))
          g->note = fmt::format("`{}` not built", level);
      if (g->by_scene.empty() && g->note.empty()) g->note = "not measured in this run";
      goals.push_back(*g);
    }
  }

  // bench.json and bench.md (bench_report.cpp)
  const BenchReport report{o, points, goals, absent, softpipe, machine, total_s};
  write_bench_json(report, out / "bench.json");
  write_bench_md(report, out / "bench.md");

  std::printf("vp bench: %zu point(s), %d repeat(s); wrote %s and %s\n", points.size(), o.repeat,
              (out / "bench.json").string().c_str(), (out / "bench.md").string().c_str());
  for (const auto& p : points)
    if (!p.failure.empty()) return 1;
  return 0;
}

}  // namespace

Command register_bench(CLI::App& app) {
  auto opts = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "Wall time, speed ratio and the speed goals: standard scenes x fidelity levels x formats");
  cmd->add_option("--out", opts->out_dir, "Output directory (bench.json, bench.md, runs/)")->capture_default_str();
  cmd->add_option("--repeat", opts->repeat, "Runs a point (medians)")->capture_default_str();
  cmd->add_option("--levels", opts->levels, "Fidelity levels (absent ones are reported)")->capture_default_str();
  cmd->add_option("--formats", opts->formats, "Number formats")->capture_default_str();
  cmd->add_option("--scenes", opts->scenes, "Scenes: names in configs/scenes/ or config paths")->capture_default_str();
  cmd->add_option("--isas", opts->isas,
                  "Processors of the example firmware at the timed levels: host, rv32 (the instruction-set simulator)")
      ->capture_default_str();
  cmd->add_option("--set", opts->overrides, "Override a config key in every run: dotted.key=value (repeatable)");
  cmd->footer(
      "Example: vp bench --scenes cube bunny --levels lt at --repeat 3 --out out/bench\n"
      "Wall-clock time of each run (medians); the config keys for --set: vp keys [PATTERN].");
  return Command{cmd, [opts] { return bench(*opts); }};
}

}  // namespace gfx::vp
