// SPDX-License-Identifier: Apache-2.0
// `vp reproduce-thesis`: the table has the thesis's rows and the documented
// columns, the units' figures are what the configured clocks and cycles give
// (so they come from the runs, not from constants), and changing a clock or
// a latency in the config moves the measured value by as much. Small item
// counts and a 2,000-triangle sphere keep it fast (the default scene is the
// 70,000-triangle sphere).
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "vp_runner.h"

namespace gfx::test {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

struct Table {
  std::string header;
  std::map<std::string, std::vector<std::string>> rows;  // by unit
  std::vector<std::string> order;
};

Table read_table(const fs::path& csv_path) {
  std::stringstream csv(slurp(csv_path));
  Table t;
  std::getline(csv, t.header);
  std::string line;
  while (std::getline(csv, line)) {
    const auto c = split(line);
    EXPECT_EQ(c.size(), 5u) << line;
    if (c.empty()) continue;
    t.order.push_back(c[0]);
    t.rows[c[0]] = c;
  }
  return t;
}

double measured(const Table& t, const std::string& unit) {
  const auto it = t.rows.find(unit);
  if (it == t.rows.end()) {
    ADD_FAILURE() << "no row " << unit;
    return 0;
  }
  return std::stod(it->second.at(2));
}

std::string run(const fs::path& dir, const std::string& name, const std::string& extra) {
  const std::string args = fmt::format("reproduce-thesis --config '{}' --items 200 --out '{}' {}",
                                       repo_path("configs/thesis_virtex5.yaml"), (dir / name).string(), extra);
  const VpResult r = run_vp(args, dir);
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  return r.out;
}

class VpReproduceThesis : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(scratch_dir("reproduce_thesis"));
    std::ofstream(*dir_ / "sphere2k.yaml") << "scene:\n  model: sphere\n  model_params: {sphere: {triangles: 2000}}\n"
                                              "  frames: 1\n";
    base_ = new Table();
    run(*dir_, "base", fmt::format("--scene '{}'", (*dir_ / "sphere2k.yaml").string()));
    *base_ = read_table(*dir_ / "base" / "thesis_table.csv");
  }
  static void TearDownTestSuite() {
    delete base_;
    delete dir_;
  }
  static fs::path* dir_;
  static Table* base_;
};
fs::path* VpReproduceThesis::dir_ = nullptr;
Table* VpReproduceThesis::base_ = nullptr;

TEST_F(VpReproduceThesis, TableHasTheThesisRowsAndColumns) {
  const Table& t = *base_;
  EXPECT_EQ(t.header, "unit,thesis_value,measured,unit_of_measure,rel_error");
  const std::vector<std::string> units = {"matrix multiplier", "matrix transformation unit", "clipper",
                                          "rasterizer (one-pixel lines)", "fill rate (320-pixel lines)",
                                          "pipeline vertices", "pipeline polygons", "pipeline frames"};
  EXPECT_EQ(t.order, units);
  for (const auto& [unit, c] : t.rows) {
    EXPECT_GT(std::stod(c[2]), 0.0) << unit;
    if (!c[1].empty()) {
      const double thesis = std::stod(c[1]), m = std::stod(c[2]);
      EXPECT_NEAR(std::stod(c[4]), (m - thesis) / thesis, 1e-3) << unit;
    }
  }
  EXPECT_EQ(t.rows.at("clipper")[1], "5.87e+06");
  EXPECT_EQ(t.rows.at("clipper")[3], "vertices/s");
  EXPECT_EQ(t.rows.at("rasterizer (one-pixel lines)")[3], "lines/s");
  EXPECT_EQ(t.rows.at("pipeline vertices")[1], "") << "the thesis gives no figure";
  const std::string md = slurp(*dir_ / "base" / "thesis_table.md");
  EXPECT_NE(md.find("| clipper |"), std::string::npos) << md;
  EXPECT_NE(md.find("bounding stage is the **"), std::string::npos) << md;
}

TEST_F(VpReproduceThesis, UnitsAloneRunAtTheirClockAndCycles) {
  // Back to back with ii = latency: one item every ii cycles of the unit's clock.
  EXPECT_NEAR(measured(*base_, "matrix multiplier"), 309e6 / 23, 309e6 / 23 * 0.01);
  EXPECT_NEAR(measured(*base_, "matrix transformation unit"), 309e6 / 26, 309e6 / 26 * 0.01);
  EXPECT_NEAR(measured(*base_, "clipper"), 176e6 / 30, 176e6 / 30 * 0.01);
  // The model's rasterizer: 10 cycles of set-up, then one a pixel.
  EXPECT_NEAR(measured(*base_, "rasterizer (one-pixel lines)"), 170e6 / 11, 170e6 / 11 * 0.01);
  EXPECT_GT(measured(*base_, "fill rate (320-pixel lines)"), 100e6);
}

