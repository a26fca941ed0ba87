// SPDX-License-Identifier: Apache-2.0
// Defaults, overrides, origins and the YAML/JSON dumps.
#include <set>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "gfx/config/config.h"
#include "gfx/config/json.h"
#include "gfx/config/schema.h"

namespace gfx::config {
namespace {

TEST(Defaults, AreTheThesisMicroarchitecture) {
  const Config c;
  EXPECT_EQ(c.platform.fidelity, Fidelity::reference);
  EXPECT_EQ(c.platform.number_format, numeric::Format::float18);
  EXPECT_DOUBLE_EQ(c.platform.clocks.sys_mhz, 169.578);
  EXPECT_DOUBLE_EQ(c.platform.clocks.zbt_mhz, 169.578);
  EXPECT_DOUBLE_EQ(c.platform.clocks.vga_mhz, 25.175);
  EXPECT_DOUBLE_EQ(c.platform.clocks.cpu_mhz, 100.0);
  EXPECT_DOUBLE_EQ(c.platform.quantum_ns, 1000.0);
  EXPECT_EQ(c.platform.resolution.width, 320);
  EXPECT_EQ(c.platform.resolution.height, 240);
  EXPECT_EQ(c.platform.register_base, 0x80000000u);
  EXPECT_EQ(c.platform.cpu.bus_cycles_per_access, 2);

  ASSERT_EQ(c.ip.stages.size(), 8u);
  for (const std::string& s : stage_names()) {
    const StageConfig& t = c.ip.stage(s);
    EXPECT_EQ(t.clock, "sys") << s;
    EXPECT_EQ(t.fifo_depth, 16) << s;
    EXPECT_EQ(t.almost_full, 14) << s;
    EXPECT_EQ(t.ii_cycles, t.latency_cycles) << s << ": not pipelined";
  }
  for (const char* s : {"world", "view", "projection", "screen"}) {
    EXPECT_EQ(c.ip.stage(s).latency_cycles, 26) << s;
    EXPECT_EQ(c.ip.stage(s).divide_latency_cycles, 16) << s;
  }
  EXPECT_EQ(c.ip.stage("input").latency_cycles, 1);
  EXPECT_EQ(c.ip.stage("clipper").latency_cycles, 30);
  EXPECT_EQ(c.ip.stage("float_to_int").latency_cycles, 1);
  EXPECT_EQ(c.ip.stage("rasterizer").latency_cycles, 10);
  EXPECT_EQ(c.ip.stage("rasterizer").cycles_per_pixel, 1);
  EXPECT_EQ(c.ip.zbt.words, 262144u);
  EXPECT_EQ(c.display.mode, DisplayMode::frame);
  EXPECT_TRUE(c.display.double_buffer);

  EXPECT_EQ(c.scene.model, "cube");
  EXPECT_EQ(c.scene.camera.eye, glm::dvec3(0, 0, 4));
  EXPECT_EQ(c.scene.camera.target, glm::dvec3(0, 0, 0));
  EXPECT_EQ(c.scene.camera.up, glm::dvec3(0, 1, 0));
  EXPECT_DOUBLE_EQ(c.scene.camera.fov_y_deg, 45.0);
  EXPECT_DOUBLE_EQ(c.scene.camera.near, 1.0);
  EXPECT_DOUBLE_EQ(c.scene.camera.far, 10.0);
  EXPECT_EQ(c.scene.color, (Rgb{255, 255, 255}));
  EXPECT_EQ(c.scene.background, (Rgb{0, 0, 0}));
  EXPECT_EQ(c.scene.frames, 1);
  EXPECT_EQ(c.scene.transform.scale, glm::dvec3(1, 1, 1));
}

TEST(Defaults, AnEmptyFileGivesTheDefaults) {
  const Config c = parse_config("", "configs/empty.yaml");
  EXPECT_EQ(dump_yaml(c), dump_yaml(Config{}));
  EXPECT_TRUE(c.origins.empty());
  EXPECT_EQ(c.path, "configs/empty.yaml");
  EXPECT_EQ(c.dir, "configs");
  EXPECT_EQ(parse_config("# only a comment\n", "a.yaml").dir, ".");
}

TEST(Defaults, EverySchemaKeyReadsBackFromConfig) {
  // Each key's set() and get() address the same member: set a non-default
  // value through the schema, read it back.
  for (const KeySpec& k : schema()) {
    Config c;
    Value v = k.get(c);
    if (auto b = std::get_if<bool>(&v)) v = !*b;
    else if (auto i = std::get_if<long long>(&v)) v = *i == static_cast<long long>(k.min) ? *i + 4 : static_cast<long long>(k.min);
    else if (auto d = std::get_if<double>(&v)) v = *d + 0.5;
    else if (auto s = std::get_if<std::string>(&v)) v = k.choices.empty() ? *s + "x" : (k.choices.back() == *s ? k.choices.front() : k.choices.back());
    else if (auto v3 = std::get_if<glm::dvec3>(&v)) v = *v3 + glm::dvec3(1, 2, 3);
    else if (auto rgb = std::get_if<Rgb>(&v)) v = Rgb{rgb->r ^ 1, rgb->g ^ 2, rgb->b ^ 3};
    else if (auto l = std::get_if<Lines2d>(&v)) {
      Lines2d more = *l;
      more.push_back({1, 2, 3, 4});
      v = more;
    }
    k.set(c, v);
    EXPECT_EQ(k.get(c), v) << k.path;
    EXPECT_NE(dump_yaml(c), dump_yaml(Config{})) << k.path << " changed nothing";
  }
}

TEST(Defaults, ClockDomainsByName) {
  const Config c;
  EXPECT_DOUBLE_EQ(c.platform.clocks.mhz("sys"), 169.578);
  EXPECT_DOUBLE_EQ(c.platform.clocks.mhz("matrix"), 309.0);
  EXPECT_DOUBLE_EQ(c.platform.clocks.mhz("clipper"), 176.0);
  EXPECT_DOUBLE_EQ(c.platform.clocks.mhz("raster"), 170.0);
  EXPECT_THROW(c.platform.clocks.mhz("gpu"), std::out_of_range);
  EXPECT_THROW(c.ip.stage("divider"), std::out_of_range);
  // Every stage clock choice names a domain.
  for (const std::string& d : find_key("ip.clipper.clock")->choices) EXPECT_GT(c.platform.clocks.mhz(d), 0.0) << d;
}

TEST(Loading, FileValuesLandInTheirMembers) {
  const Config c = parse_config(
      "platform:\n"
      "  fidelity: at\n"
      "  number_format: double\n"
      "  register_base: 0x40000000\n"
      "  resolution: {width: 512, height: 256}\n"
      "ip:\n"
      "  clipper: {clock: clipper, ii_cycles: 1, fifo_depth: 64, almost_full: 60}\n"
      "display: {mode: timed, double_buffer: false}\n"
      "scene:\n"
      "  model: grid\n"
      "  model_params: {grid: {cells: 4}}\n"
      "  transform: {scale: [1, 2, 3], rotate_deg: [10, 20, 30]}\n"
      "  color: [255, 0, 0]\n"
      "  frames: 3\n",
      "cfg.yaml");
  EXPECT_EQ(c.platform.fidelity, Fidelity::at);
  EXPECT_EQ(c.platform.number_format, numeric::Format::float64);
  EXPECT_EQ(c.platform.register_base, 0x40000000u);
  EXPECT_EQ(c.platform.resolution.width, 512);
  EXPECT_EQ(c.platform.resolution.height, 256);
  EXPECT_EQ(c.ip.stage("clipper").clock, "clipper");
  EXPECT_EQ(c.ip.stage("clipper").ii_cycles, 1);
  EXPECT_EQ(c.ip.stage("clipper").latency_cycles, 30);  // untouched
  EXPECT_EQ(c.ip.stage("clipper").fifo_depth, 64);
  EXPECT_EQ(c.display.mode, DisplayMode::timed);
  EXPECT_FALSE(c.display.double_buffer);
  EXPECT_EQ(c.scene.model, "grid");
  EXPECT_EQ(c.scene.model_params.grid_cells, 4);
  EXPECT_EQ(c.scene.transform.scale, glm::dvec3(1, 2, 3));
  EXPECT_EQ(c.scene.transform.rotate_deg, glm::dvec3(10, 20, 30));
  EXPECT_EQ(c.scene.color, (Rgb{255, 0, 0}));
  EXPECT_EQ(c.scene.frames, 3);
  ASSERT_TRUE(c.origins.count("ip.clipper.ii_cycles"));
  EXPECT_EQ(c.origins.at("ip.clipper.ii_cycles").line, 7);
  EXPECT_EQ(c.origins.at("scene.frames").line, 14);
  EXPECT_FALSE(c.origins.count("ip.clipper.latency_cycles"));
}

TEST(Loading, UniformScaleFromOneNumber) {
  EXPECT_EQ(parse_config("scene: {transform: {scale: 0.5}}", "a.yaml").scene.transform.scale,
            glm::dvec3(0.5, 0.5, 0.5));
}

TEST(Loading, NumbersInEveryForm) {
  const Config c = parse_config("platform: {clocks: {sys_mhz: 1.5e2, cpu_mhz: 50}, register_base: 2147483648}\n"
                                "ip: {input: {fifo_depth: 0x20, almost_full: +8}}\n",
                                "a.yaml");
  EXPECT_DOUBLE_EQ(c.platform.clocks.sys_mhz, 150.0);
  EXPECT_DOUBLE_EQ(c.platform.clocks.cpu_mhz, 50.0);
  EXPECT_EQ(c.platform.register_base, 0x80000000u);
  EXPECT_EQ(c.ip.stage("input").fifo_depth, 32);
  EXPECT_EQ(c.ip.stage("input").almost_full, 8);
}

TEST(Overrides, ApplyInOrderAfterTheFile) {
  const Config c = parse_config("platform:\n  fidelity: at\nip:\n  clipper:\n    ii_cycles: 30\n", "cfg.yaml",
                                {"platform.fidelity=cycle", "ip.clipper.ii_cycles=1", "ip.clipper.ii_cycles=2",
                                 "scene.camera.eye=[0,0,5]", "platform.register_base=0x10000000",
                                 "scene.model=sphere", "scene.model_params.sphere.triangles=70000"});
  EXPECT_EQ(c.platform.fidelity, Fidelity::cycle);
  EXPECT_EQ(c.ip.stage("clipper").ii_cycles, 2);
  EXPECT_EQ(c.scene.camera.eye, glm::dvec3(0, 0, 5));
  EXPECT_EQ(c.platform.register_base, 0x10000000u);
  EXPECT_EQ(c.scene.model_params.sphere_triangles, 70000);
  EXPECT_EQ(c.origins.at("ip.clipper.ii_cycles").file, "--set ip.clipper.ii_cycles=2");
  EXPECT_EQ(c.origins.at("ip.clipper.ii_cycles").line, 0);
  EXPECT_EQ(c.origins.at("platform.fidelity").file, "--set platform.fidelity=cycle");
}

TEST(Overrides, WholeSectionAsAMapping) {
  const Config c = parse_config("", "cfg.yaml", {"scene.camera={eye: [1, 2, 3], fov_y_deg: 60}"});
  EXPECT_EQ(c.scene.camera.eye, glm::dvec3(1, 2, 3));
  EXPECT_DOUBLE_EQ(c.scene.camera.fov_y_deg, 60.0);
  EXPECT_EQ(c.scene.camera.target, glm::dvec3(0, 0, 0));
  EXPECT_EQ(c.origins.at("scene.camera.eye").file, "--set scene.camera={eye: [1, 2, 3], fov_y_deg: 60}");
}

TEST(Overrides, CanRepairWhatTheFileBreaksAcrossKeys) {
  // The rules between keys are checked once, after the overrides.
  const Config c = parse_config("ip: {clipper: {fifo_depth: 4}}", "cfg.yaml", {"ip.clipper.almost_full=3"});
  EXPECT_EQ(c.ip.stage("clipper").almost_full, 3);
}

TEST(Overrides, OnAnExistingConfig) {
  Config c;
  apply_overrides(c, {"platform.number_format=float32"});
  EXPECT_EQ(c.platform.number_format, numeric::Format::float32);
  EXPECT_THROW(apply_overrides(c, {"platform.number_format=float64"}), InputError);
}

TEST(Paths, RelativeToTheConfigsFolder) {
  const Config c = parse_config("", "configs/scenes/bunny.yaml");
  EXPECT_EQ(c.resolve_path("../models/bunny.obj"), "configs/models/bunny.obj");
  EXPECT_EQ(c.resolve_path("/abs/x.obj"), "/abs/x.obj");
  EXPECT_EQ(parse_config("", "bunny.yaml").resolve_path("models/b.obj"), "models/b.obj");
}

TEST(Paths, ErrorAtNamesWhereTheKeyWasSet) {
  const Config c = parse_config("scene:\n  model: models/nope.obj\n", "configs/x.yaml");
  EXPECT_STREQ(c.error_at("scene.model", "no such file").what(), "configs/x.yaml:2: scene.model: no such file");
  EXPECT_STREQ(c.error_at("scene.frames", "too many").what(), "configs/x.yaml: scene.frames: too many");
}

TEST(Dump, YamlRoundTripsEveryKey) {
  const Config c = parse_config("", "a.yaml",
                                {"platform.fidelity=lt", "ip.world.clock=matrix", "scene.transform.scale=[1,2,3]",
                                 "scene.camera.fov_y_deg=33.3", "display.double_buffer=false",
                                 "platform.register_base=0x40000000", "scene.background=[1,2,3]"});
  const std::string yaml = dump_yaml(c);
  EXPECT_NE(yaml.find("register_base: 0x40000000"), std::string::npos) << yaml;
  const Config back = parse_config(yaml, "b.yaml");
  EXPECT_EQ(dump_yaml(back), yaml);
  EXPECT_EQ(back.origins.size(), schema().size()) << "the dump holds every key";
}

TEST(Dump, WithDocsHasAOneLineCommentPerKey) {
  const std::string yaml = dump_yaml(Config{}, true);
  for (const KeySpec& k : schema()) {
    ASSERT_FALSE(k.doc.empty()) << k.path;
    EXPECT_EQ(k.doc.find('\n'), std::string::npos) << k.path;
    EXPECT_NE(yaml.find("# " + k.doc), std::string::npos) << k.path;
  }
  EXPECT_EQ(dump_yaml(parse_config(yaml, "c.yaml")), dump_yaml(Config{}));
}

TEST(Dump, JsonNestsByPath) {
  Config c;
  c.ip.stage("clipper").ii_cycles = 1;
  const nlohmann::json j = to_json(c);
  EXPECT_EQ(j["platform"]["fidelity"], "reference");
  EXPECT_EQ(j["platform"]["number_format"], "float18");
  EXPECT_EQ(j["platform"]["register_base"], 0x80000000ll);
  EXPECT_DOUBLE_EQ(j["platform"]["clocks"]["sys_mhz"].get<double>(), 169.578);
  EXPECT_EQ(j["ip"]["clipper"]["ii_cycles"], 1);
  EXPECT_EQ(j["scene"]["camera"]["eye"], nlohmann::json::array({0.0, 0.0, 4.0}));
  EXPECT_EQ(j["scene"]["color"], nlohmann::json::array({255, 255, 255}));
  EXPECT_EQ(j["display"]["double_buffer"], true);
}

// The lists: at the end of their section, an item a flow map with its own
// sections; with scene.objects the short form's keys (and the sections
// that only they fill) are left out of the YAML, not of the JSON.
TEST(Dump, ListsAsItemsAtTheEndOfTheirSection) {
  const Config c = parse_config("scene:\n  objects:\n    - {model: cube, transform: {translate: [1, 2, 3]}}\n"
                                "    - {model: grid, color: [1, 2, 3]}\n"
                                "  camera:\n    path:\n      - {frame: 0, eye: [0, 0, 5], target: [0, 0, 0]}\n",
                                "o.yaml");
  const std::string yaml = dump_yaml(c);
  EXPECT_NE(yaml.find("    projection: perspective\n    path:\n      - {frame: 0, eye: [0, 0, 5], target: [0, 0, 0]}\n"
                      "  background:"),
            std::string::npos)
      << yaml;
  EXPECT_NE(yaml.find("  color_2d: [255, 255, 255]\n  objects:\n    - {model: cube, transform: {translate: [1, 2, 3], "
                      "rotate_deg: [0, 0, 0], scale: 1}, color: [255, 255, 255], animation: "),
            std::string::npos)
      << yaml;
  EXPECT_EQ(yaml.find("  transform:"), std::string::npos) << yaml;
  EXPECT_EQ(yaml.find("  animation:"), std::string::npos) << yaml;
  EXPECT_EQ(yaml.find("\n  model:"), std::string::npos) << yaml;
  EXPECT_EQ(dump_yaml(parse_config(yaml, "p.yaml")), yaml);
  const nlohmann::json j = to_json(c);
  EXPECT_EQ(j["scene"]["objects"].size(), 2u);
  EXPECT_EQ(j["scene"]["objects"][0]["transform"]["translate"], nlohmann::json::array({1.0, 2.0, 3.0}));
  EXPECT_EQ(j["scene"]["objects"][1]["color"], nlohmann::json::array({1, 2, 3}));
  EXPECT_EQ(j["scene"]["camera"]["path"][0]["eye"], nlohmann::json::array({0.0, 0.0, 5.0}));
  EXPECT_EQ(j["scene"]["model"], "cube");  // the short form too
  EXPECT_FALSE(to_json(Config{})["scene"].contains("objects"));
}

TEST(Schema, PathsAreUniqueAndSectionsContiguous) {
  std::set<std::string> seen;
  for (const KeySpec& k : schema()) {
    EXPECT_TRUE(seen.insert(k.path).second) << k.path;
    EXPECT_EQ(find_key(k.path), &k);
  }
  EXPECT_EQ(find_key("platform"), nullptr);
  EXPECT_EQ(find_key("platform.nothing"), nullptr);
  // Every stage has the five common keys.
  for (const std::string& s : stage_names())
    for (const char* leaf : {"clock", "latency_cycles", "ii_cycles", "fifo_depth", "almost_full"})
      EXPECT_NE(find_key("ip." + s + "." + leaf), nullptr) << s << "." << leaf;
}

TEST(Loader, ObjectsAndCameraPathAreListsOfMappings) {
  const Config c = parse_config(
      "scene:\n"
      "  objects:\n"
      "    - {model: cube, color: [255, 0, 0], transform: {translate: [1, 0, 0], scale: 0.5}}\n"
      "    - model: models/teapot.obj\n"
      "      animation: {rotate_deg_per_frame: [0, 10, 0], translate_per_frame: [0, 0.1, 0]}\n"
      "  camera:\n"
      "    path:\n"
      "      - {frame: 0, eye: [0, 0, 4], target: [0, 0, 0]}\n"
      "      - {frame: 10, eye: [4, 0, 0], target: [0, 1, 0]}\n"
      "  primitive: line_strip\n",
      "configs/cfg.yaml");
  ASSERT_EQ(c.scene.objects().size(), 2u);
  EXPECT_EQ(c.scene.objects()[0].model, "cube");
  EXPECT_EQ(c.scene.objects()[0].color, (Rgb{255, 0, 0}));
  EXPECT_EQ(c.scene.objects()[0].transform.scale, glm::dvec3(0.5));
  EXPECT_EQ(c.scene.objects()[1].color, (Rgb{255, 255, 255}));  // the default
  EXPECT_EQ(c.scene.objects()[1].animation.translate_per_frame, glm::dvec3(0, 0.1, 0));
  ASSERT_EQ(c.scene.camera.path.size(), 2u);
  EXPECT_EQ(c.scene.camera.path[1].frame, 10);
  EXPECT_EQ(c.scene.camera.path[1].target, glm::dvec3(0, 1, 0));
  EXPECT_EQ(c.scene.primitive, Primitive::line_strip);
  EXPECT_EQ(c.origins.at("scene.objects[1].model").line, 4);
  // The effective config dumps and loads back the same lists.
  const Config again = parse_config(dump_yaml(c), "configs/again.yaml");
  ASSERT_EQ(again.scene.object_list.size(), 2u);
  EXPECT_EQ(again.scene.object_list[1].animation.rotate_deg_per_frame, glm::dvec3(0, 10, 0));
  EXPECT_EQ(again.scene.camera.path.size(), 2u);
  // --set replaces a whole list.
  const Config one = parse_config("scene:\n  objects: [{model: cube}, {model: grid}]\n", "configs/cfg.yaml",
                                  {"scene.objects=[{model: sphere}]"});
  ASSERT_EQ(one.scene.objects().size(), 1u);
  EXPECT_EQ(one.scene.objects()[0].model, "sphere");
}

TEST(Loader, TheShortFormIsAOneObjectScene) {
  const Config c = parse_config("scene:\n  model: grid\n  color: [1, 2, 3]\n", "configs/cfg.yaml");
  ASSERT_EQ(c.scene.objects().size(), 1u);
  EXPECT_EQ(c.scene.objects()[0].model, "grid");
  EXPECT_EQ(c.scene.objects()[0].color, (Rgb{1, 2, 3}));
  EXPECT_TRUE(c.scene.object_list.empty());
}

}  // namespace
}  // namespace gfx::config

