// SPDX-License-Identifier: Apache-2.0
// The scene's mesh from a config: built-ins with their parameters, OBJ
// paths relative to the config, and the scene configs of configs/.
#include <gtest/gtest.h>

#include "gfx/config/config.h"
#include "gfx/scene/mesh.h"
#include "gfx/testing/source_dir.h"

namespace gfx::scene {
namespace {

const std::string kConfigs = gfx::testing::source_dir() + "/configs/";

TEST(SceneMesh, BuiltinsTakeTheirParameters) {
  EXPECT_EQ(load_scene_mesh(config::Config{}).edges.size(), 12u);  // the default model is the cube
  const config::Config grid = config::parse_config("scene: {model: grid, model_params: {grid: {cells: 4}}}", "a.yaml");
  EXPECT_EQ(load_scene_mesh(grid).edges.size(), 40u);
  const config::Config sphere = config::parse_config("", "a.yaml", {"scene.model=sphere",
                                                                    "scene.model_params.sphere.triangles=500"});
  EXPECT_EQ(load_scene_mesh(sphere).faces, 500u);
  EXPECT_TRUE(is_builtin_model("sphere"));
  EXPECT_FALSE(is_builtin_model("sphere.obj"));
}

TEST(SceneMesh, SceneConfigsLoadTheirModels) {
  struct Expect {
    const char* config;
    std::size_t edges;
    std::size_t faces;
  };
  for (const Expect& e : {Expect{"default.yaml", 5511, 3674}, Expect{"thesis_virtex5.yaml", 5511, 3674},
                          Expect{"scenes/bunny.yaml", 5511, 3674}, Expect{"scenes/teapot.yaml", 1520, 992},
                          Expect{"scenes/cube.yaml", 12, 6}, Expect{"scenes/sphere70k.yaml", 105000, 70000}}) {
    SCOPED_TRACE(e.config);
    const Mesh m = load_scene_mesh(config::load_config(kConfigs + e.config));
    EXPECT_EQ(m.edges.size(), e.edges);
    EXPECT_EQ(m.faces, e.faces);
  }
}

TEST(SceneMesh, MissingObjIsReportedAtTheConfigKey) {
  const config::Config c = config::parse_config("scene:\n  model: models/nope.obj\n", "configs/x.yaml");
  try {
    load_scene_mesh(c);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "configs/x.yaml:2: scene.model: no OBJ file configs/models/nope.obj (the path is relative to the "
                 "config's folder; built-ins: cube, grid, sphere)");
  }
  const config::Config o = config::parse_config("", "configs/x.yaml", {"scene.model=nope.obj"});
  EXPECT_THROW(
      {
        try {
          load_scene_mesh(o);
        } catch (const InputError& e) {
          EXPECT_EQ(e.file, "--set scene.model=nope.obj");
          EXPECT_EQ(e.key, "scene.model");
          throw;
        }
      },
      InputError);
}

TEST(SceneMesh, AFolderIsNotAnObjFile) {
  const config::Config c = config::parse_config("scene:\n  model: models\n", kConfigs + "x.yaml");
  try {
    load_scene_mesh(c);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              kConfigs + "x.yaml:2: scene.model: " + kConfigs + "models is a folder, not an OBJ file");
  }
}

TEST(SceneMesh, ObjErrorsNameTheObjFile) {
  const config::Config c = config::parse_config(
      "scene: {model: ../platform/scene/tests/data/missing_vertex.obj}", kConfigs + "x.yaml");
  try {
    load_scene_mesh(c);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file, gfx::testing::source_dir() + "/platform/scene/tests/data/missing_vertex.obj");
    EXPECT_EQ(e.line, 7);
  }
}

}  // namespace
}  // namespace gfx::scene