TEST_F(VpReproduceThesis, AClockOrALatencyInTheConfigMovesTheMeasuredValue) {
  run(*dir_, "changed",
      "--skip-pipeline --set platform.clocks.clipper_mhz=88 --set ip.world.latency_cycles=52 "
      "--set ip.world.ii_cycles=52 --set ip.rasterizer.latency_cycles=20 --set ip.rasterizer.ii_cycles=20");
  const Table c = read_table(*dir_ / "changed" / "thesis_table.csv");
  EXPECT_NEAR(measured(c, "clipper") / measured(*base_, "clipper"), 0.5, 0.005) << "half the clock";
  EXPECT_NEAR(measured(c, "matrix transformation unit") / measured(*base_, "matrix transformation unit"), 0.5, 0.005);
  EXPECT_NEAR(measured(c, "matrix multiplier") / measured(*base_, "matrix multiplier"), 23.0 / 49.0, 0.005);
  EXPECT_NEAR(measured(c, "rasterizer (one-pixel lines)") / measured(*base_, "rasterizer (one-pixel lines)"),
              11.0 / 21.0, 0.01);
  EXPECT_EQ(c.rows.count("pipeline frames"), 0u) << "--skip-pipeline";
}

TEST(VpReproduceThesisInput, ABadConfigKeyExitsTwo) {
  const auto dir = scratch_dir("reproduce_thesis_bad");
  const VpResult r = run_vp(fmt::format("reproduce-thesis --config '{}' --skip-pipeline --set ip.clipper.ii_cycles=x "
                                        "--out '{}'",
                                        repo_path("configs/thesis_virtex5.yaml"), (dir / "o").string()),
                            dir);
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("ip.clipper.ii_cycles"), std::string::npos) << r.err;
}

// The integrated pipeline follows --config: a 20-cycle clipper in the file
// (not by --set) speeds the clipper-bound sphere up, until the matrix units
// (26 cycles) bound it: about 30 / 26.
TEST_F(VpReproduceThesis, ThePipelineRowsFollowTheConfigFile) {
  std::string text = slurp(repo_path("configs/thesis_virtex5.yaml"));
  const std::string clipper = "clipper:    {clock: clipper, latency_cycles: 30, ii_cycles: 30}";
  ASSERT_NE(text.find(clipper), std::string::npos);
  text.replace(text.find(clipper), clipper.size(), "clipper:    {clock: clipper, latency_cycles: 20, ii_cycles: 20}");
  std::ofstream(*dir_ / "clipper20.yaml") << text;
  const VpResult r = run_vp(fmt::format("reproduce-thesis --config '{}' --scene '{}' --items 200 --out '{}'",
                                        (*dir_ / "clipper20.yaml").string(), (*dir_ / "sphere2k.yaml").string(),
                                        (*dir_ / "clipper20").string()),
                            *dir_);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const Table c = read_table(*dir_ / "clipper20" / "thesis_table.csv");
  const double ratio = measured(c, "pipeline frames") / measured(*base_, "pipeline frames");
  EXPECT_GT(ratio, 1.1) << "the file's clipper reaches the pipeline run";
  EXPECT_LT(ratio, 1.25);
  EXPECT_NEAR(measured(c, "clipper") / measured(*base_, "clipper"), 1.5, 0.01);
}

// Without --config and --scene, from a folder that is not the repository's
// root, the defaults are found (beside the vp binary's build folder).
TEST(VpReproduceThesisInput, DefaultsFoundFromAnyWorkingDirectory) {
  const auto dir = scratch_dir("reproduce_thesis_elsewhere");
  const VpResult r = run_vp(fmt::format("reproduce-thesis --skip-pipeline --items 100 --out '{}'", (dir / "o").string()),
                            dir);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const Table t = read_table(dir / "o" / "thesis_table.csv");
  EXPECT_NEAR(measured(t, "clipper"), 176e6 / 30, 176e6 / 30 * 0.01) << "configs/thesis_virtex5.yaml's clipper";
}

}  // namespace
}  // namespace gfx::test
