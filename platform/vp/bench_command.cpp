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

#include "bench_util.h"
#include "child_run.h"
#include "softpipe_bench.h"
#include "commands.h"
#include "gfx/config/config.h"
#include "gfx/config/processor_keys.h"
#include "gfx/output/png.h"

namespace gfx::vp {

namespace {

namespace fs = std::filesystem;
using namespace bench_util;
using Json = nlohmann::ordered_json;

struct BenchOptions {
  std::string out_dir = "out/bench";
  int repeat = 5;
  std::vector<std::string> levels = {"reference", "lt", "at", "cycle"};
  std::vector<std::string> formats = {"float18", "float32"};
  std::vector<std::string> scenes = {"cube", "teapot", "bunny", "sphere70k"};
  std::vector<std::string> isas = {"host", "rv32"};  // platform.cpu.isa at the timed levels
  std::vector<std::string> overrides;  // --set, passed to every run
};

struct Point {
  std::string scene, level, format, isa = "host";
  fs::path config, dir;
  double sys_mhz = 0;
  std::vector<double> wall_s, process_wall_s, process_cpu_s;
  double sim_time_ns = 0;
  int frames = 0;
  std::uint64_t lines_in = 0, pixels_written = 0;
  long max_rss_kb = 0;
  std::string failure;  // non-empty: a run failed (first line of its output)
  std::optional<bool> frames_equal_reference;

