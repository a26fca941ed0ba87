// SPDX-License-Identifier: Apache-2.0
// The scene program of a parallel projection and of 2D lines, and the
// elaboration plan: which units a scene needs, and the conservative check
// that lets `minimal` leave out the clipper. The reference run with the plan
// draws the frames of the full pipeline.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "gfx/config/config.h"
#include "gfx/program/elaboration_plan.h"
#include "gfx/program/scene_program.h"
#include "gfx/reference/reference_pipeline.h"
#include "gfx/scene/mesh.h"

namespace gfx::program {
namespace {

config::Config cube_config(const std::vector<std::string>& overrides) {
  config::Config c;
  std::vector<std::string> o = {"scene.model=cube", "scene.transform.rotate_deg=[30,45,0]",
                                "scene.transform.scale=0.8"};
  o.insert(o.end(), overrides.begin(), overrides.end());
  config::apply_overrides(c, o);
  return c;
}

SceneProgram program_of(const config::Config& c) { return build_program(c, scene::load_scene_mesh(c)); }

using Stages = std::vector<std::string>;
const Stages kAll = {"input", "world", "view", "clipper", "projection", "screen", "float_to_int", "rasterizer"};

TEST(ElaborationPlan, DefaultSceneElaboratesEveryUnit) {
  const config::Config c = cube_config({});
  EXPECT_EQ(plan_elaboration(c, program_of(c)).stages(), kAll);
}

TEST(ElaborationPlan, ParallelProjectionHasNoProjectionUnit) {
  const config::Config c = cube_config({"scene.camera.projection=parallel"});
  const SceneProgram p = program_of(c);
  EXPECT_EQ(p.clip, ClipKind::parallel);
  EXPECT_FALSE(p.normalize_projection);
  const ElaborationPlan plan = plan_elaboration(c, p);
  EXPECT_EQ(plan.stages(), (Stages{"input", "world", "view", "clipper", "screen", "float_to_int", "rasterizer"}));
  ASSERT_EQ(plan.left_out.size(), 1u);
  EXPECT_NE(plan.left_out[0].find("parallel"), std::string::npos);
  config::Config all = c;
  all.platform.elaborate = config::Elaborate::all;
  EXPECT_EQ(plan_elaboration(all, p).stages(), kAll);
}

TEST(ElaborationPlan, TwoDOnlySceneHasNoThreeDUnits) {
  config::Config c;
  config::apply_overrides(c, {"scene.lines_2d=[[0,0,10,10],[5,5,400,5]]"});
  const SceneProgram p = program_of(c);  // scene.model absent: no mesh
  EXPECT_FALSE(p.has_3d());
  ASSERT_EQ(p.lines_2d.size(), 2u);
  EXPECT_EQ(p.lines_2d[1].x1, 400.0f);
  EXPECT_EQ(plan_elaboration(c, p).stages(), (Stages{"input", "clipper", "float_to_int", "rasterizer"}));
  // A line leaves the window: minimal keeps the clipper.
  c.platform.elaborate = config::Elaborate::minimal;
  EXPECT_EQ(plan_elaboration(c, p).stages(), (Stages{"input", "clipper", "float_to_int", "rasterizer"}));
  config::apply_overrides(c, {"scene.lines_2d=[[0,0,320,240]]"});
  EXPECT_EQ(plan_elaboration(c, program_of(c)).stages(), (Stages{"input", "float_to_int", "rasterizer"}));
}

TEST(ElaborationPlan, ModelNoneWithoutLinesDrawsNothing) {
  config::Config c;
  config::apply_overrides(c, {"scene.model=none"});
  EXPECT_FALSE(program_of(c).has_3d());
}

TEST(ElaborationPlan, ClipperLeftOutOnlyWhenTheGeometryStaysInside) {
  // The cube at 4 units in a 45-degree frustum: inside, over a whole turn.
  EXPECT_TRUE(geometry_inside_volume(
      program_of(cube_config({"scene.frames=12", "scene.animation.rotate_deg_per_frame=[0,30,0]"}))));
  EXPECT_TRUE(geometry_inside_volume(program_of(cube_config({"scene.camera.projection=parallel"}))));
  // The camera inside the cube; the cube past the sides; the far plane cutting it.
  EXPECT_FALSE(geometry_inside_volume(program_of(cube_config({"scene.camera.eye=[0.3,0.2,0.9]", "scene.camera.near=0.05"}))));
  EXPECT_FALSE(geometry_inside_volume(program_of(cube_config({"scene.transform.translate=[1.1,0,0]"}))));
  EXPECT_FALSE(geometry_inside_volume(program_of(cube_config({"scene.camera.far=4.5"}))));
  // A bar inside the (wider than high) frustum in frame 0, across its top
  // and bottom once turned: over all frames, not inside.
  const std::vector<std::string> bar = {"scene.transform.rotate_deg=[0,0,0]", "scene.transform.scale=[1.9,0.2,0.2]"};
  EXPECT_TRUE(geometry_inside_volume(program_of(cube_config(bar))));
  std::vector<std::string> turning = bar;
  turning.insert(turning.end(), {"scene.frames=2", "scene.animation.rotate_deg_per_frame=[0,0,90]"});
  EXPECT_FALSE(geometry_inside_volume(program_of(cube_config(turning))));
  config::Config c = cube_config({"platform.elaborate=minimal"});
  EXPECT_EQ(plan_elaboration(c, program_of(c)).stages(),
            (Stages{"input", "world", "view", "projection", "screen", "float_to_int", "rasterizer"}));
}

// The reference with the plan's units only draws what the full pipeline draws.
TEST(ElaborationPlan, ReferenceFramesEqualWithAndWithoutTheUnitsLeftOut) {
  const std::vector<std::vector<std::string>> scenes = {
      {"scene.camera.projection=parallel", "scene.frames=3", "scene.animation.rotate_deg_per_frame=[10,25,0]"},
      {"scene.frames=3", "scene.animation.rotate_deg_per_frame=[10,25,0]"},
      {"scene.model=none", "scene.lines_2d=[[10,10,300,200],[-40,100,360,130],[160,-10,160,250],[500,0,600,10]]"}};
  for (const auto& overrides : scenes) {
    for (numeric::Format fmt : {numeric::Format::float18, numeric::Format::float32, numeric::Format::float64}) {
      config::Config c = cube_config(overrides);
      c.platform.elaborate = config::Elaborate::minimal;
      const SceneProgram p = program_of(c);
      const ElaborationPlan plan = plan_elaboration(c, p);
      std::vector<std::vector<std::uint8_t>> full, part;
      const auto full_stats = reference::run_reference(p, fmt, [&](int, const frame_buffer::FrameBuffer& fb) {
        full.push_back(fb.to_rgb888());
      });
      const auto part_stats = reference::run_reference(
          p, fmt, [&](int, const frame_buffer::FrameBuffer& fb) { part.push_back(fb.to_rgb888()); }, plan);
      SCOPED_TRACE(overrides.front());
      EXPECT_LT(plan.stages().size(), kAll.size());
      EXPECT_EQ(full, part);
      EXPECT_EQ(full_stats.lines_drawn, part_stats.lines_drawn);
      EXPECT_EQ(full_stats.pixels_written, part_stats.pixels_written);
      EXPECT_EQ(part_stats.modules_elaborated, plan.stages());
    }
  }
}

}  // namespace
}  // namespace gfx::program
