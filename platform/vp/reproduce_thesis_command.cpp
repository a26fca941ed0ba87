// SPDX-License-Identifier: Apache-2.0
// `vp reproduce-thesis [--config FILE] [--scene FILE] [--out DIR]`: the
// thesis's throughput figures (chapter 5) measured in simulation at fidelity
// cycle — each unit alone, back to back, at its own clock (child
// `vp unit-bench` runs: SystemC elaborates once per process) — and the
// integrated pipeline on the 70,000-triangle sphere at the top module's
// clock, beside the thesis's claims and the related work. Every measured
// figure comes from a run, so a latency or a clock changed in the config
// (or by --set) changes it. Writes DIR/thesis_table.csv and .md.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "child_run.h"
#include "cli_checks.h"
#include "commands.h"
#include "log_option.h"
#include "gfx/config/config.h"
#include "gfx/config/processor_keys.h"
#include "gfx/scene/mesh.h"
#include "gfx/sweep/metrics.h"

namespace gfx::vp {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kDefaultConfig = "configs/thesis_virtex5.yaml";
constexpr const char* kDefaultScene = "configs/scenes/sphere70k.yaml";

struct ReproduceOptions {
  std::string config;  // "" = kDefaultConfig, found by repo_file()
  std::string scene;   // "" = kDefaultScene
  std::vector<std::string> overrides;
  std::string out_dir = "out/thesis";
  std::size_t items = 10000;
  int fill_line_pixels = 320;
  bool skip_pipeline = false;
  std::vector<std::string> log;  // --log, given to every child run (their lines: DIR/log.txt)
};

// A child run that failed: its exit status (2 = bad input) and its output.
struct ChildFailed : std::runtime_error {
  int status;
  ChildFailed(int s, const std::string& what) : std::runtime_error(what), status(s) {}
};

json unit_bench(const ReproduceOptions& o, const std::string& stage, const std::vector<std::string>& extra,
                int line_pixels = 1) {
  std::vector<std::string> args = {"unit-bench", o.config, "--stage", stage, "--items", std::to_string(o.items),
                                   "--line-pixels", std::to_string(line_pixels)};
  for (const auto& s : o.overrides) args.insert(args.end(), {"--set", s});
  for (const auto& s : extra) args.insert(args.end(), {"--set", s});
  // The units alone have no processor: its keys at their defaults (the
  // config may be at reference, which refuses others).
  for (const std::string& d : config::processor_default_overrides()) args.insert(args.end(), {"--set", d});
  for (const std::string& a : log_args(o.log)) args.push_back(a);
  const ChildResult r = run_vp_child(args);
  keep_child_log(o.log, (fs::path(o.out_dir) / "log.txt").string(), false, args, r.output);
  if (r.exit_status != 0)
    throw ChildFailed(r.exit_status == 2 ? 2 : 1, "vp unit-bench --stage " + stage + " failed:\n" + r.output);
  const auto brace = r.output.rfind('{');
  if (brace == std::string::npos) throw ChildFailed(1, "vp unit-bench --stage " + stage + " printed no JSON");
  return json::parse(r.output.substr(brace));
}

struct ThesisRow {
  std::string unit;       // no commas: the CSV is not quoted
  double thesis = 0;      // 0: no figure in the thesis
  double measured = 0;
  std::string unit_of_measure;
  std::string how;        // the md table's last column
};

std::string mhz_text(double mhz) { return fmt::format("{:g} MHz", mhz); }

// 13430000 -> "13.43 M"; 26.76 -> "26.76".
std::string readable(double v) { return v >= 1e5 ? fmt::format("{:.4g} M", v * 1e-6) : fmt::format("{:.4g}", v); }

void write_tables(const fs::path& out, const std::vector<ThesisRow>& rows, const std::string& md_tail) {
  std::ofstream csv(out / "thesis_table.csv");
  csv << "unit,thesis_value,measured,unit_of_measure,rel_error\n";
  std::ofstream md(out / "thesis_table.md");
  md << "| unit | thesis | measured | unit of measure | rel. error | how |\n|---|---:|---:|---|---:|---|\n";
  for (const auto& r : rows) {
    const bool has = r.thesis > 0;
    const double rel = has ? (r.measured - r.thesis) / r.thesis : 0;
    csv << fmt::format("{},{},{:.6g},{},{}\n", r.unit, has ? fmt::format("{:.6g}", r.thesis) : "", r.measured,
                       r.unit_of_measure, has ? fmt::format("{:.4f}", rel) : "");
    md << fmt::format("| {} | {} | {} | {} | {} | {} |\n", r.unit, has ? readable(r.thesis) : "-", readable(r.measured), r.unit_of_measure, has ? fmt::format("{:+.1f} %", 100.0 * rel) : "-", r.how);
  }
  md << md_tail;
}

// A file of the repository named relative to its root: from the working
// directory if it is there, else beside the vp binary (build/vp ->
// build/..), else in the source tree vp was built from.
std::string repo_file(const std::string& relative) {
  if (fs::exists(relative)) return relative;
  const fs::path self = fs::path(self_path()).parent_path();
  for (const fs::path& root : {self.parent_path(), self, fs::path(source_dir())})
    if (fs::exists(root / relative)) return (root / relative).string();
  return relative;  // not found: load_config names it
}

// The integrated pipeline takes --config's timing: every stage's cycle
// counts and FIFO, the top module's and the ZBT's clocks. Each stage runs at
// the top module's clock (the units' own clocks are for the units alone).
std::vector<std::string> pipeline_timing(const config::Config& cfg) {
  std::vector<std::string> set = {fmt::format("platform.clocks.sys_mhz={}", cfg.platform.clocks.sys_mhz),
                                  fmt::format("platform.clocks.zbt_mhz={}", cfg.platform.clocks.zbt_mhz)};
  for (const std::string& name : config::stage_names()) {
    const config::StageConfig& t = cfg.ip.stage(name);
    // The keys of every stage, its clock, then the keys of some stages only.
    auto add = [&](bool every_stage) {
      for (const config::StageKey& k : config::stage_keys())
        if ((k.stages == config::StageSet::every_stage) == every_stage && config::stage_in(k.stages, name))
          set.push_back(fmt::format("ip.{}.{}={}", name, k.name, t.*k.member));
    };
    add(true);
    set.push_back(fmt::format("ip.{}.clock=sys", name));
    add(false);
  }
  return set;
}

int reproduce(ReproduceOptions o) {
  if (o.config.empty()) o.config = repo_file(kDefaultConfig);
  if (o.scene.empty()) o.scene = repo_file(kDefaultScene);
  std::vector<ThesisRow> rows;
  std::string md_tail;
  const fs::path out(o.out_dir);
  if (!apply_log(o.log, "reproduce-thesis")) return 2;
  if (!o.log.empty()) {  // DIR/log.txt anew: every child run appends to it
    fs::create_directories(out);
    std::ofstream(out / "log.txt", std::ios::trunc);
  }
  try {
    std::vector<std::string> set = o.overrides;  // the units' timing: the processor's keys at their defaults
    for (const std::string& d : config::processor_default_overrides()) set.push_back(d);
    const config::Config cfg = config::load_config(o.config, set);
    const auto& clocks = cfg.platform.clocks;

    // The thesis's transformation unit (26 cycles) is its multiplier (23)
    // behind a 3-cycle input FIFO: the multiplier alone is the world unit
    // with the FIFO's 3 cycles taken off.
    const config::StageConfig& world = cfg.ip.stage("world");
    const int mult_latency = std::max(1, world.latency_cycles - 3), mult_ii = std::max(1, world.ii_cycles - 3);
    const json mult = unit_bench(o, "world", {fmt::format("ip.world.latency_cycles={}", mult_latency),
                                              fmt::format("ip.world.ii_cycles={}", mult_ii)});
    rows.push_back({"matrix multiplier", 13.43e6, mult.at("items_per_second").get<double>(), "vertices/s",
                    fmt::format("world unit less its 3-cycle FIFO: {}, ii {} cycles",
                                mhz_text(mult.at("clock_mhz").get<double>()), mult_ii)});
    const json unit = unit_bench(o, "world", {});
    rows.push_back({"matrix transformation unit", 11.88e6, unit.at("items_per_second").get<double>(), "vertices/s",
                    fmt::format("world unit as configured: {}, ii {} cycles",
                                mhz_text(unit.at("clock_mhz").get<double>()), world.ii_cycles)});
    const json clip = unit_bench(o, "clipper", {});
    rows.push_back({"clipper", 5.87e6, clip.at("items_per_second").get<double>(), "vertices/s",
                    fmt::format("{}, ii {} cycles; accepted lines, two vertices each",
                                mhz_text(clip.at("clock_mhz").get<double>()), cfg.ip.stage("clipper").ii_cycles)});
    const config::StageConfig& ras = cfg.ip.stage("rasterizer");
    // The rasterizer alone (as synthesized alone in the thesis): its memory
    // at its own clock, so no clock crossing is charged to a line.
    const double raster_mhz = clocks.mhz(ras.clock);
    const json r1 = unit_bench(o, "rasterizer", {fmt::format("platform.clocks.zbt_mhz={}", raster_mhz)}, 1);
    rows.push_back({"rasterizer (one-pixel lines)", 17e6, r1.at("items_per_second").get<double>(), "lines/s",
                    fmt::format("{}, ZBT at the same clock; set-up {} cycles then {} a pixel",
                                mhz_text(r1.at("clock_mhz").get<double>()), ras.ii_cycles, ras.cycles_per_pixel)});
    const json rl = unit_bench(o, "rasterizer", {"ip.rasterizer.clock=sys"}, o.fill_line_pixels);
    rows.push_back({fmt::format("fill rate ({}-pixel lines)", o.fill_line_pixels), 100e6,
                    rl.at("pixels_per_second").get<double>(), "pixels/s",
                    fmt::format("rasterizer at the top module's {}, ZBT at {}; thesis: \"more than 100 M\"",
                                mhz_text(rl.at("clock_mhz").get<double>()), mhz_text(clocks.zbt_mhz))});

    fs::create_directories(out);
    if (!o.skip_pipeline) {
      // --config's timing, then --set (which wins), at fidelity cycle.
      std::vector<std::string> set = pipeline_timing(cfg);
      set.insert(set.end(), o.overrides.begin(), o.overrides.end());
      set.push_back("platform.fidelity=cycle");
      const config::Config scfg = config::load_config(o.scene, set);
      const double polygons_per_frame = static_cast<double>(scene::load_scene_mesh(scfg).faces);
      const fs::path run_dir = out / "pipeline";
      std::vector<std::string> args = {"run", o.scene, "--out", run_dir.string()};
      for (const auto& s : set) args.insert(args.end(), {"--set", s});
      for (const std::string& a : log_args(o.log)) args.push_back(a);
      const ChildResult r = run_vp_child(args);
      keep_child_log(o.log, (out / "log.txt").string(), false, args, r.output);
      if (r.exit_status != 0)
        throw ChildFailed(r.exit_status == 2 ? 2 : 1, "the pipeline run (vp run " + o.scene + ") failed:\n" + r.output);
      std::ifstream f(run_dir / "stats.json");
      const json s = json::parse(f);
      const double sim_s = s.at("sim_time_ns").get<double>() * 1e-9;
      const double frames = s.at("frames").get<double>();
      const auto b = sweep::bounding_unit(s, scfg);
      const std::string at = fmt::format("{} at cycle, top module at {}", o.scene, mhz_text(scfg.platform.clocks.sys_mhz));
      rows.push_back({"pipeline vertices", 0, s.at("vertices_in").get<double>() / sim_s, "vertices/s", at});
      rows.push_back({"pipeline polygons", 10e6, polygons_per_frame * frames / sim_s, "polygons/s",
                      fmt::format("{:.0f} polygons a frame; thesis: \"10 M polygons/s\"", polygons_per_frame)});
      rows.push_back({"pipeline frames", 30, frames / sim_s, "frames/s",
                      "related work: a 70,000-triangle bunny at 30 frames/s at 35 MHz"});
      md_tail = fmt::format(
          "\nIntegrated pipeline: {} frame(s) of {:.0f} polygons in {:.3f} ms simulated; the bounding stage is the "
          "**{}**, busy {:.1f} % of the simulated time.\n",
          frames, polygons_per_frame, sim_s * 1e3, b.name, sim_s > 0 ? 100.0 * b.busy_ns * 1e-9 / sim_s : 0.0);
      std::printf("bounding stage: %s\n", b.name.c_str());
    }
  } catch (const config::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const ChildFailed& e) {
    std::fprintf(stderr, "vp reproduce-thesis: %s\n", e.what());
    return e.status;
  }

  write_tables(out, rows, md_tail);
  for (const auto& r : rows)
    std::printf("%-30s %12.4g %s%s\n", r.unit.c_str(), r.measured, r.unit_of_measure.c_str(),
                r.thesis > 0 ? fmt::format("  (thesis {:.4g}, {:+.1f} %)", r.thesis,
                                           100.0 * (r.measured - r.thesis) / r.thesis).c_str()
                             : "");
  std::printf("vp reproduce-thesis: wrote %s and %s\n", (out / "thesis_table.csv").c_str(),
              (out / "thesis_table.md").c_str());
  return 0;
}

}  // namespace