  bool timed() const { return level != "reference"; }
  double wall() const { return median(wall_s); }
  double cpu() const { return median(process_cpu_s); }
  std::optional<double> speed_ratio() const {
    if (!timed() || wall() <= 0) return std::nullopt;
    return sim_time_ns * 1e-9 / wall();
  }
  std::optional<double> cycles_per_s() const {
    if (!timed() || wall() <= 0) return std::nullopt;
    return sim_time_ns * sys_mhz / 1000.0 / wall();
  }
  // Frames per wall-clock second of the run (not the simulated frames/s).
  std::optional<double> wall_frames_per_s() const {
    if (wall() <= 0) return std::nullopt;
    return frames / wall();
  }
};

Json opt_json(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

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
      if (ref && lt) {
        g1.by_scene[s] = lt->wall() / ref->wall();
        g1.by_scene_cpu[s] = lt->cpu() / ref->cpu();
      }
      if (lt && fs::path(s).stem() == "sphere70k") {
        g2.by_scene[s] = lt->speed_ratio();
        g2.by_scene_cpu[s] = lt->sim_time_ns * 1e-9 / lt->cpu();
      }
      if (at) {
        g3.by_scene[s] = at->speed_ratio();
        g3.by_scene_cpu[s] = at->sim_time_ns * 1e-9 / at->cpu();
      }
      if (cy) {
        g4.by_scene[s] = cy->cycles_per_s();
        g4.by_scene_cpu[s] = cy->sim_time_ns * cy->sys_mhz / 1000.0 / cy->cpu();
      }
      const Point* iss = find(s, "lt", f, "rv32");
      if (lt && iss && fs::path(s).stem() == "sphere70k") {
        g5.by_scene[s] = iss->wall() / lt->wall();
        g5.by_scene_cpu[s] = iss->cpu() / lt->cpu();
      }
      if (at && fs::path(s).stem() == "sphere70k") {
        g6.by_scene[s] = at->speed_ratio();
        g6.by_scene_cpu[s] = at->sim_time_ns * 1e-9 / at->cpu();
        if (cy) {
          g7.by_scene[s] = at->wall() / cy->wall();
          g7.by_scene_cpu[s] = at->cpu() / cy->cpu();
        }
      }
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
        g8.by_scene[s] = ref->wall() / sim_s;
        g8.by_scene_cpu[s] = ref->cpu() / sim_s;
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

  // bench.json
  Json j;
  j["machine"] = machine;
  j["repeat"] = o.repeat;
  j["total_s"] = total_s;
  j["overrides"] = o.overrides;
  j["wall_time"] =
      "wall_s: the pipeline run as vp run measures it (stats.json wall_s: elaboration, simulation and PNG writing; "
      "config and mesh loading excluded); the goals use it. process_wall_s: the child vp run process, spawn to exit; "
      "process_cpu_s: its user + system CPU time (robust against other load). Medians over the repeats.";
  Json absent_j = Json::array();
  for (const auto& [level, why] : absent) absent_j.push_back({{"level", level}, {"vp_run_said", why}});
  j["levels_absent"] = absent_j;
  Json results = Json::array();
  for (const auto& p : points) {
    if (absent.count(p.level)) continue;
    Json r;
    r["scene"] = p.scene;
    r["config"] = p.config.string();
    r["fidelity"] = p.level;
    r["number_format"] = p.format;
    r["cpu_isa"] = p.isa;
    if (!p.failure.empty()) r["failure"] = p.failure;
    r["runs"] = p.wall_s.size();
    r["frames"] = p.frames;
    r["lines_in"] = p.lines_in;
    r["pixels_written"] = p.pixels_written;
    r["sys_mhz"] = p.sys_mhz;
    r["wall_s"] = p.wall();
    r["process_wall_s"] = median(p.process_wall_s);
    r["process_cpu_s"] = p.cpu();
    r["sim_time_ns"] = p.sim_time_ns;
    r["speed_ratio"] = opt_json(p.speed_ratio());
    r["sim_cycles_per_s"] = opt_json(p.cycles_per_s());
    r["wall_frames_per_s"] = opt_json(p.wall_frames_per_s());
    r["max_rss_kb"] = p.max_rss_kb;
    r["frames_equal_reference"] = p.frames_equal_reference ? Json(*p.frames_equal_reference) : Json(nullptr);
    r["wall_s_runs"] = p.wall_s;
    r["process_wall_s_runs"] = p.process_wall_s;
    r["process_cpu_s_runs"] = p.process_cpu_s;
    results.push_back(r);
  }
  j["results"] = results;
  j["softpipe"] = softpipe.by_scene;
  if (!softpipe.note.empty()) j["softpipe_note"] = softpipe.note;
  Json goals_j = Json::array();
  for (const auto& g : goals) {
    Json gj;
    gj["goal"] = g.name;
    gj["number_format"] = g.format;
    gj["unit"] = g.unit;
    gj["target"] = Json(g.comparison + " " + sig3(g.target));
    Json by = Json::object(), by_cpu = Json::object();
    for (const auto& [s, v] : g.by_scene) by[s] = opt_json(v);
    for (const auto& [s, v] : g.by_scene_cpu) by_cpu[s] = opt_json(v);
    gj["by_scene"] = by;
    gj["by_scene_from_process_cpu"] = by_cpu;
    gj["worst"] = opt_json(g.worst());
    gj["met"] = g.met() ? Json(*g.met()) : Json(nullptr);
    if (!g.note.empty()) gj["note"] = g.note;
    goals_j.push_back(gj);
  }
  j["goals"] = goals_j;
  std::ofstream(out / "bench.json") << j.dump(2) << "\n";

  // bench.md
  std::ofstream md(out / "bench.md");
  md << fmt::format("Machine: {} x {}, {} (load average {} at the start, {} at the end). {} repeat(s) a point, "
                    "interleaved; medians; {:.0f} s in all.\n\n",
                    machine["nproc"].get<int>(), machine["cpu_model"].get<std::string>(),
                    machine["date"].get<std::string>(), machine["load_average_start"].get<std::string>(),
                    machine["load_average_end"].get<std::string>(), o.repeat, total_s);
  md << "| scene | fidelity | format | CPU | frames | wall s | process s | CPU s | sim. time ms | speed ratio | "
        "sim. Mcycles/s | frames per wall s | = reference |\n"
        "|---|---|---|---|--:|--:|--:|--:|--:|--:|--:|--:|:-:|\n";
  for (const auto& p : points) {
    if (absent.count(p.level)) continue;
    if (!p.failure.empty()) {
      md << fmt::format("| {} | {} | {} | {} | failed: {} |||||||||\n", p.scene, p.level, p.format, p.isa, p.failure);
      continue;
    }
    const auto cps = p.cycles_per_s();
    md << fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", p.scene, p.level,
                      p.format, p.isa, p.frames, sig3(p.wall()), sig3(median(p.process_wall_s)), sig3(p.cpu()),
                      p.timed() ? sig3(p.sim_time_ns * 1e-6) : "-", p.timed() ? sig3_opt(p.speed_ratio()) : "-",
                      p.timed() ? sig3_opt(cps ? std::optional<double>(*cps * 1e-6) : std::nullopt) : "-",
                      sig3_opt(p.wall_frames_per_s()),
                      p.frames_equal_reference ? (*p.frames_equal_reference ? "yes" : "**no**") : "-");
  }
  for (const auto& [level, why] : absent)
    md << fmt::format("\nLevel `{}` is absent: `vp run` said \"{}\".\n", level, why);
  if (!softpipe.by_scene.empty())
    md << "\nMesa drawing the same edges (vp-softpipe: OSMesa, GL_LINES; median frame: clear, draw, glFinish):\n\n"
          "| scene | renderer | lines | frame ms | reference float32 frame ms | softpipe / reference |\n"
          "|---|---|--:|--:|--:|--:|\n";
  for (const auto& [s, sp] : softpipe.by_scene) {
    const Point* ref = find(s, "reference", "float32");
    const double frame = sp.at("frame_s").get<double>();
    const double ref_frame = ref && ref->frames > 0 ? ref->wall() / ref->frames : 0;
    md << fmt::format("| {} | {} | {} | {} | {} | {} |\n", s, sp.at("renderer").get<std::string>(),
                      sp.at("lines").get<std::uint64_t>(), sig3(frame * 1e3), ref ? sig3(ref_frame * 1e3) : "-",
                      ref_frame > 0 ? sig3(frame / ref_frame) : "-");
  }
  if (!softpipe.note.empty()) md << "\nsoftpipe: " << softpipe.note << ".\n";

