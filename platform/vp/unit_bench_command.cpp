// SPDX-License-Identifier: Apache-2.0
// `vp unit-bench CONFIG --stage S [--items N] [--line-pixels L] [--set k=v]...`
// (vp reproduce-thesis runs it in a child process a unit: one SystemC
// elaboration per process). Elaborates the one stage at fidelity
// cycle at its configured clock, feeds it back to back and prints its
// measured throughput as one JSON object on stdout.
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli_checks.h"
#include "commands.h"
#include "log_option.h"
#include "gfx/config/config.h"
#include "gfx/top/unit_bench.h"

namespace gfx::vp {

namespace {

struct UnitBenchOptions {
  std::string config;
  std::vector<std::string> overrides;
  std::string stage;
  std::size_t items = 10000;
  int line_pixels = 1;
  std::vector<std::string> log;  // --log
};

int unit_bench_command(const UnitBenchOptions& o) {
  if (!apply_log(o.log, "unit-bench")) return 2;
  top::UnitThroughput u;
  try {
    const config::Config cfg = config::load_config(o.config, o.overrides);
    u = top::measure_unit_alone(cfg, o.stage, o.items, o.line_pixels);
  } catch (const config::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  const nlohmann::json j = {{"stage", u.stage},
                            {"clock", u.clock},
                            {"clock_mhz", u.clock_mhz},
                            {"items", u.items},
                            {"results", u.results},
                            {"pixels", u.pixels},
                            {"line_pixels", o.line_pixels},
                            {"cycles", u.cycles},
                            {"sim_seconds", u.sim_seconds},
                            {"items_per_second", u.items_per_second()},
                            {"pixels_per_second", u.pixels_per_second()}};
  std::printf("%s\n", j.dump().c_str());
  return 0;
}

}  // namespace

Command register_unit_bench(CLI::App& app) {
  auto opts = std::make_shared<UnitBenchOptions>();
  CLI::App* cmd = app.add_subcommand("unit-bench", "One unit alone at fidelity cycle, back to back; JSON on stdout");
  add_config_options(cmd, opts->config, opts->overrides);
  cmd->add_option("--stage", opts->stage, "input, world, view, clipper, projection, screen, float_to_int, rasterizer")
      ->required();
  add_count_option(cmd, "--items", opts->items, "Tokens to feed (vertices; lines for the rasterizer)");
  add_count_option(cmd, "--line-pixels", opts->line_pixels, "rasterizer: pixels per line (1 = one-pixel lines)");
  add_log_option(cmd, opts->log, "on stderr (the JSON stays alone on stdout)");
  cmd->footer(
      "Example: vp unit-bench configs/thesis_virtex5.yaml --stage clipper --items 20000\n"
      "Prints the unit's throughput at its clock (items/s, pixels/s) as JSON; vp reproduce-thesis runs it a unit.\n"
      "The config keys: vp keys [PATTERN].");
  return Command{cmd, [opts] { return unit_bench_command(*opts); }};
}

}  // namespace gfx::vp