Command register_reproduce_thesis(CLI::App& app) {
  auto o = std::make_shared<ReproduceOptions>();
  CLI::App* cmd = app.add_subcommand("reproduce-thesis", "The thesis's throughput figures measured at fidelity cycle");
  cmd->add_option("--config", o->config,
                  std::string("Platform config with the units' clocks and timings; the integrated pipeline takes "
                              "its cycle counts, FIFOs and sys/zbt clocks (default ") +
                      kDefaultConfig + ", found from any working directory)");
  cmd->add_option("--scene", o->scene,
                  std::string("Config whose scene the integrated pipeline draws (default ") + kDefaultScene + ")");
  cmd->add_option("--set", o->overrides, "Override a config key in every run: dotted.key=value (repeatable)");
  add_out_option(cmd, o->out_dir);
  add_count_option(cmd, "--items", o->items, "Items fed to each unit alone");
  add_count_option(cmd, "--fill-line-pixels", o->fill_line_pixels, "Line length of the fill-rate run");
  cmd->add_flag("--skip-pipeline", o->skip_pipeline, "Only the units alone");
  add_log_option(cmd, o->log, "given to every child run; what they print goes to DIR/log.txt");
  cmd->footer(
      "Example: vp reproduce-thesis --out out/thesis\n"
      "  vp reproduce-thesis --config my_timing.yaml     (the units and the pipeline run take its timing)\n"
      "The config keys (for the files and --set): vp keys [PATTERN].");
  return Command{cmd, [o] { return reproduce(*o); }};
}

}  // namespace gfx::vp
