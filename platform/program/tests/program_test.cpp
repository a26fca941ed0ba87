// SPDX-License-Identifier: Apache-2.0
// The scene program: line strips cover every edge exactly once in its own
// direction; several objects get their own world matrix and colour per
// frame; the camera follows its path; the short form is a one-object scene.
#include <algorithm>
#include <cstdio>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "gfx/config/config.h"
#include "gfx/program/scene_program.h"
#include "gfx/scene/mesh.h"
#include "gfx/testing/source_dir.h"

namespace gfx::program {
namespace {

const std::string kConfigs = gfx::testing::source_dir() + "/configs/scenes/";

// Every edge exactly once, walked a -> b as the line list sends it.
void expect_exact_cover(const scene::Mesh& m, const std::vector<std::vector<std::uint32_t>>& strips) {
  std::map<std::array<std::uint32_t, 2>, int> walked;
  for (const auto& s : strips) {
    ASSERT_GE(s.size(), 2u);
    for (std::size_t i = 0; i + 1 < s.size(); ++i) ++walked[{s[i], s[i + 1]}];
  }
  ASSERT_EQ(walked.size(), m.edges.size());
  for (const auto& e : m.edges) EXPECT_EQ(walked[e], 1) << e[0] << "-" << e[1];
}

TEST(Strips, CoverEveryEdgeOnceInItsDirectionAndSendFewerVertices) {
  struct Case {
    const char* name;
    scene::Mesh mesh;
    double max_ratio;  // strip vertices / line-list vertices
  };
  const Case cases[] = {
      {"cube", scene::make_cube(), 0.9},
      {"grid", scene::make_grid(10), 0.7},
      {"bunny", scene::load_obj(gfx::testing::source_dir() + "/configs/models/bunny.obj"), 0.75},
      {"teapot", scene::load_obj(gfx::testing::source_dir() + "/configs/models/teapot.obj"), 0.75},
      {"sphere70k", scene::make_sphere(70000), 0.75},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const auto strips = strips_from_edges(c.mesh.positions.size(), c.mesh.edges);
    expect_exact_cover(c.mesh, strips);
    std::size_t vertices = 0;
    for (const auto& s : strips) vertices += s.size();
    const double ratio = static_cast<double>(vertices) / (2.0 * static_cast<double>(c.mesh.edges.size()));
    std::printf("%s: %zu edges, %zu strips, %zu vertices (line list %zu): ratio %.3f\n", c.name,
                c.mesh.edges.size(), strips.size(), vertices, 2 * c.mesh.edges.size(), ratio);
    EXPECT_LT(ratio, c.max_ratio);
    EXPECT_EQ(strips, strips_from_edges(c.mesh.positions.size(), c.mesh.edges));  // deterministic
  }
}

TEST(Program, ObjectsGetTheirOwnWorldAndColourAndTheCameraFollowsItsPath) {
  const config::Config cfg = config::load_config(kConfigs + "objects.yaml");
  const SceneProgram p = build_scene_program(cfg);
  ASSERT_EQ(p.objects.size(), 3u);
  EXPECT_EQ(p.objects[2].edges.size(), 12u);  // the cube
  ASSERT_EQ(p.frames.size(), 4u);
  for (const FrameSetup& f : p.frames) ASSERT_EQ(f.objects.size(), 3u);
  EXPECT_NE(p.frames[0].objects[0].world, p.frames[0].objects[1].world);
  EXPECT_NE(p.frames[0].objects[0].color, p.frames[0].objects[1].color);
  EXPECT_NE(p.frames[0].objects[2].world, p.frames[1].objects[2].world);  // animated
  EXPECT_NE(p.frames[0].view, p.frames[3].view);                          // the camera moved
  EXPECT_EQ(p.vertices_per_frame(), 2 * p.edges());
  // Frame 3 is the path's last key: the same view as a fixed camera there.
  config::Config fixed = cfg;
  fixed.scene.camera.path.clear();
  fixed.scene.camera.eye = cfg.scene.camera.path.back().eye;
  fixed.scene.camera.target = cfg.scene.camera.path.back().target;
  EXPECT_EQ(build_scene_program(fixed).frames[3].view, p.frames[3].view);
}

TEST(Program, TheShortFormIsOneObjectAndStripsAreBuiltOnlyWhenAsked) {
  config::Config cfg = config::load_config(kConfigs + "teapot.yaml");
  const SceneProgram list = build_scene_program(cfg);
  ASSERT_EQ(list.objects.size(), 1u);
  EXPECT_TRUE(list.objects[0].strips.empty());
  EXPECT_EQ(list.vertices_per_frame(), 2 * list.objects[0].edges.size());
  cfg.scene.primitive = config::Primitive::line_strip;
  const SceneProgram strip = build_scene_program(cfg);
  EXPECT_FALSE(strip.objects[0].strips.empty());
  EXPECT_LT(strip.vertices_per_frame(), list.vertices_per_frame());
  EXPECT_EQ(strip.frames[1].objects[0].world, list.frames[1].objects[0].world);
}

// Building from meshes the caller keeps (copied) and from meshes handed
// over (moved, as build_scene_program does) gives the same program, and the
// kept meshes are left as they were.
TEST(Program, MeshesKeptOrHandedOverGiveTheSameProgram) {
  config::Config cfg = config::load_config(kConfigs + "objects.yaml");
  cfg.scene.primitive = config::Primitive::line_strip;
  const std::vector<scene::Mesh> kept = scene::load_scene_meshes(cfg);
  const SceneProgram copied = build_program(cfg, kept);
  const SceneProgram moved = build_program(cfg, scene::load_scene_meshes(cfg));
  ASSERT_EQ(copied.objects.size(), 3u);
  ASSERT_EQ(moved.objects.size(), copied.objects.size());
  for (std::size_t o = 0; o < copied.objects.size(); ++o) {
    EXPECT_EQ(moved.objects[o].positions, copied.objects[o].positions) << o;
    EXPECT_EQ(moved.objects[o].edges, copied.objects[o].edges) << o;
    EXPECT_EQ(moved.objects[o].strips, copied.objects[o].strips) << o;
    EXPECT_EQ(kept[o].positions, copied.objects[o].positions) << o;
    EXPECT_EQ(kept[o].edges, copied.objects[o].edges) << o;
  }
  EXPECT_EQ(moved.vertices_per_frame(), copied.vertices_per_frame());
}

}  // namespace
}  // namespace gfx::program
