// SPDX-License-Identifier: Apache-2.0
// The platform configuration: every key of a YAML platform config as a typed
// member, with the defaults of the thesis's microarchitecture
// (docs/design.md). A default-constructed Config is the default
// configuration; configs/default.yaml spells out the same values.
//
// Keys and their types, ranges and one-line descriptions live in one table
// (gfx/config/schema.h); load_config() validates a file and --set overrides
// against it. Dotted key paths mirror the members:
//   platform.clocks.sys_mhz            -> Config::platform.clocks.sys_mhz
//   ip.clipper.ii_cycles               -> Config::ip.stages.at("clipper").ii_cycles
//   scene.camera.eye                   -> Config::scene.camera.eye
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "gfx/config/input_error.h"
#include "gfx/numeric/number_format.h"

namespace gfx::config {

// platform.fidelity: which model draws. reference is the untimed C++ model
// (no SystemC); lt, at and cycle run the SystemC platform with its stages
// timed at that pipeline::TimingLevel (gfx/top/platform.h: timing_level()).
enum class Fidelity { reference, lt, at, cycle };
enum class DisplayMode { frame, timed, off };
// scene.camera.projection: Foley's perspective or parallel (orthographic) view.
enum class Projection { perspective, parallel };
// platform.elaborate: the modules the scene needs (scene) or every module (all).
enum class Elaborate { scene, all, minimal };

// Clock domains a stage can run in: "sys", "zbt", "vga", "cpu", and the
// thesis's per-unit clocks "matrix" (309 MHz), "clipper" (176), "raster" (170).
struct Clocks {
  double sys_mhz = 169.578;
  double zbt_mhz = 169.578;
  double vga_mhz = 25.175;
  double cpu_mhz = 100.0;
  double matrix_mhz = 309.0;
  double clipper_mhz = 176.0;
  double raster_mhz = 170.0;

