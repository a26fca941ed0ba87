// SPDX-License-Identifier: Apache-2.0
// --log LEVEL | MODULE=LEVEL on every sub-command that runs the platform:
// checked before anything runs (exit 2, one line naming the command), then
// applied in unit-bench's own process (which logs nothing of its own yet) and passed to each child run of sweep,
// tradeoff and reproduce-thesis, whose log lines land beside their results.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include <fmt/format.h>

#include "vp_runner.h"

namespace gfx::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// The cycle engine's count line, which only --log cycle=debug prints.
const std::regex kCycleCounts("cycle: [1-9][0-9]* activations, [0-9]+ passes, [0-9]+ evaluations");

TEST(VpLog, ABadValueIsRefusedByEveryCommandBeforeItRuns) {
  const fs::path dir = scratch_dir("log_bad");
  const std::string cube = repo_path("configs/scenes/cube.yaml");
  const std::string sweep = repo_path("configs/sweeps/clipper_pipelining.yaml");
  for (const auto& [command, args] : std::vector<std::pair<std::string, std::string>>{
           {"run", fmt::format("'{}'", cube)},
           {"unit-bench", fmt::format("'{}' --stage clipper", cube)},
           {"sweep", fmt::format("'{}'", sweep)},
           {"tradeoff", fmt::format("'{}'", cube)},
           {"reproduce-thesis", "--skip-pipeline"}}) {
    const fs::path out = dir / command;
    const VpResult r = run_vp(fmt::format("{} {} --log loud --out '{}'", command, args, out.string()), dir);
    if (command == "unit-bench") {  // no --out
      const VpResult u = run_vp(fmt::format("{} {} --log gpu=debug", command, args), dir);
      EXPECT_EQ(u.status, 2) << u.err;
      EXPECT_EQ(without_sanitizer_note(u.err),
                "vp unit-bench: --log gpu=debug: 'gpu' is no module (regs, cpu, cycle, systemc)\n");
      continue;
    }
    EXPECT_EQ(r.status, 2) << command << ": " << r.err;
    EXPECT_EQ(without_sanitizer_note(r.err),
              fmt::format("vp {}: --log loud: 'loud' is no level (trace, debug, info, warn, error, off)\n", command));
    EXPECT_EQ(r.out, "") << command;
    EXPECT_FALSE(fs::exists(out / "results.csv") || fs::exists(out / "tradeoff.csv") ||
                 fs::exists(out / "thesis_table.csv"))
        << command << ": nothing ran";
  }
}

// The unit alone logs nothing of its own at any level today; --log is taken
// and the JSON stays alone on stdout (reproduce-thesis parses it).
TEST(VpLog, UnitBenchTakesItAndKeepsTheJsonAloneOnStdout) {
  const fs::path dir = scratch_dir("log_unit_bench");
  const VpResult r = run_vp(fmt::format("unit-bench '{}' --stage clipper --items 50 --log trace --log cycle=debug",
                                        repo_path("configs/scenes/cube.yaml")),
                            dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(count_lines(r.out), 1) << r.out;
  EXPECT_EQ(r.out.rfind('{', 0), 0u) << r.out;
}

TEST(VpLog, SweepGivesItToEveryPointsRunAndToWhatListPrints) {
  const fs::path dir = scratch_dir("log_sweep");
  const fs::path file = dir / "s.yaml";
  std::ofstream(file) << fmt::format(
      "base: {}\nset:\n  platform.fidelity: cycle\ngrid:\n  ip.clipper.ii_cycles: [1, 30]\nmetrics: [sim_time_ns]\n",
      repo_path("configs/scenes/cube.yaml"));
  const VpResult r = run_vp(fmt::format("sweep '{}' -j 1 --log cycle=debug --out '{}'", file.string(),
                                        (dir / "o").string()),
                            dir);
  ASSERT_EQ(r.status, 0) << r.err;
  int points = 0;
  for (const auto& e : fs::directory_iterator(dir / "o" / "points")) {
    ++points;
    const std::string err = slurp(e.path() / "stderr.txt");
    EXPECT_TRUE(std::regex_search(err, kCycleCounts)) << e.path() << ": " << err;
  }
  EXPECT_EQ(points, 2);
  const VpResult list = run_vp(fmt::format("sweep '{}' --list --log cycle=debug --log regs=warn --out '{}'",
                                           file.string(), (dir / "o").string()),
                               dir);
  ASSERT_EQ(list.status, 0) << list.err;
  EXPECT_EQ(count_lines(list.out), 2) << list.out;
  for (std::size_t at = 0, n = 0; n < 2; ++n, at = list.out.find('\n', at) + 1)
    EXPECT_THAT(list.out.substr(at, list.out.find('\n', at) - at), HasSubstr("--log cycle=debug --log regs=warn"));
}

TEST(VpLog, TradeoffKeepsEveryRunsLinesInLogTxt) {
  const fs::path dir = scratch_dir("log_tradeoff");
  const VpResult r = run_vp(fmt::format("tradeoff '{}' --repeat 1 --log cycle=debug --out '{}'",
                                        repo_path("configs/scenes/cube.yaml"), (dir / "t").string()),
                            dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(std::regex_search(r.err, kCycleCounts)) << "the runs' lines are in log.txt: " << r.err;
  const std::string log = slurp(dir / "t" / "log.txt");
  std::size_t runs = 0;
  for (std::size_t at = log.find("== vp run "); at != std::string::npos; at = log.find("== vp run ", at + 1)) ++runs;
  EXPECT_EQ(runs, 12u) << "4 levels x 3 formats: " << log;
  std::size_t counts = 0;
  for (std::sregex_iterator it(log.begin(), log.end(), kCycleCounts), end; it != end; ++it) ++counts;
  EXPECT_EQ(counts, 3u) << "one a cycle-level run (three formats): " << log;
  EXPECT_THAT(log, HasSubstr("--log cycle=debug"));
}

TEST(VpLog, ReproduceThesisKeepsTheUnitRunsLinesInLogTxt) {
  const fs::path dir = scratch_dir("log_thesis");
  const VpResult r = run_vp(fmt::format("reproduce-thesis --skip-pipeline --items 50 --fill-line-pixels 4 "
                                        "--log cycle=debug --out '{}'",
                                        (dir / "t").string()),
                            dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string log = slurp(dir / "t" / "log.txt");
  // One header a unit run (the multiplier, the world unit, the clipper, the
  // rasterizer twice), each with the --log it was given, then what it printed.
  std::size_t runs = 0;
  for (std::size_t at = log.find("== vp unit-bench "); at != std::string::npos;
       at = log.find("== vp unit-bench ", at + 1)) {
    ++runs;
    const std::string header = log.substr(at, log.find('\n', at) - at);
    EXPECT_THAT(header, HasSubstr("--log cycle=debug")) << header;
  }
  EXPECT_EQ(runs, 5u) << log;
  EXPECT_THAT(log, HasSubstr("--stage clipper"));
  EXPECT_THAT(log, HasSubstr("\"items_per_second\""));
}

}  // namespace
}  // namespace gfx::test
