// SPDX-License-Identifier: Apache-2.0
// Sweep files: what a valid one gives, and every validation error as one
// InputError naming the sweep file, the line and the key.
#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gfx/sweep/sweep_file.h"
#include "gfx/testing/source_dir.h"

namespace gfx::sweep {
namespace {

using ::testing::HasSubstr;

const std::string kBase = gfx::testing::source_dir() + "/configs/scenes/cube.yaml";
const std::string kFile = "sweeps/test.yaml";

// The head of a sweep file: base and metrics on lines 1 and 2.
std::string head() { return "base: " + kBase + "\nmetrics: [frames_per_s]\n"; }

config::InputError error_of(const std::string& text) {
  try {
    parse_sweep(text, kFile);
  } catch (const config::InputError& e) {
    return e;
  }
  return config::InputError("(no error)", 0, "", "");
}

TEST(SweepFile, ValidFileGivesDimensionsInFileOrder) {
  const SweepFile s = parse_sweep("base: ../configs/scenes/cube.yaml\n"
                                  "set: {platform.fidelity: lt}\n"
                                  "zip:\n"
                                  "  ip.clipper.fifo_depth: [4, 16]\n"
                                  "  ip.clipper.almost_full: [3, 14]\n"
                                  "grid:\n"
                                  "  ip.clipper.ii_cycles: [1, 30]\n"
                                  "  scene.camera.eye: [[0, 0, 4], [0, 0, 6]]\n"
                                  "metrics: [frames_per_s, stages.clipper.busy_cycles, bounding_stage]\n"
                                  "repeat: 3\n"
                                  "time_limit_s: 2.5\n"
                                  "timing_reference: at\n",
                                  gfx::testing::source_dir() + "/sweeps/x.yaml");
  EXPECT_EQ(s.base, gfx::testing::source_dir() + "/configs/scenes/cube.yaml");
  ASSERT_EQ(s.set.size(), 1u);
  EXPECT_EQ(s.set[0].key, "platform.fidelity");
  EXPECT_EQ(s.set[0].value, "lt");
  ASSERT_EQ(s.dimensions.size(), 3u);  // the zip group, then the grid's two keys
  EXPECT_TRUE(s.dimensions[0].zip);
  EXPECT_EQ(s.dimensions[0].keys.size(), 2u);
  EXPECT_EQ(s.swept_keys(), (std::vector<std::string>{"ip.clipper.fifo_depth", "ip.clipper.almost_full",
                                                      "ip.clipper.ii_cycles", "scene.camera.eye"}));
  EXPECT_EQ(s.dimensions[2].keys[0].values, (std::vector<std::string>{"[0, 0, 4]", "[0, 0, 6]"}));
  EXPECT_EQ(s.dimensions[1].keys[0].line, 7);
  EXPECT_EQ(s.metrics, (std::vector<std::string>{"frames_per_s", "stages.clipper.busy_cycles", "bounding_stage"}));
  EXPECT_EQ(s.repeat, 3);
  EXPECT_DOUBLE_EQ(s.time_limit_s, 2.5);
  EXPECT_EQ(s.timing_reference, "at");
}

struct Case {
  const char* name;
  std::string text;
  int line;
  std::string key;
  std::string message;  // a part of the message
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class SweepFileErrors : public ::testing::TestWithParam<Case> {};

TEST_P(SweepFileErrors, NameFileLineAndKey) {
  const Case& c = GetParam();
  const config::InputError e = error_of(c.text);
  EXPECT_EQ(e.file, kFile) << e.what();
  EXPECT_EQ(e.line, c.line) << e.what();
  EXPECT_EQ(e.key, c.key) << e.what();
  EXPECT_THAT(e.message, HasSubstr(c.message)) << e.what();
  EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(
    All, SweepFileErrors,
    ::testing::Values(
        Case{"unknown_top_key", head() + "gird:\n  ip.clipper.ii_cycles: [1]\n", 3, "gird", "unknown key"},
        Case{"key_not_in_schema", head() + "grid:\n  ip.clipper.ii_cycle: [1, 30]\n", 4, "ip.clipper.ii_cycle",
             "not a key of the base config's schema"},
        Case{"section_not_key", head() + "grid:\n  scene.camera: [1]\n", 4, "scene.camera", "a section"},
        Case{"fixed_key_not_in_schema", head() + "set:\n  platform.speed: 3\n", 4, "platform.speed",
             "not a key of the base config's schema"},
        Case{"star_matches_nothing", head() + "grid:\n  ip.*.pipelined: [1]\n", 4, "ip.*.pipelined",
             "matches no key"},
        Case{"star_overlaps", head() + "grid:\n  ip.clipper.fifo_depth: [64]\n  ip.*.fifo_depth: [16]\n", 5,
             "ip.*.fifo_depth", "sets ip.clipper.fifo_depth, which line 4 sets too"},
        Case{"star_rule", head() + "grid:\n  ip.*.fifo_depth: [16, 4]\n", 4, "ip.*.fifo_depth",
             "must not exceed"},
        Case{"empty_list", head() + "grid:\n  ip.clipper.ii_cycles: []\n", 4, "ip.clipper.ii_cycles",
             "empty list"},
        Case{"not_a_list", head() + "grid:\n  ip.clipper.ii_cycles: 30\n", 4, "ip.clipper.ii_cycles",
             "expected a list"},
        Case{"empty_grid", head() + "grid: {}\n", 3, "grid", "expected a mapping"},
        Case{"zip_unequal", head() + "zip:\n  ip.clipper.fifo_depth: [4, 16]\n  ip.clipper.almost_full: [3, 14, 2]\n",
             5, "ip.clipper.almost_full", "need one length"},
        Case{"zip_group_unequal", head() + "zip:\n  - {ip.view.ii_cycles: [1]}\n  - ip.world.ii_cycles: [1, 2]\n    ip.screen.ii_cycles: [1]\n",
             6, "ip.screen.ii_cycles", "need one length"},
        Case{"key_twice", head() + "grid:\n  ip.clipper.ii_cycles: [1]\nzip:\n  ip.clipper.ii_cycles: [30]\n", 6,
             "ip.clipper.ii_cycles", "set twice in the sweep (first at line 4)"},
        Case{"unknown_metric", "base: " + kBase + "\nmetrics:\n  - frames_per_s\n  - frame_per_s\n", 4, "frame_per_s",
             "did you mean frames_per_s"},
        Case{"unknown_stage_metric", "base: " + kBase + "\nmetrics: [stages.clippr.busy_cycles]\n", 2,
             "stages.clippr.busy_cycles", "did you mean stages.clipper.busy_cycles"},
        Case{"metric_section", "base: " + kBase + "\nmetrics: [stages.clipper]\n", 2, "stages.clipper",
             "a section of stats.json"},
        Case{"empty_metrics", "base: " + kBase + "\nmetrics: []\n", 2, "metrics", "empty list"},
        Case{"no_metrics", "base: " + kBase + "\n", 1, "metrics", "missing"},
        Case{"no_base", "metrics: [frames_per_s]\n", 1, "base", "missing"},
        Case{"base_missing_file", "metrics: [frames_per_s]\nbase: no/such.yaml\n", 2, "base", "cannot open"},
        Case{"wrong_type", head() + "grid:\n  ip.clipper.ii_cycles:\n    - 1\n    - fast\n", 6, "ip.clipper.ii_cycles",
             "expected an integer, got \"fast\" (point p001: ip.clipper.ii_cycles=fast)"},
        Case{"out_of_range", head() + "grid:\n  platform.clocks.sys_mhz: [100, -5]\n", 4, "platform.clocks.sys_mhz",
             "(point p001"},
        Case{"wrong_choice_fixed", head() + "set:\n  platform.fidelity: fast\n", 4, "platform.fidelity",
             "expected one of reference, lt, at, cycle"},
        Case{"rule_between_keys", head() + "grid:\n  ip.clipper.fifo_depth: [16, 2]\n", 4, "ip.clipper.fifo_depth",
             "must not exceed"},
        Case{"repeat_zero", head() + "repeat: 0\n", 3, "repeat", "expected an integer in [1, 1000]"},
        Case{"time_limit_negative", head() + "time_limit_s: -1\n", 3, "time_limit_s", "> 0"},
        Case{"timing_reference", head() + "timing_reference: exact\n", 3, "timing_reference", "one of lt, at, cycle"},
        Case{"duplicate_top", head() + "repeat: 2\nrepeat: 3\n", 4, "repeat", "duplicate key"},
        Case{"not_yaml", head() + "grid: [1, 2\n", 4, "", "not valid YAML"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(SweepFile, ErrorInTheBaseConfigNamesTheBaseConfig) {
  const std::string dir = ::testing::TempDir();
  const std::string base = (std::filesystem::path(dir) / "bad_base.yaml").lexically_normal().string();
  {
    FILE* f = std::fopen(base.c_str(), "w");
    std::fputs("platform:\n  fidelity: fast\n", f);
    std::fclose(f);
  }
  try {
    parse_sweep("base: " + base + "\nmetrics: [frames_per_s]\n", kFile);
    FAIL() << "no error";
  } catch (const config::InputError& e) {
    EXPECT_EQ(e.file, base);
    EXPECT_EQ(e.line, 2);
    EXPECT_EQ(e.key, "platform.fidelity");
  }
}

TEST(SweepFile, MissingFile) {
  try {
    load_sweep("/no/such/sweep.yaml");
    FAIL() << "no error";
  } catch (const config::InputError& e) {
    EXPECT_EQ(e.file, "/no/such/sweep.yaml");
    EXPECT_THAT(e.message, HasSubstr("cannot open sweep file"));
  }
}

}  // namespace
}  // namespace gfx::sweep
