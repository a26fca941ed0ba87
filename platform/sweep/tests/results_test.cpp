// SPDX-License-Identifier: Apache-2.0
// results.csv: quoting, rows in point order, reading it back for --resume,
// point results as JSON for --merge, medians.
#include <filesystem>

#include <gtest/gtest.h>

#include "gfx/sweep/results.h"
#include "gfx/testing/source_dir.h"

namespace gfx::sweep {
namespace {

const std::string kBase = gfx::testing::source_dir() + "/configs/scenes/cube.yaml";

SweepFile sweep() {
  return parse_sweep("base: " + kBase + "\nmetrics: [frames_per_s, bounding_stage]\n"
                     "grid:\n  scene.camera.eye: [[0, 0, 4], [0, 0, 6]]\n  ip.clipper.ii_cycles: [1, 30]\n",
                     "s.yaml");
}

PointResult result_of(const Point& p, const std::string& status) {
  PointResult r;
  r.id = p.id;
  r.values = p.values;
  r.metrics = {{"frames_per_s", status == "ok" ? std::to_string(100 + p.index) : ""},
               {"bounding_stage", status == "ok" ? "world+view" : ""}};
  r.status = status;
  r.reason = status == "ok" ? "" : "exit status 2: cfg.yaml:3: scene.model: cannot open \"x, y\"";
  r.wall_runs = {0.3, 0.1, 0.2};
  r.wall_s = median(r.wall_runs);
  return r;
}

TEST(Results, CsvQuoting) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("[0, 0, 4]"), "\"[0, 0, 4]\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  const auto rows = parse_csv("a,\"b, c\",\"d \"\"e\"\"\"\r\n,x,\n");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"a", "b, c", "d \"e\""}));
  EXPECT_EQ(rows[1], (std::vector<std::string>{"", "x", ""}));
}

TEST(Results, RowsInPointOrderWithEveryColumn) {
  const SweepFile s = sweep();
  const std::vector<Point> points = expand_points(s);
  std::map<std::string, PointResult> results;
  for (auto it = points.rbegin(); it != points.rend(); ++it)  // finished in reverse order
    results[it->id] = result_of(*it, it->index == 2 ? "failed" : "ok");
  const auto rows = parse_csv(results_csv(s, points, results));
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"point", "scene.camera.eye", "ip.clipper.ii_cycles", "frames_per_s",
                                               "bounding_stage", "status", "reason", "point_wall_s"}));
  EXPECT_EQ(rows[1], (std::vector<std::string>{"p000", "[0, 0, 4]", "1", "100", "world+view", "ok", "", "0.200"}));
  EXPECT_EQ(rows[3][0], "p002");
  EXPECT_EQ(rows[3][5], "failed");
  EXPECT_EQ(rows[3][6], "exit status 2: cfg.yaml:3: scene.model: cannot open \"x, y\"");
  EXPECT_EQ(rows[4][0], "p003");
}

TEST(Results, ReadBackForResume) {
  const SweepFile s = sweep();
  const std::vector<Point> points = expand_points(s);
  std::map<std::string, PointResult> results;
  results[points[0].id] = result_of(points[0], "ok");
  results[points[3].id] = result_of(points[3], "failed");
  const std::string path = ::testing::TempDir() + "/results_test.csv";
  write_results_csv(path, s, points, results);
  const auto back = read_results_csv(path, s);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_TRUE(back.at("p000").ok());
  EXPECT_TRUE(back.at("p000").matches(s, points[0]));
  EXPECT_FALSE(back.at("p000").matches(s, points[1]));
  EXPECT_EQ(back.at("p000").metrics.at("frames_per_s"), "100");
  EXPECT_DOUBLE_EQ(back.at("p000").wall_s, 0.2);
  EXPECT_FALSE(back.at("p003").ok());
  // A sweep with another metric list: the old rows lack a column, so they do not match.
  const SweepFile more = parse_sweep("base: " + kBase + "\nmetrics: [frames_per_s, bounding_stage, sim_time_ns]\n"
                                     "grid:\n  scene.camera.eye: [[0, 0, 4], [0, 0, 6]]\n  ip.clipper.ii_cycles: [1, 30]\n",
                                     "s.yaml");
  EXPECT_FALSE(read_results_csv(path, more).at("p000").matches(more, points[0]));
  EXPECT_TRUE(read_results_csv(::testing::TempDir() + "/no_such.csv", s).empty());
}

TEST(Results, PointResultJsonRoundTrip) {
  const SweepFile s = sweep();
  const std::vector<Point> points = expand_points(s);
  const PointResult r = result_of(points[1], "ok");
  const std::string path = ::testing::TempDir() + "/result_test.json";
  write_point_result(path, r);
  const auto back = read_point_result(path);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->id, r.id);
  EXPECT_EQ(back->values, r.values);
  EXPECT_EQ(back->metrics, r.metrics);
  EXPECT_EQ(back->wall_runs, r.wall_runs);
  EXPECT_FALSE(read_point_result(::testing::TempDir() + "/no_such.json").has_value());
}

TEST(Results, Median) {
  EXPECT_DOUBLE_EQ(median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_DOUBLE_EQ(median({4.0, 1.0, 2.0, 3.0}), 2.5);
  EXPECT_DOUBLE_EQ(median({}), 0.0);
}

}  // namespace
}  // namespace gfx::sweep
