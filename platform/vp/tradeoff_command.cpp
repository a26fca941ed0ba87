// SPDX-License-Identifier: Apache-2.0
// `vp tradeoff CONFIG [--out DIR]`: the config's scene at every fidelity level
// and every number format — what each costs (wall time) and what it gets
// wrong (frame time against `cycle`, pixels and endpoints against
// `reference` in double). Writes tradeoff.csv, tradeoff.md, tradeoff.png.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "child_run.h"
#include "cli_checks.h"
#include "commands.h"
#include "log_option.h"
#include "gfx/config/config.h"
#include "gfx/config/processor_keys.h"
#include "gfx/output/png.h"
#include "gfx/program/scene_program.h"
#include "gfx/reference/endpoint_error.h"
#include "gfx/scene/mesh.h"
#include "gfx/sweep/results.h"
#include "run_output.h"

namespace gfx::vp {

namespace {

namespace fs = std::filesystem;
using sweep::median;

struct TradeoffOptions {
  std::string config;
  std::vector<std::string> overrides;
  std::string out_dir = "out/tradeoff";
  int repeat = 3;
  std::vector<std::string> log;  // --log, given to every run (their lines: DIR/log.txt)
};

const std::vector<std::string> kLevels = {"reference", "lt", "at", "cycle"};
const std::vector<std::string> kFormats = {"float18", "float32", "double"};

struct TradeoffRow {
  std::string level, format;
  double wall_s = 0;  // median over repeats of the pipeline's wall time (stats.json wall_s)
  double sim_time_ns = 0;
  int frames = 0;
  std::uint64_t pixels_differing = 0;
  double max_endpoint_error_px = 0;
  fs::path dir;
};

std::uint64_t pixels_differing(const fs::path& a, const fs::path& b, int frames) {
  std::uint64_t n = 0;
  for (int k = 0; k < frames; ++k) {
    const auto x = output::read_png((a / output::frame_file_name(k)).string());
    const auto y = output::read_png((b / output::frame_file_name(k)).string());
    for (std::size_t i = 0; i + 2 < x.rgb.size() && i + 2 < y.rgb.size(); i += 3)
      n += x.rgb[i] != y.rgb[i] || x.rgb[i + 1] != y.rgb[i + 1] || x.rgb[i + 2] != y.rgb[i + 2];
  }
  return n;
}

std::string opt(const std::optional<double>& v, const char* f = "{:.3f}") {
  return v ? fmt::format(fmt::runtime(f), *v) : std::string();
}

int tradeoff(const TradeoffOptions& o) {
  if (!apply_log(o.log, "tradeoff")) return 2;
  config::Config cfg;
  program::SceneProgram prog;
  {  // the scene and the frames only: the processor's keys (which the reference level refuses) at their defaults
    std::vector<std::string> set = o.overrides;
    for (const std::string& d : config::processor_default_overrides()) set.push_back(d);
    if (!load_config_and_scene(o.config, set, cfg, prog)) return 2;
  }
  const fs::path out(o.out_dir);
  fs::create_directories(out / "runs");

  std::vector<TradeoffRow> rows;
  std::vector<std::string> absent;
  bool first_run = true;
  for (const auto& level : kLevels) {
    for (const auto& format : kFormats) {
      TradeoffRow r;
      r.level = level;
      r.format = format;
      r.dir = out / "runs" / (level + "_" + format);
      std::vector<double> walls;
      bool missing = false;
      for (int i = 0; i < std::max(1, o.repeat); ++i) {
        std::vector<std::string> args = {"run", o.config};
        for (const auto& s : o.overrides) args.insert(args.end(), {"--set", s});
        args.insert(args.end(), {"--set", "platform.fidelity=" + level, "--set", "platform.number_format=" + format,
                                 "--out", r.dir.string()});
        if (level == "reference")  // no processor there: platform.cpu.* at their defaults
          for (const std::string& d : config::processor_default_overrides()) args.insert(args.end(), {"--set", d});
        for (const std::string& a : log_args(o.log)) args.push_back(a);
        const ChildResult c = run_vp_child(args);
        keep_child_log(o.log, (out / "log.txt").string(), first_run, args, c.output);
        first_run = false;
        if (c.exit_status == 2 && c.output.find("not built") != std::string::npos) {
          missing = true;
          break;
        }
        if (c.exit_status != 0) {
          std::fprintf(stderr, "vp tradeoff: %s at %s/%s failed:\n%s", o.config.c_str(), level.c_str(),
                       format.c_str(), c.output.c_str());
          return 1;
        }
        std::ifstream f(r.dir / "stats.json");
        const auto j = nlohmann::json::parse(f);
        walls.push_back(j.at("wall_s").get<double>());
        r.sim_time_ns = j.at("sim_time_ns").get<double>();
        r.frames = j.at("frames").get<int>();
      }
      if (missing) {
        if (std::find(absent.begin(), absent.end(), level) == absent.end()) absent.push_back(level);
        continue;
      }
      r.wall_s = median(walls);
      rows.push_back(r);
    }
  }

  const auto find = [&](const std::string& level, const std::string& format) -> const TradeoffRow* {
    for (const auto& r : rows)
      if (r.level == level && r.format == format) return &r;
    return nullptr;
  };
  const TradeoffRow* gold = find("reference", "double");
  std::map<std::string, double> endpoint;
  for (const auto& format : kFormats) {
    numeric::Format f{};
    numeric::parse_format(format, f);
    endpoint[format] = reference::endpoint_error_vs_double(prog, f).max_px;
  }

  const double sys_mhz = cfg.platform.clocks.sys_mhz;
  std::ofstream csv(out / "tradeoff.csv");
  csv << "fidelity,number_format,wall_s,sim_time_ns,speed_ratio,frame_cycles,cycle_error_pct,pixels_differing,"
         "max_endpoint_error_px\n";
  std::ofstream md(out / "tradeoff.md");
  md << fmt::format("Scene `{}`, {} frame(s), {} repeat(s) a point (median wall time of the pipeline run).\n\n",
                    o.config, prog.frames.size(), o.repeat);
  md << "| fidelity | format | wall s | sim. time | speed ratio | frame cycles | error vs cycle | pixels differing | "
        "max endpoint error px |\n|---|---|---|---|---|---|---|---|---|\n";
  std::ofstream dat(out / "tradeoff.dat");
  for (auto& r : rows) {
    r.pixels_differing = gold ? pixels_differing(r.dir, gold->dir, r.frames) : 0;
    r.max_endpoint_error_px = endpoint[r.format];
    const bool timed = r.level != "reference";
    std::optional<double> speed, frame_cycles, error;
    if (timed && r.wall_s > 0) speed = r.sim_time_ns * 1e-9 / r.wall_s;
    if (timed && r.frames > 0) frame_cycles = r.sim_time_ns / r.frames * sys_mhz / 1000.0;
    if (const TradeoffRow* c = find("cycle", r.format); timed && c && c->sim_time_ns > 0)
      error = 100.0 * (r.sim_time_ns - c->sim_time_ns) / c->sim_time_ns;
    csv << fmt::format("{},{},{:.6f},{},{},{},{},{},{:.6f}\n", r.level, r.format, r.wall_s,
                       timed ? fmt::format("{:.1f}", r.sim_time_ns) : "", opt(speed, "{:.6f}"),
                       opt(frame_cycles, "{:.0f}"), opt(error, "{:.3f}"), r.pixels_differing, r.max_endpoint_error_px);
    md << fmt::format("| {} | {} | {:.3f} | {} | {} | {} | {} | {} | {:.3g} |\n", r.level, r.format, r.wall_s,
                      timed ? fmt::format("{:.3f} ms", r.sim_time_ns * 1e-6) : "-", opt(speed, "{:.4f}"),
                      opt(frame_cycles, "{:.0f}"), error ? fmt::format("{:+.2f} %", *error) : "-", r.pixels_differing,
                      r.max_endpoint_error_px);
  }
  // One data block a level (gnuplot `index`), a point a format.
  std::string levels_present;
  int blocks = 0;
  for (const auto& level : kLevels) {
    bool any = false;
    for (const auto& r : rows) {
      if (r.level != level) continue;
      std::optional<double> error;
      if (const TradeoffRow* c = find("cycle", r.format); level != "reference" && c && c->sim_time_ns > 0)
        error = 100.0 * std::fabs(r.sim_time_ns - c->sim_time_ns) / c->sim_time_ns;
      dat << fmt::format("\"{}\" {:.6f} {:.6f} {}\n", r.format, r.wall_s, error.value_or(0.0), r.pixels_differing);
      any = true;
    }
    if (any) {
      dat << "\n\n";
      levels_present += (blocks ? " " : "") + level;
      ++blocks;
    }
  }
  for (const auto& a : absent) md << fmt::format("\nLevel `{}` is not built in this vp; its rows are absent.\n", a);
  md << "\nspeed ratio = simulated seconds per wall second; error vs cycle = the frame time's signed error against "
        "`cycle` in the same format; pixels and endpoints are against `reference` in double (the timed levels draw "
        "bit-identical frames to `reference` in their format, so the endpoint error is the format's).\n";
  csv.close();
  md.close();
  dat.close();

  const fs::path gp = out / "tradeoff.gp";
  const std::string data = (out / "tradeoff.dat").string();
  std::ofstream(gp) << fmt::format(
      "set terminal pngcairo size 1100,450\nset output '{0}'\nset multiplot layout 1,2\n"
      "levels = '{1}'\nset logscale x\nset xlabel 'wall time of one run (s)'\nset grid\n"
      "set key top left\nset offsets 0, 0, graph 0.1, graph 0.05\n"
      "set ylabel '|frame time error vs cycle| (%)'\nset title 'timing accuracy (reference has no time)'\n"
      "plot for [i=0:{2}] '{3}' index i using 2:3 with points pt 7 ps 1.4 title word(levels, i+1), "
      "for [i=0:{2}] '{3}' index i using 2:3:1 with labels offset 0,0.8 font ',7' notitle\n"
      "set ylabel 'pixels differing from reference/double'\nset title 'pixel accuracy'\n"
      "plot for [i=0:{2}] '{3}' index i using 2:4 with points pt 7 ps 1.4 title word(levels, i+1), "
      "for [i=0:{2}] '{3}' index i using 2:4:1 with labels offset 0,0.8 font ',7' notitle\n"
      "unset multiplot\n",
      (out / "tradeoff.png").string(), levels_present, std::max(0, blocks - 1), data);
  if (std::system(fmt::format("gnuplot '{}' 2>/dev/null", gp.string()).c_str()) != 0)
    std::fprintf(stderr, "vp tradeoff: gnuplot failed; tradeoff.png not written\n");
  {
    std::ifstream table(out / "tradeoff.md");
    std::printf("%s\n", std::string(std::istreambuf_iterator<char>(table), {}).c_str());
  }
  std::printf("vp tradeoff: wrote %s, %s and %s\n", (out / "tradeoff.csv").c_str(), (out / "tradeoff.md").c_str(),
              (out / "tradeoff.png").c_str());
  return 0;
}

}  // namespace

Command register_tradeoff(CLI::App& app) {
  auto o = std::make_shared<TradeoffOptions>();
  CLI::App* cmd = app.add_subcommand("tradeoff", "Run the scene at every fidelity and number format: cost and error");
  add_config_options(cmd, o->config, o->overrides, "Override a config key for every run (repeatable)");
  add_out_option(cmd, o->out_dir);
  add_count_option(cmd, "--repeat", o->repeat, "Runs per point; the wall time is their median");
  add_log_option(cmd, o->log, "given to every run; what the runs print goes to DIR/log.txt");
  cmd->footer(
      "Example: vp tradeoff configs/scenes/bunny.yaml --repeat 3 --out out/tradeoff\n"
      "Runs every fidelity level x number format; prints the table and writes tradeoff.csv, .md and .png.\n"
      "The config keys (for the file and --set): vp keys [PATTERN].");
  return Command{cmd, [o] { return tradeoff(*o); }};
}

}  // namespace gfx::vp
