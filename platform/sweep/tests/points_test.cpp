// SPDX-License-Identifier: Apache-2.0
// Point expansion: the cartesian product of the grid, zips advancing
// together, a fixed order and fixed ids.
#include <gtest/gtest.h>

#include "gfx/sweep/points.h"
#include "gfx/testing/source_dir.h"

namespace gfx::sweep {
namespace {

const std::string kBase = gfx::testing::source_dir() + "/configs/scenes/cube.yaml";

std::vector<std::string> rows(const std::vector<Point>& points) {
  std::vector<std::string> out;
  for (const Point& p : points) {
    std::string r = p.id;
    for (const auto& [k, v] : p.values) r += " " + k.substr(k.rfind('.') + 1) + "=" + v;
    out.push_back(r);
  }
  return out;
}

TEST(Points, GridIsTheCartesianProductFirstKeyOutermost) {
  const SweepFile s = parse_sweep("base: " + kBase + "\nmetrics: [frames_per_s]\n"
                                  "grid:\n  ip.clipper.ii_cycles: [1, 30]\n  platform.number_format: [float18, float32, double]\n",
                                  "s.yaml");
  EXPECT_EQ(rows(expand_points(s)),
            (std::vector<std::string>{"p000 ii_cycles=1 number_format=float18", "p001 ii_cycles=1 number_format=float32",
                                      "p002 ii_cycles=1 number_format=double", "p003 ii_cycles=30 number_format=float18",
                                      "p004 ii_cycles=30 number_format=float32", "p005 ii_cycles=30 number_format=double"}));
}

TEST(Points, ZipKeysAdvanceTogetherAndMultiplyWithTheGrid) {
  const SweepFile s = parse_sweep("base: " + kBase + "\nmetrics: [frames_per_s]\n"
                                  "grid:\n  ip.clipper.ii_cycles: [1, 30]\n"
                                  "zip:\n  ip.clipper.fifo_depth: [4, 16, 64]\n  ip.clipper.almost_full: [3, 14, 62]\n",
                                  "s.yaml");
  const std::vector<Point> points = expand_points(s);
  EXPECT_EQ(rows(points), (std::vector<std::string>{
                              "p000 ii_cycles=1 fifo_depth=4 almost_full=3", "p001 ii_cycles=1 fifo_depth=16 almost_full=14",
                              "p002 ii_cycles=1 fifo_depth=64 almost_full=62", "p003 ii_cycles=30 fifo_depth=4 almost_full=3",
                              "p004 ii_cycles=30 fifo_depth=16 almost_full=14",
                              "p005 ii_cycles=30 fifo_depth=64 almost_full=62"}));
  EXPECT_EQ(points[4].coords, (std::vector<std::size_t>{1, 1}));
}

TEST(Points, OverridesAreTheFixedSetThenThePointsValues) {
  const SweepFile s = parse_sweep("base: " + kBase + "\nmetrics: [frames_per_s]\n"
                                  "set: {platform.fidelity: lt, scene.camera.eye: [0, 0, 5]}\n"
                                  "grid:\n  platform.quantum_ns: [10, 1000]\n",
                                  "s.yaml");
  const std::vector<Point> points = expand_points(s);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[1].overrides(s), (std::vector<std::string>{"platform.fidelity=lt", "scene.camera.eye=[0, 0, 5]",
                                                               "platform.quantum_ns=1000"}));
}

TEST(Points, AStarSetsEveryMatchingKeyToOneValue) {
  const SweepFile s = parse_sweep("base: " + kBase + "\nmetrics: [frames_per_s]\n"
                                  "zip:\n  ip.*.fifo_depth: [2, 64]\n  ip.*.almost_full: [1, 62]\n",
                                  "s.yaml");
  const std::vector<Point> points = expand_points(s);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].values, (std::vector<std::pair<std::string, std::string>>{{"ip.*.fifo_depth", "2"},
                                                                                {"ip.*.almost_full", "1"}}));
  const std::vector<std::string> o = points[1].overrides(s);
  ASSERT_EQ(o.size(), 16u);  // 8 stages x 2 keys; not ip.zbt.words
  EXPECT_EQ(o.front(), "ip.input.fifo_depth=64");
  EXPECT_EQ(o[7], "ip.rasterizer.fifo_depth=64");
  EXPECT_EQ(o.back(), "ip.rasterizer.almost_full=62");
}

TEST(Points, NoSweptKeyIsOnePoint) {
  const SweepFile s = parse_sweep("base: " + kBase + "\nmetrics: [frames_per_s]\n", "s.yaml");
  const std::vector<Point> points = expand_points(s);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].id, "p000");
  EXPECT_TRUE(points[0].values.empty());
}

TEST(Points, IdsHaveOneWidthPerSweep) {
  EXPECT_EQ(point_id(7, 8), "p007");
  EXPECT_EQ(point_id(999, 1000), "p999");
  EXPECT_EQ(point_id(7, 1001), "p0007");
  EXPECT_EQ(point_id(12345, 20000), "p12345");
}

TEST(Points, SameFileSameOrder) {
  const std::string text = "base: " + kBase + "\nmetrics: [frames_per_s]\n"
                           "grid:\n  scene.frames: [1, 2, 3]\n  platform.clocks.sys_mhz: [50, 100]\n";
  EXPECT_EQ(rows(expand_points(parse_sweep(text, "a.yaml"))), rows(expand_points(parse_sweep(text, "b.yaml"))));
}

}  // namespace
}  // namespace gfx::sweep
