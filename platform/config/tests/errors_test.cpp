// SPDX-License-Identifier: Apache-2.0
// Every error path of the config loader: one line naming file, line and key.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gfx/config/config.h"
#include "gfx/config/processor_keys.h"

namespace gfx::config {
namespace {

// The what() of the InputError that loading `yaml` (named cfg.yaml) throws.
std::string error_of(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    parse_config(yaml, "configs/cfg.yaml", overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

struct Case {
  const char* name;
  const char* yaml;
  const char* what;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class FileErrors : public ::testing::TestWithParam<Case> {};

TEST_P(FileErrors, OneLineNamingFileLineAndKey) {
  const std::string what = error_of(GetParam().yaml);
  EXPECT_EQ(what, GetParam().what);
  EXPECT_EQ(what.find('\n'), std::string::npos);
}

const Case kFileCases[] = {
    // unknown keys
    {"unknown_top", "platfrom:\n  fidelity: at\n",
     "configs/cfg.yaml:1: platfrom: unknown key (did you mean platform?)"},
    {"unknown_nested", "platform:\n  fidelty: at\n",
     "configs/cfg.yaml:2: platform.fidelty: unknown key (did you mean platform.fidelity?)"},
    {"unknown_far_off", "ip:\n  clipper:\n    pipelined: true\n",
     "configs/cfg.yaml:3: ip.clipper.pipelined: unknown key (expected one of clock, latency_cycles, ii_cycles, "
     "fifo_depth, almost_full under ip.clipper)"},
    {"unknown_stage", "ip:\n  divider:\n    ii_cycles: 1\n",
     "configs/cfg.yaml:2: ip.divider: unknown key (expected one of input, world, view, clipper, projection, "
     "screen, float_to_int, rasterizer, zbt under ip)"},
    {"key_of_other_stage", "ip:\n  world:\n    cycles_per_pixel: 2\n",
     "configs/cfg.yaml:3: ip.world.cycles_per_pixel: unknown key (expected one of clock, latency_cycles, "
     "ii_cycles, divide_latency_cycles, fifo_depth, almost_full under ip.world)"},
    {"duplicate", "platform:\n  fidelity: at\n  fidelity: lt\n",
     "configs/cfg.yaml:3: platform.fidelity: duplicate key (first set at line 2)"},
    // wrong types
    {"choice", "platform:\n  fidelity: fast\n",
     "configs/cfg.yaml:2: platform.fidelity: expected one of reference, lt, at, cycle, got \"fast\""},
    {"number_format", "platform:\n  number_format: float16\n",
     "configs/cfg.yaml:2: platform.number_format: expected one of float18, float32, double, got \"float16\""},
    {"stage_clock", "ip:\n  clipper:\n    clock: fast\n",
     "configs/cfg.yaml:3: ip.clipper.clock: expected one of sys, zbt, vga, cpu, matrix, clipper, raster, got "
     "\"fast\""},
    {"real_as_string", "platform:\n  clocks:\n    sys_mhz: fast\n",
     "configs/cfg.yaml:3: platform.clocks.sys_mhz: expected a number, got \"fast\""},
    {"integer_fractional", "ip:\n  input:\n    fifo_depth: 16.5\n",
     "configs/cfg.yaml:3: ip.input.fifo_depth: expected an integer in [1, 65536], got 16.5"},
    {"integer_quoted", "ip:\n  input:\n    fifo_depth: \"16\"\n",
     "configs/cfg.yaml:3: ip.input.fifo_depth: expected an integer, got \"16\""},
    {"integer_as_list", "scene:\n  frames: [1, 2]\n",
     "configs/cfg.yaml:2: scene.frames: expected an integer, got a sequence of 2"},
    {"bool", "display:\n  double_buffer: maybe\n",
     "configs/cfg.yaml:2: display.double_buffer: expected true or false, got \"maybe\""},
    {"no_value", "scene:\n  model:\n",
     "configs/cfg.yaml:2: scene.model: expected a string, got no value"},
    {"section_as_scalar", "platform:\n  clocks: 100\n",
     "configs/cfg.yaml:2: platform.clocks: expected a mapping (keys sys_mhz, zbt_mhz, vga_mhz, cpu_mhz, "
     "matrix_mhz, clipper_mhz, raster_mhz), got 100"},
    {"vec3_short", "scene:\n  camera:\n    eye: [0, 0]\n",
     "configs/cfg.yaml:3: scene.camera.eye: expected [x, y, z] (3 numbers), got a sequence of 2"},
    {"vec3_element", "scene:\n  camera:\n    eye:\n      - 0\n      - up\n      - 4\n",
     "configs/cfg.yaml:5: scene.camera.eye: y (element 2): expected a number, got \"up\""},
    {"vec3_nan", "scene:\n  transform:\n    translate: [0, .nan, 0]\n",
     "configs/cfg.yaml:3: scene.transform.translate: y (element 2): expected a finite number, got .nan"},
    {"scale_mapping", "scene:\n  transform:\n    scale: {x: 1}\n",
     "configs/cfg.yaml:3: scene.transform.scale: expected a number or [x, y, z] (3 numbers), got a mapping"},
    {"rgb_range", "scene:\n  color: [255, 128, 256]\n",
     "configs/cfg.yaml:2: scene.color: b (element 3): expected an integer in [0, 255], got 256"},
    {"rgb_float", "scene:\n  background: [0.5, 0, 0]\n",
     "configs/cfg.yaml:2: scene.background: r (element 1): expected an integer in [0, 255], got 0.5"},
    // out of range
    {"clock_zero", "platform:\n  clocks:\n    vga_mhz: 0\n",
     "configs/cfg.yaml:3: platform.clocks.vga_mhz: expected a finite number > 0, got 0"},
    {"clock_negative", "platform:\n  clocks:\n    sys_mhz: -169.578\n",
     "configs/cfg.yaml:3: platform.clocks.sys_mhz: expected a finite number > 0, got -169.578"},
    {"quantum_zero", "platform:\n  quantum_ns: 0\n",
     "configs/cfg.yaml:2: platform.quantum_ns: expected a finite number > 0, got 0"},
    {"fifo_depth_zero", "ip:\n  view:\n    fifo_depth: 0\n",
     "configs/cfg.yaml:3: ip.view.fifo_depth: expected an integer in [1, 65536], got 0"},
    {"almost_full_over_depth", "ip:\n  clipper:\n    fifo_depth: 8\n    almost_full: 9\n",
     "configs/cfg.yaml:4: ip.clipper.almost_full: ip.clipper.almost_full (9) must not exceed "
     "ip.clipper.fifo_depth (8)"},
    {"depth_under_default_almost_full", "ip:\n  clipper:\n    fifo_depth: 4\n",
     "configs/cfg.yaml:3: ip.clipper.fifo_depth: ip.clipper.almost_full (14) must not exceed "
     "ip.clipper.fifo_depth (4); ip.clipper.almost_full is at its default: set it too (for example "
     "ip.clipper.almost_full=2)"},
    {"ii_zero", "ip:\n  clipper:\n    ii_cycles: 0\n",
     "configs/cfg.yaml:3: ip.clipper.ii_cycles: expected an integer in [1, 1000000], got 0"},
    {"width_beyond_port", "platform:\n  resolution: {width: 640, height: 480}\n",
     "configs/cfg.yaml:2: platform.resolution.width: platform.resolution.width (640) does not fit the "
     "rasterizer's 9-bit x port (platform.ports.x_bits = 9: at most 512); widen the port or lower the resolution"},
    {"height_beyond_port", "platform:\n  resolution:\n    height: 257\n",
     "configs/cfg.yaml:3: platform.resolution.height: platform.resolution.height (257) does not fit the "
     "rasterizer's 8-bit y port (platform.ports.y_bits = 8: at most 256); widen the port or lower the resolution"},
    {"port_narrowed_below_resolution", "platform:\n  ports:\n    x_bits: 8\n",
     "configs/cfg.yaml:3: platform.ports.x_bits: platform.resolution.width (320) does not fit the rasterizer's "
     "8-bit x port (platform.ports.x_bits = 8: at most 256); widen the port or lower the resolution"},
    {"port_bits_zero", "platform:\n  ports:\n    y_bits: 0\n",
     "configs/cfg.yaml:3: platform.ports.y_bits: expected an integer in [1, 16], got 0"},
    {"widened_but_zbt_too_small", "platform:\n  resolution: {width: 640, height: 480}\n  ports: {x_bits: 10, y_bits: 9}\n",
     "configs/cfg.yaml:2: platform.resolution.width: two frame buffers of 640 x 480 need 307200 words (two "
     "pixels a word), more than ip.zbt.words (262144)"},
    {"register_base_misaligned", "platform:\n  register_base: 0x80000002\n",
     "configs/cfg.yaml:2: platform.register_base: expected an integer in [0x0, 0xfffffffc], a multiple of 4 "
     "(a 32-bit bus address), got 0x80000002"},
    {"register_base_too_big", "platform:\n  register_base: 0x100000000\n",
     "configs/cfg.yaml:2: platform.register_base: expected an integer in [0x0, 0xfffffffc], a multiple of 4 "
     "(a 32-bit bus address), got 0x100000000"},
    {"zbt_words", "ip:\n  zbt:\n    words: 524288\n",
     "configs/cfg.yaml:3: ip.zbt.words: expected an integer in [1, 262144] (zbt_addr is 18 bits), got 524288"},
    {"frames_zero", "scene:\n  frames: 0\n",
     "configs/cfg.yaml:2: scene.frames: expected an integer in [1, 1000000], got 0"},
    {"near_zero", "scene:\n  camera:\n    near: 0\n",
     "configs/cfg.yaml:3: scene.camera.near: expected a finite number > 0, got 0"},
    {"far_not_beyond_near", "scene:\n  camera:\n    near: 2\n    far: 2\n",
     "configs/cfg.yaml:4: scene.camera.far: scene.camera.far (2) must be greater than scene.camera.near (2)"},
    {"near_beyond_default_far", "scene:\n  camera:\n    near: 20\n",
     "configs/cfg.yaml:3: scene.camera.near: scene.camera.far (10) must be greater than scene.camera.near (20)"},
    {"fov", "scene:\n  camera:\n    fov_y_deg: 180\n",
     "configs/cfg.yaml:3: scene.camera.fov_y_deg: expected a finite number in (0, 180), got 180"},
    {"eye_is_target", "scene:\n  camera:\n    eye: [0, 0, 0]\n",
     "configs/cfg.yaml:3: scene.camera.eye: scene.camera.eye and scene.camera.target are the same point "
     "[0, 0, 0]: the view has no direction"},
    {"up_along_view", "scene:\n  camera:\n    up: [0, 0, -2]\n",
     "configs/cfg.yaml:3: scene.camera.up: scene.camera.up [0, 0, -2] must not be zero or along the view "
     "direction [0, 0, -4]"},
    {"sphere_triangles", "scene:\n  model_params:\n    sphere:\n      triangles: 4\n",
     "configs/cfg.yaml:4: scene.model_params.sphere.triangles: expected an integer in [6, 10000000], got 4"},
    // lists of mappings: scene.objects, scene.camera.path
    {"objects_not_a_list", "scene:\n  objects: cube\n",
     "configs/cfg.yaml:2: scene.objects: expected a list of mappings (keys model, transform, color, animation), got "
     "\"cube\""},
    {"objects_empty", "scene:\n  objects: []\n",
     "configs/cfg.yaml:2: scene.objects: expected at least 1 item, got an empty list"},
    {"object_not_a_map", "scene:\n  objects:\n    - {model: cube}\n    - teapot\n",
     "configs/cfg.yaml:4: scene.objects[1]: expected a mapping (keys model, transform, color, animation), got "
     "\"teapot\""},
    {"object_without_model", "scene:\n  objects:\n    - {model: cube}\n    - {color: [1, 2, 3]}\n",
     "configs/cfg.yaml:4: scene.objects[1].model: missing (every item of scene.objects needs it)"},
    {"object_unknown_key", "scene:\n  objects:\n    - model: cube\n      colour: [1, 2, 3]\n",
     "configs/cfg.yaml:4: scene.objects[0].colour: unknown key (expected one of model, transform, color, animation "
     "under scene.objects[0])"},
    {"object_unknown_nested", "scene:\n  objects:\n    - model: cube\n      transform: {spin: 3}\n",
     "configs/cfg.yaml:4: scene.objects[0].transform.spin: unknown key (expected one of translate, rotate_deg, scale "
     "under scene.objects[0].transform)"},
    {"object_bad_value", "scene:\n  objects:\n    - {model: cube}\n    - model: grid\n      color: [1, 2, 300]\n",
     "configs/cfg.yaml:5: scene.objects[1].color: b (element 3): expected an integer in [0, 255], got 300"},
    {"object_bad_vec", "scene:\n  objects:\n    - model: cube\n      animation: {translate_per_frame: [1, 2]}\n",
     "configs/cfg.yaml:4: scene.objects[0].animation.translate_per_frame: expected [x, y, z] (3 numbers), got a "
     "sequence of 2"},
    {"object_duplicate_key", "scene:\n  objects:\n    - model: cube\n      model: grid\n",
     "configs/cfg.yaml:4: scene.objects[0].model: duplicate key (first set at line 3)"},
    {"objects_with_short_form", "scene:\n  model: cube\n  objects:\n    - {model: grid}\n",
     "configs/cfg.yaml:2: scene.model: scene.model is the short form of a one-object scene: with scene.objects, "
     "give it in each object instead"},
    {"path_missing_eye", "scene:\n  camera:\n    path:\n      - {frame: 0, target: [0, 0, 0]}\n",
     "configs/cfg.yaml:4: scene.camera.path[0].eye: missing (every item of scene.camera.path needs it)"},
    {"path_frames_decrease",
     "scene:\n  camera:\n    path:\n      - {frame: 5, eye: [0, 0, 4], target: [0, 0, 0]}\n"
     "      - {frame: 2, eye: [4, 0, 0], target: [0, 0, 0]}\n",
     "configs/cfg.yaml:5: scene.camera.path[1].frame: frames must increase along the path (key 0 is at frame 5, "
     "this one at 2)"},
    {"path_negative_frame", "scene:\n  camera:\n    path:\n      - {frame: -1, eye: [0, 0, 4], target: [0, 0, 0]}\n",
     "configs/cfg.yaml:4: scene.camera.path[0].frame: expected an integer in [0, 1000000], got -1"},
    {"path_eye_is_target", "scene:\n  camera:\n    path:\n      - {frame: 0, eye: [1, 1, 1], target: [1, 1, 1]}\n",
     "configs/cfg.yaml:4: scene.camera.path[0].target: eye and target are the same point [1, 1, 1]: the view has no "
     "direction"},
    {"lines_2d_not_a_list", "scene:\n  lines_2d: 5\n",
     "configs/cfg.yaml:2: scene.lines_2d: expected a list of [x0, y0, x1, y1] lines, got 5"},
    {"lines_2d_three_numbers", "scene:\n  lines_2d:\n    - [1, 2, 3, 4]\n    - [1, 2, 3]\n",
     "configs/cfg.yaml:4: scene.lines_2d: entry 2: expected [x0, y0, x1, y1] (4 numbers), got a sequence of 3"},
    {"lines_2d_not_a_number", "scene:\n  lines_2d:\n    - [1, x, 3, 4]\n",
     "configs/cfg.yaml:3: scene.lines_2d: entry 1 element 2: expected a number, got \"x\""},
    {"lines_2d_infinite", "scene:\n  lines_2d: [[1, 2, 3, .inf]]\n",
     "configs/cfg.yaml:2: scene.lines_2d: entry 1 element 4: expected a finite number, got .inf"},
    {"projection_unknown", "scene:\n  camera: {projection: ortho}\n",
     "configs/cfg.yaml:2: scene.camera.projection: expected one of perspective, parallel, got \"ortho\""},
    {"elaborate_unknown", "platform:\n  elaborate: some\n",
     "configs/cfg.yaml:2: platform.elaborate: expected one of scene, minimal, all, got \"some\""},
    {"primitive_unknown", "scene:\n  primitive: triangle_fan\n",
     "configs/cfg.yaml:2: scene.primitive: expected one of line_list, line_strip, got \"triangle_fan\""},
    // not YAML, not a mapping, not text
    {"not_yaml", "platform:\n  fidelity: [at\nscene:\n  frames: 1\n",
     "configs/cfg.yaml:3: not valid YAML: end of sequence flow not found (column 6)"},
    {"not_yaml_no_progress", ",:\n-\n", "configs/cfg.yaml:1: not valid YAML: nothing can be read from here on (column 1)"},
    {"not_yaml_indent", "platform:\n  fidelity: at\n clocks: 1\n",
     "configs/cfg.yaml:3: not valid YAML: end of map not found (column 2)"},
    {"top_sequence", "- platform\n- ip\n",
     "configs/cfg.yaml:1: expected a mapping of keys (platform, ip, display, scene) at the top level, got a "
     "sequence of 2"},
    {"top_scalar", "just some words\n",
     "configs/cfg.yaml:1: expected a mapping of keys (platform, ip, display, scene) at the top level, got "
     "\"just some words\""},
    {"two_documents", "platform: {}\n---\nscene: {}\n",
     "configs/cfg.yaml:3: expected one YAML document, found 2"},
    {"binary", "platform:\n  fid\x01lity: at\n", "configs/cfg.yaml:2: not a text file (byte 0x01 at column 6)"},
};

INSTANTIATE_TEST_SUITE_P(Loader, FileErrors, ::testing::ValuesIn(kFileCases),
                         [](const auto& info) { return std::string(info.param.name); });

// Wider ports allow a larger frame (the thesis's 9 x 8 bits cap it at 512 x 256).
TEST(FileErrors, WiderPortsAllowALargerResolution) {
  const Config c = parse_config(
      "platform:\n  resolution: {width: 640, height: 480}\n  ports: {x_bits: 10, y_bits: 9}\n"
      "display:\n  double_buffer: false\n",
      "configs/cfg.yaml");
  EXPECT_EQ(c.platform.resolution.width, 640);
  EXPECT_EQ(c.platform.ports.y_bits, 9);
  EXPECT_EQ(error_of("platform:\n  resolution: {width: 512, height: 256}\n"), "(no error)");
}

TEST(FileErrors, MembersCarryTheParts) {
  try {
    parse_config("platform:\n  fidelity: fast\n", "x.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file, "x.yaml");
    EXPECT_EQ(e.line, 2);
    EXPECT_EQ(e.key, "platform.fidelity");
    EXPECT_EQ(e.message, "expected one of reference, lt, at, cycle, got \"fast\"");
  }
}

TEST(FileErrors, WhatIsOneLineWhateverThePartsHold) {
  const InputError e("a\nb.yaml", 3, "k", "first\nsecond");
  EXPECT_STREQ(e.what(), "a b.yaml:3: k: first second");
  EXPECT_EQ(e.message, "first\nsecond");
  EXPECT_STREQ(InputError("m.obj", 0, "", "no edges").what(), "m.obj: no edges");
}

TEST(FileErrors, BinaryWithNulByte) {
  const std::string text("scene:\n  frames: 1\n\x7f" "ELF\0\0\x02", 26);
  EXPECT_EQ(error_of(text), "configs/cfg.yaml:3: not a text file (byte 0x00 at column 5)");
}

// yaml-cpp calls a tab in the indentation "illegal map value" (or whatever
// the tab makes of the structure): the error names the tab.
TEST(FileErrors, TabInTheIndentation) {
  const std::pair<const char*, int> cases[] = {{"platform:\n  fidelity: at\nscene:\n\tframes: 2\n", 4},
                                               {"scene:\n  frames: 2\n \t# a comment\n", 3}};
  for (const auto& [text, line] : cases) {
    try {
      parse_config(text, "t.yaml");
      ADD_FAILURE() << "no error for " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("a tab in the indentation (column "), std::string::npos) << e.what();
      EXPECT_EQ(e.line, line) << e.what();
    }
  }
  // A tab elsewhere (in a value, after the indentation) is YAML's business.
  EXPECT_EQ(parse_config("scene:\n  model: \"a\\tb.obj\"\n  frames: 3\n", "t.yaml").scene.frames, 3);
}

// An empty file or one of comments only is not a config (it would run the
// defaults); text given to parse_config is the caller's business.
TEST(FileErrors, EmptyConfigFile) {
  const std::string dir = ::testing::TempDir();
  for (const char* text : {"", "# nothing\n\n# here\n", "---\n"}) {
    const std::string p = dir + "/empty_config_test.yaml";
    std::ofstream(p) << text;
    try {
      load_config(p);
      ADD_FAILURE() << "no error for \"" << text << "\"";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), p + ": empty config: no keys, only comments or nothing (configs/default.yaml "
                                           "sets every key; vp keys lists them)");
    }
    std::remove(p.c_str());
  }
}

TEST(FileErrors, MissingFileAndDirectory) {
  try {
    load_config("/nonexistent/gfx3d.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/gfx3d.yaml: cannot open config: No such file or directory");
  }
  const std::string dir = ::testing::TempDir();
  try {
    load_config(dir);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir + ": cannot read config: is a directory");
  }
}

// A read that fails after the open is an error, not an empty config: Linux's
// /proc/self/mem opens, and reading it at offset 0 (no page mapped there)
// fails with EIO.
TEST(FileErrors, AReadErrorIsReportedNotReadAsEmpty) {
  try {
    load_config("/proc/self/mem");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/proc/self/mem: cannot read config: Input/output error");
  }
}

// --- --set overrides -------------------------------------------------------

struct SetCase {
  const char* name;
  const char* override_text;
  const char* what;
};
void PrintTo(const SetCase& c, std::ostream* os) { *os << c.name; }

class SetErrors : public ::testing::TestWithParam<SetCase> {};

TEST_P(SetErrors, NameTheOverride) {
  EXPECT_EQ(error_of("platform:\n  fidelity: at\n", {"platform.fidelity=lt", GetParam().override_text}),
            GetParam().what);
}

const SetCase kSetCases[] = {
    {"bad_value", "platform.fidelity=fast",
     "--set platform.fidelity=fast: platform.fidelity: expected one of reference, lt, at, cycle, got \"fast\""},
    {"unknown_key", "platform.fidelty=at",
     "--set platform.fidelty=at: platform.fidelty: unknown key (did you mean platform.fidelity?)"},
    {"unknown_deep_key", "ip.clipper.pipelined=true",
     "--set ip.clipper.pipelined=true: ip.clipper.pipelined: unknown key (expected one of clock, latency_cycles, "
     "ii_cycles, fifo_depth, almost_full under ip.clipper)"},
    {"no_equals", "platform.fidelity",
     "--set platform.fidelity: expected KEY=VALUE (for example platform.fidelity=at)"},
    {"no_key", "=at", "--set =at: expected KEY=VALUE (for example platform.fidelity=at)"},
    {"not_yaml", "scene.camera.eye=[0, 0",
     "--set scene.camera.eye=[0, 0: scene.camera.eye: value is not valid YAML: end of sequence flow not found"},
    {"empty_value", "scene.frames=", "--set scene.frames=: scene.frames: expected an integer, got no value"},
    {"out_of_range", "ip.clipper.fifo_depth=0",
     "--set ip.clipper.fifo_depth=0: ip.clipper.fifo_depth: expected an integer in [1, 65536], got 0"},
    {"rule", "ip.clipper.almost_full=17",
     "--set ip.clipper.almost_full=17: ip.clipper.almost_full: ip.clipper.almost_full (17) must not exceed "
     "ip.clipper.fifo_depth (16)"},
    {"section_needs_mapping", "scene.camera=5",
     "--set scene.camera=5: scene.camera: expected a mapping (keys eye, target, up, fov_y_deg, near, far, projection, path), got 5"},
    {"inside_section_value", "scene.camera={eye: [0, 0, 5], fov: 30}",
     "--set scene.camera={eye: [0, 0, 5], fov: 30}: scene.camera.fov: unknown key (expected one of eye, target, "
     "up, fov_y_deg, near, far, projection, path under scene.camera)"},
};

INSTANTIATE_TEST_SUITE_P(Loader, SetErrors, ::testing::ValuesIn(kSetCases),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(SetErrors, MembersHaveNoLine) {
  try {
    parse_config("", "x.yaml", {"scene.frames=0"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file, "--set scene.frames=0");
    EXPECT_EQ(e.line, 0);
    EXPECT_EQ(e.key, "scene.frames");
  }
}

TEST(SetErrors, RuleBrokenByTheFileIsReportedAtTheFileEvenAfterOverrides) {
  // The file sets far below the default near; an override of another key
  // does not move the blame.
  EXPECT_EQ(error_of("scene:\n  camera:\n    far: 0.5\n", {"platform.fidelity=at"}),
            "configs/cfg.yaml:3: scene.camera.far: scene.camera.far (0.5) must be greater than "
            "scene.camera.near (1)");
}

// --- the processor's keys at fidelity reference -------------------------------

// No processor runs at reference: a platform.cpu.* key off its default would
// be ignored, so it is refused where it was set; at its default (as
// configs/default.yaml and the config.yaml vp run writes give every key) it
// is fine.
TEST(ProcessorKeys, OffTheirDefaultAtReferenceAreRefusedWhereSet) {
  const std::string tail = " would be ignored: set platform.fidelity to lt, at or cycle, or leave platform.cpu.* at "
                           "their defaults";
  EXPECT_EQ(error_of("platform:\n  fidelity: reference\n  cpu:\n    isa: rv32\n"),
            "configs/cfg.yaml:4: platform.cpu.isa: no processor runs at platform.fidelity reference, so rv32" + tail);
  // The fidelity at its default (reference) counts the same.
  EXPECT_EQ(error_of("platform:\n  cpu:\n    memory_bytes: 0x20000\n"),
            "configs/cfg.yaml:3: platform.cpu.memory_bytes: no processor runs at platform.fidelity reference, so "
            "131072" + tail);
  EXPECT_EQ(error_of("platform:\n  cpu: {scene_base: 0x20000000}\n"),
            "configs/cfg.yaml:2: platform.cpu.scene_base: no processor runs at platform.fidelity reference, so "
            "0x20000000" + tail);
  // From an override: the override is named.
  EXPECT_EQ(error_of("platform:\n  fidelity: at\n", {"platform.cpu.cpi=2", "platform.fidelity=reference"}),
            "--set platform.cpu.cpi=2: platform.cpu.cpi: no processor runs at platform.fidelity reference, so 2" +
                tail);
  EXPECT_EQ(error_of("scene:\n  frames: 1\n", {"platform.cpu.firmware=my.elf"}),
            "--set platform.cpu.firmware=my.elf: platform.cpu.firmware: no processor runs at platform.fidelity "
            "reference, so my.elf" + tail);
  EXPECT_EQ(error_of("platform:\n  cpu:\n    bus_cycles_per_access: 4\n"),
            "configs/cfg.yaml:3: platform.cpu.bus_cycles_per_access: no processor runs at platform.fidelity "
            "reference, so 4" + tail);
}

TEST(ProcessorKeys, AtTheirDefaultAtReferenceOrAnyValueAboveItAreFine) {
  EXPECT_EQ(error_of("platform:\n  fidelity: reference\n  cpu:\n    isa: host\n    firmware: example\n"
                     "    cpi: 1\n    memory_base: 0\n"),
            "(no error)");
  for (const char* level : {"lt", "at", "cycle"})
    EXPECT_EQ(error_of(std::string("platform:\n  fidelity: ") + level + "\n  cpu:\n    isa: rv32\n    cpi: 2\n"),
              "(no error)")
        << level;
}

TEST(ProcessorKeys, DefaultOverridesLetAToolDeriveAReferenceRun) {
  // What sweep, tradeoff and bench add when they run a config at reference.
  std::vector<std::string> set = {"platform.fidelity=reference"};
  const std::vector<std::string> d = processor_default_overrides();
  set.insert(set.end(), d.begin(), d.end());
  EXPECT_THAT(d, ::testing::Contains("platform.cpu.isa=host"));
  EXPECT_THAT(d, ::testing::Contains("platform.cpu.firmware=example"));
  EXPECT_THAT(d, ::testing::Contains("platform.cpu.scene_base=0x10000000"));
  const std::string yaml = "platform:\n  fidelity: at\n  cpu:\n    isa: rv32\n    cpi: 3\n    memory_bytes: 0x20000\n";
  EXPECT_NE(error_of(yaml, {"platform.fidelity=reference"}), "(no error)");
  const Config c = parse_config(yaml, "configs/cfg.yaml", set);
  EXPECT_EQ(c.platform.cpu.isa, Isa::host);
  EXPECT_EQ(c.platform.cpu.cpi, 1.0);
  EXPECT_EQ(c.platform.cpu.memory_bytes, Config{}.platform.cpu.memory_bytes);
}

}  // namespace
}  // namespace gfx::config