  // Frequency of a named domain; throws std::out_of_range for another name.
  double mhz(const std::string& domain) const;
};

struct Resolution {
  int width = 320;   // <= 2^ports.x_bits (512 with the thesis's 9-bit x port)
  int height = 240;  // <= 2^ports.y_bits (256 with its 8-bit y port)
};

// Widths of the rasterizer's coordinate ports (thesis: x 9 bits, y 8 bits).
// Widening them is the only way to a resolution beyond 512 x 256.
struct Ports {
  int x_bits = 9;
  int y_bits = 8;
};

// platform.cpu.isa: the processor that runs the example firmware: host
// code, or the RV32 instruction-set simulator (the example's RV32 build).
enum class Isa { host, rv32 };

struct Cpu {
  int bus_cycles_per_access = 2;  // CPU clock cycles per register access
  Isa isa = Isa::host;
  // "example" (the built-in example firmware, drawing the scene, on `isa`),
  // or a file relative to the config: an RV32 ELF (instruction-set
  // simulator) or a host shared object (.so). vp run --firmware overrides it.
  std::string firmware = "example";
  double cpi = 1.0;  // RV32: clock cycles per instruction (bus accesses not included)
  // RV32 memory map (4 KiB pages): local memory for code, data and stack,
  // and where the scene image is placed (xparameters.h has the defaults).
  std::uint32_t memory_base = 0x00000000u;
  std::uint32_t memory_bytes = 64 * 1024;
  std::uint32_t scene_base = 0x10000000u;
};

struct Platform {
  Fidelity fidelity = Fidelity::reference;
  numeric::Format number_format = numeric::Format::float18;
  Clocks clocks;
  double quantum_ns = 1000.0;  // lt: temporal-decoupling quantum
  // A run that reaches this simulated time is stopped (a firmware that
  // hangs); 0 = no limit. No standard scene comes near the default.
  double max_sim_time_ms = 1000.0;
  // cycle: skip clock edges at which nothing can change (exact: the same
  // results as evaluating every edge, faster).
  bool cycle_skip_idle = true;
  Resolution resolution;
  Ports ports;
  // scene: elaborate only the units the scene uses (a 2D-only scene has no
  // world, view, projection or screen unit; a parallel one no projection);
  // minimal: also no clipper where no line can leave the clip volume (this
  // changes the modelled hardware's timing); all: every unit. The frames are
  // the same in all three (gfx/program/elaboration_plan.h).
  Elaborate elaborate = Elaborate::scene;
  std::uint32_t register_base = 0x80000000u;
  Cpu cpu;
};

// The numeric keys of a pipeline stage, ip.<stage>.KEY, in the schema's
// order (after ip.<stage>.clock): X(KEY, DEFAULT, MIN, MAX, STAGES, DOC) is a
// StageConfig member with its built-in default, its range, the stages whose
// schema has it (StageSet) and its one-line description. A stage key is
// declared here and nowhere else in the config: the schema's rows come from
// stage_keys(); configs/default.yaml must list it (configs_test names the
// line it lacks); the module that uses it takes it from its StageConfig
// (gfx/top/stage_params.h). default_stages() holds the thesis's values where
// a stage's differ from DEFAULT.
#define GFX_STAGE_KEYS(X)                                                                                   \
  X(latency_cycles, 1, 1, 1e6, every_stage, "cycles from an item in to its result out")                     \
  X(ii_cycles, 1, 1, 1e6, every_stage, "initiation interval: 1 = pipelined, = latency = not")                \
  X(divide_latency_cycles, 0, 1, 1e6, matrix_units, "normalisation x/w, y/w, z/w (the VHDL LATENCY generic)") \
  X(cycles_per_pixel, 0, 1, 1e6, rasterizer_only, "cycles per pixel after the set-up")                      \
  X(fifo_depth, 16, 1, 65536, every_stage, "entries in the stage's input FIFO")                             \
  X(almost_full, 14, 1, 65536, every_stage, "FIFO level that drops pix_ready (<= fifo_depth)")

// One pipeline stage's keys, ip.<stage>.* (docs/design.md, stage
// parameters): plain numbers from the config, which the top turns into the
// stage's pipeline::StageParams (its clock period and cycles) for the
// pipeline::StageTiming that times it at a level. Keys that a stage does
// not have in the schema keep their DEFAULT (GFX_STAGE_KEYS).
struct StageConfig {
  std::string clock = "sys";  // clock domain, see Clocks
#define GFX_STAGE_MEMBER(key, default_value, ...) int key = default_value;
  GFX_STAGE_KEYS(GFX_STAGE_MEMBER)
#undef GFX_STAGE_MEMBER
};

// The stages that have a stage key in the schema.
enum class StageSet {
  every_stage,
  matrix_units,     // world, view, projection, screen
  rasterizer_only,
};
bool stage_in(StageSet set, const std::string& stage);

// A row of GFX_STAGE_KEYS.
struct StageKey {
  const char* name;  // "fifo_depth"
  int StageConfig::*member;
  double min, max;
  StageSet stages;
  const char* doc;
};
// Every row of GFX_STAGE_KEYS, in its order.
const std::vector<StageKey>& stage_keys();

// The stage names in pipeline order (also the order in stats.json).
const std::vector<std::string>& stage_names();

// The thesis's timings: input 1/1; world, view, screen 26/26 (multiplier 23
// + FIFO 3) with divide 16; projection the same; clipper 30/30; float_to_int
// 1/1; rasterizer 10/10 set-up + 1 cycle per pixel.
std::map<std::string, StageConfig> default_stages();

struct Zbt {
  std::uint32_t words = 262144;  // 256 K words of 36 bits (zbt_addr is 18 bits)
};

struct Ip {
  std::map<std::string, StageConfig> stages = default_stages();
  Zbt zbt;

  // The stage of that name; throws std::out_of_range for another name.
  StageConfig& stage(const std::string& name);
  const StageConfig& stage(const std::string& name) const;
};

struct Display {
  DisplayMode mode = DisplayMode::frame;
  bool double_buffer = true;
};

// RGB, each channel 0-255 (the frame buffer keeps 6 bits: c >> 2).
struct Rgb {
  int r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb& a, const Rgb& c) { return a.r == c.r && a.g == c.g && a.b == c.b; }
  friend bool operator!=(const Rgb& a, const Rgb& c) { return !(a == c); }
};

// Model matrix = T(translate) * Rz * Ry * Rx * S(scale) (docs/design.md, conventions).
struct Transform {
  glm::dvec3 translate{0.0, 0.0, 0.0};
  glm::dvec3 rotate_deg{0.0, 0.0, 0.0};
  glm::dvec3 scale{1.0, 1.0, 1.0};  // `scale: 2` in YAML means {2, 2, 2}
};

