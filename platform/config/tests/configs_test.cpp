// SPDX-License-Identifier: Apache-2.0
// Every platform config in configs/ loads; default.yaml is complete and
// holds the defaults; thesis_virtex5.yaml puts each unit on its own clock.
#include <filesystem>
#include <map>
#include <fstream>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "gfx/config/config.h"
#include "gfx/config/schema.h"
#include "gfx/testing/source_dir.h"

namespace gfx::config {
namespace {

namespace fs = std::filesystem;

const fs::path kConfigs = fs::path(gfx::testing::source_dir()) / "configs";

TEST(Configs, EveryPlatformConfigLoads) {
  int loaded = 0;
  for (const auto& entry : fs::recursive_directory_iterator(kConfigs)) {
    if (entry.path().extension() != ".yaml") continue;
    // Sweep files (configs/sweeps/) are not platform configs.
    if (entry.path().parent_path().filename() == "sweeps") continue;
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW(load_config(entry.path().string()));
    ++loaded;
  }
  EXPECT_GE(loaded, 6);
}

TEST(Configs, DefaultYamlSetsEveryKeyToItsDefaultWithAComment) {
  const fs::path path = kConfigs / "default.yaml";
  const Config c = load_config(path.string());
  std::vector<std::string> lines;
  {
    std::ifstream in(path);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  const Config defaults;
  for (const KeySpec& k : schema()) {
    // A key added to the schema (a stage key: one row of GFX_STAGE_KEYS)
    // is added here too, under its section, as this line says.
    ASSERT_TRUE(c.origins.count(k.path))
        << k.path << " missing from default.yaml: add '" << split_path(k.path).back() << ": "
        << value_text(k, k.get(defaults)) << "  # " << k.doc << "'";
    const int line = c.origins.at(k.path).line;
    ASSERT_GE(line, 1);
    EXPECT_NE(lines[line - 1].find('#'), std::string::npos) << k.path << " has no comment";
    // The scene is the bunny and the level lt; everything else is the
    // built-in default.
    static const std::set<std::string> scene_keys = {"platform.fidelity", "scene.model", "scene.transform.translate",
                                                     "scene.transform.scale", "scene.frames",
                                                     "scene.animation.rotate_deg_per_frame"};
    if (!scene_keys.count(k.path)) {
      EXPECT_EQ(k.get(c), k.get(defaults)) << k.path;
    }
  }
  EXPECT_EQ(c.platform.fidelity, Fidelity::lt);
  EXPECT_EQ(c.scene.model, "models/bunny.obj");
  EXPECT_TRUE(fs::exists(c.resolve_path(c.scene.model)));
  EXPECT_EQ(c.scene.frames, 2);
  EXPECT_EQ(c.scene.animation.rotate_deg_per_frame.x, 0.0);
  EXPECT_NE(c.scene.animation.rotate_deg_per_frame.y, 0.0);
}

// A row of GFX_STAGE_KEYS is a key of exactly the stages it names, read and
// written through its member, with its default where no stage's differs.
TEST(Configs, StageKeysAreSchemaKeysOfTheirStages) {
  const std::map<std::string, std::set<std::string>> stages_of = {
      {"divide_latency_cycles", {"world", "view", "projection", "screen"}}, {"cycles_per_pixel", {"rasterizer"}}};
  ASSERT_EQ(stage_keys().size(), 6u);
  for (const StageKey& key : stage_keys())
    for (const std::string& s : stage_names()) {
      const std::string path = "ip." + s + "." + key.name;
      const auto only = stages_of.find(key.name);
      const bool has = only == stages_of.end() || only->second.count(s);
      EXPECT_EQ(stage_in(key.stages, s), has) << path;
      const KeySpec* k = find_key(path);
      ASSERT_EQ(k != nullptr, has) << path;
      if (!k) continue;
      EXPECT_EQ(k->doc, key.doc);
      Config c;
      k->set(c, Value(7LL));
      EXPECT_EQ(c.ip.stage(s).*key.member, 7) << path;
      EXPECT_EQ(k->get(c), Value(7LL)) << path;
    }
  const StageConfig plain;
  EXPECT_EQ(plain.latency_cycles, 1);
  EXPECT_EQ(plain.fifo_depth, 16);
  EXPECT_EQ(plain.almost_full, 14);
  EXPECT_EQ(Config().ip.stage("input").*stage_keys().front().member, 1);
}

TEST(Configs, ThesisVirtex5RunsEachUnitAtItsOwnClock) {
  const Config c = load_config((kConfigs / "thesis_virtex5.yaml").string());
  const Clocks& k = c.platform.clocks;
  for (const char* s : {"world", "view", "projection", "screen"})
    EXPECT_DOUBLE_EQ(k.mhz(c.ip.stage(s).clock), 309.0) << s;
  EXPECT_DOUBLE_EQ(k.mhz(c.ip.stage("clipper").clock), 176.0);
  EXPECT_DOUBLE_EQ(k.mhz(c.ip.stage("rasterizer").clock), 170.0);
  EXPECT_DOUBLE_EQ(k.mhz(c.ip.stage("input").clock), 169.578);
  // The thesis's throughput figures: clock / latency.
  EXPECT_NEAR(309.0 / c.ip.stage("world").latency_cycles, 11.88, 0.005);
  EXPECT_NEAR(176.0 / c.ip.stage("clipper").latency_cycles, 5.87, 0.005);
  EXPECT_NEAR(170.0 / c.ip.stage("rasterizer").latency_cycles, 17.0, 0.005);
}

TEST(Configs, SceneModelsExist) {
  for (const char* name : {"bunny", "teapot"}) {
    const Config c = load_config((kConfigs / "scenes" / (std::string(name) + ".yaml")).string());
    EXPECT_TRUE(fs::exists(c.resolve_path(c.scene.model))) << c.scene.model;
  }
  const Config s = load_config((kConfigs / "scenes" / "sphere70k.yaml").string());
  EXPECT_EQ(s.scene.model, "sphere");
  EXPECT_EQ(s.scene.model_params.sphere_triangles, 70000);
}

}  // namespace
}  // namespace gfx::config
