// SPDX-License-Identifier: Apache-2.0
// Golden images: the cube and bunny scenes at float18 and double, compared
// exactly with the PNGs in tests/golden/. The goldens are regression
// references made by this pipeline; independent_projection_test.cpp checks
// the geometry against GLM's own perspective. To remake them after a
// deliberate change, run the test with GFX_UPDATE_GOLDEN=1 (it then fails on
// purpose, so an update can never pass silently) and review the PNGs.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>

#include "gfx/output/png.h"
#include "scene_runner.h"

namespace gfx::test {
namespace {

struct GoldenCase {
  const char* scene;
  const char* config;
  numeric::Format format;
};

class GoldenTest : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(GoldenTest, FramesEqualGoldenExactly) {
  const GoldenCase& c = GetParam();
  const SceneRun run = run_scene(c.config, c.format);
  ASSERT_FALSE(run.frames.empty());
  const bool update = std::getenv("GFX_UPDATE_GOLDEN") != nullptr;
  for (std::size_t k = 0; k < run.frames.size(); ++k) {
    const std::string name =
        fmt::format("tests/golden/{}_{}_frame_{:04d}.png", c.scene, numeric::format_name(c.format), k);
    if (update) {
      output::write_png(source_path(name), run.frames[k]);
      ADD_FAILURE() << "golden rewritten: " << name << " (review it, then rerun without GFX_UPDATE_GOLDEN)";
      continue;
    }
    ASSERT_TRUE(std::filesystem::exists(source_path(name))) << name;
    const output::RgbImage golden = output::read_png(source_path(name));
    ASSERT_EQ(golden.width, run.frames[k].width) << name;
    ASSERT_EQ(golden.height, run.frames[k].height) << name;
    std::size_t differing = 0;
    for (std::size_t i = 0; i < golden.rgb.size(); i += 3)
      if (golden.rgb[i] != run.frames[k].rgb[i] || golden.rgb[i + 1] != run.frames[k].rgb[i + 1] ||
          golden.rgb[i + 2] != run.frames[k].rgb[i + 2])
        ++differing;
    EXPECT_EQ(differing, 0u) << name << ": pixels differing from the golden image";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, GoldenTest,
    ::testing::Values(GoldenCase{"cube", "configs/scenes/cube.yaml", numeric::Format::float18},
                      GoldenCase{"cube", "configs/scenes/cube.yaml", numeric::Format::float64},
                      GoldenCase{"bunny", "configs/scenes/bunny.yaml", numeric::Format::float18},
                      GoldenCase{"bunny", "configs/scenes/bunny.yaml", numeric::Format::float64}),
    [](const ::testing::TestParamInfo<GoldenCase>& i) {
      return std::string(i.param.scene) + "_" + std::string(numeric::format_name(i.param.format));
    });

}  // namespace
}  // namespace gfx::test
