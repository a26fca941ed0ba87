// SPDX-License-Identifier: Apache-2.0
// Conservation on every reference run: every vertex and line in is counted
// out, drawn or rejected with a reason.
#include <gtest/gtest.h>

#include <string>

#include "scene_runner.h"

namespace gfx::test {
namespace {

void expect_conserved(const SceneRun& run) {
  const output::RunStats& s = run.stats;
  const std::uint64_t frames = run.program.frames.size();
  EXPECT_EQ(s.frames, static_cast<int>(frames));
  EXPECT_EQ(s.lines_in, frames * run.program.edges());
  EXPECT_EQ(s.vertices_in, 2 * s.lines_in) << "line list: two vertices a line";
  EXPECT_EQ(s.lines_in, s.lines_drawn + s.lines_rejected);
  std::uint64_t by_reason = 0;
  for (const auto& [reason, n] : s.lines_rejected_by_reason) {
    EXPECT_FALSE(reason.empty());
    EXPECT_GT(n, 0u) << reason;
    by_reason += n;
  }
  EXPECT_EQ(by_reason, s.lines_rejected);
  EXPECT_LE(s.lines_clipped, s.lines_drawn);
  EXPECT_GE(s.pixels_written, s.lines_drawn) << "every drawn line has at least one pixel";
  ASSERT_EQ(s.stages.size(), 8u);
  const auto find = [&](const char* n) -> const output::StageStats& {
    for (const auto& st : s.stages)
      if (st.name == n) return st;
    throw std::runtime_error(n);
  };
  EXPECT_EQ(find("input").items_in, s.vertices_in);
  EXPECT_EQ(find("world").items_out, s.vertices_in);
  EXPECT_EQ(find("view").items_out, s.vertices_in);
  EXPECT_EQ(find("clipper").items_in, s.vertices_in);
  EXPECT_EQ(find("clipper").items_out, 2 * s.lines_drawn) << "two endpoints a drawn line";
  EXPECT_EQ(find("float_to_int").items_out, s.lines_drawn);
  EXPECT_EQ(find("projection").items_in, 2 * s.lines_drawn);
  EXPECT_EQ(find("rasterizer").items_in, s.lines_drawn);
  EXPECT_EQ(find("rasterizer").items_out, s.pixels_written);
}

class ConservationTest : public ::testing::TestWithParam<std::tuple<std::string, numeric::Format>> {};

TEST_P(ConservationTest, EveryLineCountedOnce) {
  const auto& [config, format] = GetParam();
  expect_conserved(run_scene(config, format));
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, ConservationTest,
    ::testing::Combine(::testing::Values("configs/scenes/cube.yaml", "configs/scenes/bunny.yaml",
                                         "configs/scenes/teapot.yaml"),
                       ::testing::Values(numeric::Format::float18, numeric::Format::float32,
                                         numeric::Format::float64)));

// A camera inside the scene's extent: lines are clipped and rejected, and the
// books still balance.
TEST(ConservationTest, CameraInsideTheModelClipsAndRejects) {
  for (auto format : {numeric::Format::float18, numeric::Format::float32, numeric::Format::float64}) {
    const SceneRun run = run_scene("configs/scenes/cube.yaml", format,
                                   {"scene.camera.eye=[0.3,0.2,0.9]", "scene.camera.near=0.05",
                                    "scene.transform.scale=1.5"});
    expect_conserved(run);
    EXPECT_GT(run.stats.lines_clipped, 0u) << numeric::format_name(format);
    EXPECT_GT(run.stats.lines_rejected, 0u) << numeric::format_name(format);
  }
}

}  // namespace
}  // namespace gfx::test
