// SPDX-License-Identifier: Apache-2.0
// `vp bench`'s two reports of one run: bench.json (every point, its runs and
// the goals) and bench.md (the same as tables).
#include <cstdio>
#include <fstream>

#include <fmt/format.h>

#include "bench_point.h"

namespace gfx::vp::bench_data {

using namespace bench_util;

namespace {

const Point* find_reference(const std::vector<Point>& points, const std::string& scene, const std::string& format) {
  for (const auto& p : points)
    if (p.scene == scene && p.level == "reference" && p.format == format && !p.wall_s.empty()) return &p;
  return nullptr;
}

}  // namespace

void write_bench_json(const BenchReport& r, const fs::path& file) {
  Json j;
  j["machine"] = r.machine;
  j["repeat"] = r.options.repeat;
  j["total_s"] = r.total_s;
  j["overrides"] = r.options.overrides;
  j["wall_time"] =
      "wall_s: the pipeline run as vp run measures it (stats.json wall_s: elaboration, simulation and PNG writing; "
      "config and mesh loading excluded); the goals use it. process_wall_s: the child vp run process, spawn to exit; "
      "process_cpu_s: its user + system CPU time (robust against other load). Medians over the repeats.";
  Json absent_j = Json::array();
  for (const auto& [level, why] : r.absent) absent_j.push_back({{"level", level}, {"vp_run_said", why}});
  j["levels_absent"] = absent_j;
  Json results = Json::array();
  for (const auto& p : r.points) {
    if (r.absent.count(p.level)) continue;
    Json row;
    row["scene"] = p.scene;
    row["config"] = p.config.string();
    row["fidelity"] = p.level;
    row["number_format"] = p.format;
    row["cpu_isa"] = p.isa;
    if (!p.failure.empty()) row["failure"] = p.failure;
    row["runs"] = p.wall_s.size();
    row["frames"] = p.frames;
    row["lines_in"] = p.lines_in;
    row["pixels_written"] = p.pixels_written;
    row["sys_mhz"] = p.sys_mhz;
    row["wall_s"] = p.wall();
    row["process_wall_s"] = median(p.process_wall_s);
    row["process_cpu_s"] = p.cpu();
    row["sim_time_ns"] = p.sim_time_ns;
    row["speed_ratio"] = opt_json(p.speed_ratio());
    row["sim_cycles_per_s"] = opt_json(p.cycles_per_s());
    row["wall_frames_per_s"] = opt_json(p.wall_frames_per_s());
    row["max_rss_kb"] = p.max_rss_kb;
    row["frames_equal_reference"] = p.frames_equal_reference ? Json(*p.frames_equal_reference) : Json(nullptr);
    row["wall_s_runs"] = p.wall_s;
    row["process_wall_s_runs"] = p.process_wall_s;
    row["process_cpu_s_runs"] = p.process_cpu_s;
    results.push_back(row);
  }
  j["results"] = results;
  j["softpipe"] = r.softpipe.by_scene;
  if (!r.softpipe.note.empty()) j["softpipe_note"] = r.softpipe.note;
  Json goals_j = Json::array();
  for (const auto& g : r.goals) {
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
  std::ofstream(file) << j.dump(2) << "\n";
}

void write_bench_md(const BenchReport& r, const fs::path& file) {
  const Json& machine = r.machine;
  std::ofstream md(file);
  md << fmt::format("Machine: {} x {}, {} (load average {} at the start, {} at the end). {} repeat(s) a point, "
                    "interleaved; medians; {:.0f} s in all.\n\n",
                    machine["nproc"].get<int>(), machine["cpu_model"].get<std::string>(),
                    machine["date"].get<std::string>(), machine["load_average_start"].get<std::string>(),
                    machine["load_average_end"].get<std::string>(), r.options.repeat, r.total_s);
  md << "| scene | fidelity | format | CPU | frames | wall s | process s | CPU s | sim. time ms | speed ratio | "
        "sim. Mcycles/s | frames per wall s | = reference |\n"
        "|---|---|---|---|--:|--:|--:|--:|--:|--:|--:|--:|:-:|\n";
  for (const auto& p : r.points) {
    if (r.absent.count(p.level)) continue;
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
  for (const auto& [level, why] : r.absent)
    md << fmt::format("\nLevel `{}` is absent: `vp run` said \"{}\".\n", level, why);
  if (!r.softpipe.by_scene.empty())
    md << "\nMesa drawing the same edges (vp-softpipe: OSMesa, GL_LINES; median frame: clear, draw, glFinish):\n\n"
          "| scene | renderer | lines | frame ms | reference float32 frame ms | softpipe / reference |\n"
          "|---|---|--:|--:|--:|--:|\n";
  for (const auto& [s, sp] : r.softpipe.by_scene) {
    const Point* ref = find_reference(r.points, s, "float32");
    const double frame = sp.at("frame_s").get<double>();
    const double ref_frame = ref && ref->frames > 0 ? ref->wall() / ref->frames : 0;
    md << fmt::format("| {} | {} | {} | {} | {} | {} |\n", s, sp.at("renderer").get<std::string>(),
                      sp.at("lines").get<std::uint64_t>(), sig3(frame * 1e3), ref ? sig3(ref_frame * 1e3) : "-",
                      ref_frame > 0 ? sig3(frame / ref_frame) : "-");
  }
  if (!r.softpipe.note.empty()) md << "\nsoftpipe: " << r.softpipe.note << ".\n";

  md << "\nGoals, from the wall times above; in brackets the same from the child process's CPU time.\n\n"
        "| goal | format | target |";
  for (const auto& s : r.options.scenes) md << " " << s << " |";
  md << " met |\n|---|---|---|";
  for (std::size_t i = 0; i < r.options.scenes.size(); ++i) md << "--:|";
  md << ":-:|\n";
  for (const auto& g : r.goals) {
    const bool cycles = g.unit == "cycles/s";
    auto show = [&](const std::optional<double>& v) {
      return v ? (cycles ? sig3(*v * 1e-6) + " M" : sig3(*v)) : std::string("n/a");
    };
    md << fmt::format("| {} | {} | {} {} |", g.name, g.format, g.comparison,
                      cycles ? sig3(g.target * 1e-6) + " M" : sig3(g.target));
    for (const auto& s : r.options.scenes) {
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
}

}  // namespace gfx::vp::bench_data