  md << "\nGoals, from the wall times above; in brackets the same from the child process's CPU time.\n\n"
        "| goal | format | target |";
  for (const auto& s : o.scenes) md << " " << s << " |";
  md << " met |\n|---|---|---|";
  for (std::size_t i = 0; i < o.scenes.size(); ++i) md << "--:|";
  md << ":-:|\n";
  for (const auto& g : goals) {
    const bool cycles = g.unit == "cycles/s";
    auto show = [&](const std::optional<double>& v) {
      return v ? (cycles ? sig3(*v * 1e-6) + " M" : sig3(*v)) : std::string("n/a");
    };
    md << fmt::format("| {} | {} | {} {} |", g.name, g.format, g.comparison,
                      cycles ? sig3(g.target * 1e-6) + " M" : sig3(g.target));
    for (const auto& s : o.scenes) {
      const auto it = g.by_scene.find(s);
      const auto ic = g.by_scene_cpu.find(s);
      if (it == g.by_scene.end()) {
        md << " |";
        continue;
      }
      md << " " << show(it->second);
      if (ic != g.by_scene_cpu.end() && ic->second) md << " (" << show(ic->second) << ")";
      md << " |";
    }
    const auto met = g.met();
    md << " " << (met ? (*met ? "yes" : "**no**") : "n/a" + (g.note.empty() ? "" : ": " + g.note)) << " |\n";
  }
  md << "\nCPU: the processor of the example firmware (host: host code; rv32: its RV32 build on the instruction-set "
        "simulator; - at reference, where no firmware runs). wall s: the pipeline run as `vp run` measures it (stats.json `wall_s`: elaboration, simulation, PNG "
        "writing; config and mesh loading excluded). process s / CPU s: the child `vp run` process's wall time and "
        "CPU time (user + system). speed ratio = simulated seconds per wall second; sim. Mcycles/s = simulated "
        "sys-clock cycles (sim. time x sys_mhz) per wall second; = reference: the frames are byte-identical to "
        "`reference`'s in the same format.\n";
  md.close();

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