// gluPerspective conventions, right-handed; eye looks at target.
struct Camera {
  glm::dvec3 eye{0.0, 0.0, 4.0};
  glm::dvec3 target{0.0, 0.0, 0.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  double fov_y_deg = 45.0;
  double near = 1.0;
  double far = 10.0;
  // parallel: the view box is the frustum's cross-section at the target
  // (half height = |target - eye| * tan(fov_y / 2), half width = aspect * that)
  // from near to far; the canonical parallel volume (thesis Table 3.1).
  Projection projection = Projection::perspective;
  // scene.camera.path: key positions; frame k's eye and target are linear
  // between the keys around k (before the first / after the last: that key).
  // Empty: eye and target above for every frame.
  struct Key {
    int frame = 0;
    glm::dvec3 eye{0.0, 0.0, 4.0};
    glm::dvec3 target{0.0, 0.0, 0.0};
  };
  std::vector<Key> path;
};

struct ModelParams {
  int sphere_triangles = 2000;  // scene.model_params.sphere.triangles
  int grid_cells = 10;          // scene.model_params.grid.cells
};

struct Animation {
  glm::dvec3 rotate_deg_per_frame{0.0, 0.0, 0.0};  // frame k adds k * this to rotate_deg
  glm::dvec3 translate_per_frame{0.0, 0.0, 0.0};   // frame k adds k * this to translate
};

// 2D lines in screen space (pixels, origin top left): {x0, y0, x1, y1} each.
using Lines2d = std::vector<std::array<double, 4>>;
// One object of a scene: a mesh with its own transform, colour, animation.
struct Object {
  std::string model = "cube";  // built-in (cube, grid, sphere) or OBJ path relative to the config
  Transform transform;
  Rgb color{255, 255, 255};
  Animation animation;
};

// scene.primitive: how the host streams the edges.
enum class Primitive { line_list, line_strip };

struct Scene {
  // built-in (cube, grid, sphere), an OBJ path relative to the config, or
  // none (no 3D geometry; also when absent from a scene that has lines_2d)
  std::string model = "cube";
  ModelParams model_params;
  Transform transform;
  Camera camera;
  Rgb color{255, 255, 255};
  Rgb background{0, 0, 0};
  int frames = 1;
  Animation animation;
  Lines2d lines_2d;               // drawn in the accelerator's 2D mode, every frame
  Rgb color_2d{255, 255, 255};    // their colour
  // scene.objects: several objects; empty = the one object of the short
  // form above (model, transform, color, animation). objects() gives either.
  std::vector<Object> object_list;
  Primitive primitive = Primitive::line_list;

  std::vector<Object> objects() const;
};

// Where a key's value came from: a config file and line, or a --set override
// (file "--set KEY=VALUE", line 0).
struct Origin {
  std::string file;
  int line = 0;
};

struct Config {
  Platform platform;
  Ip ip;
  Display display;
  Scene scene;

  std::string path;  // the config file as given ("" for defaults only)
  std::string dir;   // its folder ("." if none), for relative paths in it
  // Every key set by the file or an override (dotted path -> where); keys
  // left at their defaults are absent.
  std::map<std::string, Origin> origins;

  // p if absolute, otherwise dir / p.
  std::string resolve_path(const std::string& p) const;
  // An InputError located where `key` was set (the config file and line, or
  // the --set override; the config file without a line for a default).
  InputError error_at(const std::string& key, const std::string& message) const;
};

// Loads a YAML platform config, applies "dotted.key=value" overrides in
// order (the value is YAML: --set scene.camera.eye=[0,0,5]), then checks the
// rules between keys (almost_full <= fifo_depth, near < far, ...). Throws
// InputError on any bad input.
Config load_config(const std::string& path, const std::vector<std::string>& overrides = {});

// The same from YAML text; `path` names it in errors and gives `dir`.
Config parse_config(const std::string& text, const std::string& path,
                    const std::vector<std::string>& overrides = {});

// Applies overrides to an existing config (e.g. the defaults), then the rules.
void apply_overrides(Config& c, const std::vector<std::string>& overrides);

// The effective config as YAML (every key, in schema order), optionally with
// each key's one-line description as a comment. to_json: gfx/config/json.h.
std::string dump_yaml(const Config& c, bool with_docs = false);

// Names used in YAML for the enums ("reference", "float18", "double", ...).
std::string fidelity_name(Fidelity f);
std::string display_mode_name(DisplayMode m);
std::string projection_name(Projection p);
std::string elaborate_name(Elaborate e);
std::string isa_name(Isa i);
std::string primitive_name(Primitive p);
// (number formats: numeric::format_name / numeric::parse_format)

}  // namespace gfx::config