namespace gfx::config {
namespace {

// --set takes '*' for one part of the path, as sweep files do.
TEST(Overrides, StarSetsEveryMatchingKey) {
  Config c;
  apply_overrides(c, {"ip.*.fifo_depth=8", "ip.*.almost_full=6"});
  for (const std::string& s : stage_names()) {
    EXPECT_EQ(c.ip.stage(s).fifo_depth, 8) << s;
    EXPECT_EQ(c.ip.stage(s).almost_full, 6) << s;
    EXPECT_EQ(c.origins.at("ip." + s + ".fifo_depth").file, "--set ip.*.fifo_depth=8") << s;
  }
  EXPECT_EQ(c.ip.zbt.words, Config{}.ip.zbt.words) << "ip.zbt has no fifo_depth";
  EXPECT_EQ(matching_keys("ip.*.divide_latency_cycles").size(), 4u) << "the four matrix units";
  EXPECT_EQ(matching_keys("platform.clocks.*").size(), 7u);
  EXPECT_TRUE(matching_keys("ip.*.nothing").empty());
}

TEST(Overrides, StarThatMatchesNothingIsBadInput) {
  Config c;
  try {
    apply_overrides(c, {"ip.*.fifo=8"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--set ip.*.fifo=8: ip.*.fifo: matches no key ('*' stands for one part of the path; vp keys lists them)");
  }
}

// A depth below the default almost_full says which key to set with it.
TEST(Overrides, DepthBelowTheDefaultThresholdNamesTheOtherKey) {
  Config c;
  try {
    apply_overrides(c, {"ip.clipper.fifo_depth=8"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--set ip.clipper.fifo_depth=8: ip.clipper.fifo_depth: ip.clipper.almost_full (14) must not exceed "
              "ip.clipper.fifo_depth (8); ip.clipper.almost_full is at its default: set it too (for example "
              "ip.clipper.almost_full=6)");
  }
}

}  // namespace
}  // namespace gfx::config
