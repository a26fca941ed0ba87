// SPDX-License-Identifier: Apache-2.0
// `vp tradeoff`: one row per fidelity level and number format, with the
// columns the README names, and errors that can be checked: double frames
// equal reference/double, timed rows have a speed ratio, reference has none.
#include <gtest/gtest.h>

#include <sstream>

#include <fmt/format.h>

#include "vp_runner.h"

namespace gfx::test {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

TEST(VpTradeoff, WritesTheTableForEveryLevelAndFormat) {
  const auto dir = scratch_dir("tradeoff");
  const VpResult r = run_vp(fmt::format("tradeoff '{}' --repeat 1 --out '{}'", repo_path("configs/scenes/cube.yaml"),
                                        (dir / "t").string()),
                            dir);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  std::stringstream csv(slurp(dir / "t" / "tradeoff.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line,
            "fidelity,number_format,wall_s,sim_time_ns,speed_ratio,frame_cycles,cycle_error_pct,pixels_differing,"
            "max_endpoint_error_px");
  int rows = 0;
  bool saw_reference = false, saw_lt = false, saw_at = false;
  while (std::getline(csv, line)) {
    const auto c = split(line);
    ASSERT_EQ(c.size(), 9u) << line;
    ++rows;
    const bool reference = c[0] == "reference";
    saw_reference |= reference;
    saw_lt |= c[0] == "lt";
    saw_at |= c[0] == "at";
    EXPECT_GT(std::stod(c[2]), 0.0) << line;
    if (reference) {
      EXPECT_TRUE(c[3].empty() && c[4].empty() && c[5].empty()) << "reference has no time: " << line;
    } else {
      EXPECT_GT(std::stod(c[3]), 0.0) << line;
      EXPECT_GT(std::stod(c[4]), 0.0) << line;
      EXPECT_GT(std::stod(c[5]), 0.0) << line;
    }
    if (c[1] == "double") {
      EXPECT_EQ(c[7], "0") << "double frames equal reference/double at every level: " << line;
      EXPECT_EQ(std::stod(c[8]), 0.0) << line;
    }
  }
  EXPECT_TRUE(saw_reference && saw_lt && saw_at);
  EXPECT_EQ(rows % 3, 0) << "three formats a level";
  // The table is printed too, as tradeoff.md has it (a row a level and format).
  EXPECT_NE(r.out.find(slurp(dir / "t" / "tradeoff.md")), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| reference | float18 |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| at | double |"), std::string::npos) << r.out;
  EXPECT_GE(rows, 9);
  EXPECT_FALSE(slurp(dir / "t" / "tradeoff.md").empty());
  EXPECT_TRUE(std::filesystem::exists(dir / "t" / "tradeoff.png"));
}

}  // namespace
}  // namespace gfx::test
