// SPDX-License-Identifier: Apache-2.0
// The key table. Defaults are not written here: they are what a
// default-constructed Config holds (config.h), read back through `get`.
#include "gfx/config/schema.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <type_traits>
#include <utility>

#include <fmt/format.h>

#include "enum_names.h"

namespace gfx::config {

namespace {

// Value <-> member conversions, one overload per member type; an enum as
// its name (enum_names.h).
Value to_value(bool v) { return v; }
Value to_value(int v) { return static_cast<long long>(v); }
Value to_value(std::uint32_t v) { return static_cast<long long>(v); }
Value to_value(double v) { return v; }
Value to_value(const std::string& v) { return v; }
Value to_value(const glm::dvec3& v) { return v; }
Value to_value(const Rgb& v) { return v; }
Value to_value(const Lines2d& v) { return v; }
Value to_value(numeric::Format v) { return std::string(numeric::format_name(v)); }
template <class E, class = std::enable_if_t<std::is_enum_v<E>>>
Value to_value(E v) {
  return detail::name_of(v);
}

void from_value(const Value& v, bool& out) { out = std::get<bool>(v); }
void from_value(const Value& v, int& out) { out = static_cast<int>(std::get<long long>(v)); }
void from_value(const Value& v, std::uint32_t& out) {
  out = static_cast<std::uint32_t>(std::get<long long>(v));
}
void from_value(const Value& v, double& out) { out = std::get<double>(v); }
void from_value(const Value& v, std::string& out) { out = std::get<std::string>(v); }
void from_value(const Value& v, glm::dvec3& out) { out = std::get<glm::dvec3>(v); }
void from_value(const Value& v, Rgb& out) { out = std::get<Rgb>(v); }
void from_value(const Value& v, Lines2d& out) { out = std::get<Lines2d>(v); }
void from_value(const Value& v, numeric::Format& out) {
  numeric::parse_format(std::get<std::string>(v), out);
}
template <class E, class = std::enable_if_t<std::is_enum_v<E>>>
void from_value(const Value& v, E& out) {
  detail::value_of(std::get<std::string>(v), out);
}

struct Table {
  std::vector<KeySpec> keys;

  // A key of the config: `ref` is a generic lambda returning the member for
  // a (const) Config&.
  // The key of a config enum takes its names (enum_names.h) as choices.
  template <class Ref>
  KeySpec& add(std::string path, KeyType type, std::string doc, Ref ref) {
    KeySpec& k = add_key(std::move(path), type, std::move(doc));
    k.get = [ref](const Config& c) { return to_value(ref(c)); };
    k.set = [ref](Config& c, const Value& v) { from_value(v, ref(c)); };
    using Member = std::decay_t<decltype(ref(std::declval<Config&>()))>;
    if constexpr (std::is_enum_v<Member> && !std::is_same_v<Member, numeric::Format>)
      k.choices = detail::all_names<Member>();
    return k;
  }
  // A key of a list's items: `ref` returns the member for (Config&, index).
  template <class Ref>
  KeySpec& add_item(std::string path, KeyType type, std::string doc, Ref ref) {
    KeySpec& k = add_key(std::move(path), type, std::move(doc));
    k.get_at = [ref](const Config& c, std::size_t i) { return to_value(ref(c, i)); };
    k.set_at = [ref](Config& c, std::size_t i, const Value& v) { from_value(v, ref(c, i)); };
    return k;
  }

 private:
  KeySpec& add_key(std::string path, KeyType type, std::string doc) {
    KeySpec& k = keys.emplace_back();
    k.path = std::move(path);
    k.type = type;
    k.doc = std::move(doc);
    return k;
  }
};

KeySpec& positive(KeySpec& k) {
  k.min = 0.0;
  k.min_exclusive = true;
  return k;
}

KeySpec& between(KeySpec& k, double lo, double hi, std::string note = {}) {
  k.min = lo;
  k.max = hi;
  k.range_note = std::move(note);
  return k;
}

KeySpec& choices(KeySpec& k, std::vector<std::string> names) {
  k.choices = std::move(names);
  return k;
}

const std::vector<std::string> kClockDomains = {"sys", "zbt", "vga", "cpu", "matrix", "clipper", "raster"};

std::vector<KeySpec> build() {
  Table t;
  constexpr double kMaxCycles = 1e6;

  t.add("platform.fidelity", KeyType::choice,
        "how time is modelled: reference (no time), lt, at, cycle (docs/design.md)",
        [](auto& c) -> auto& { return c.platform.fidelity; });
  choices(t.add("platform.number_format", KeyType::choice, "arithmetic of the pipeline",
                [](auto& c) -> auto& { return c.platform.number_format; }),
          {"float18", "float32", "double"});
  positive(t.add("platform.clocks.sys_mhz", KeyType::real, "sys_clk: the top module (5.897 ns)",
                 [](auto& c) -> auto& { return c.platform.clocks.sys_mhz; }));
  positive(t.add("platform.clocks.zbt_mhz", KeyType::real, "zbt_clk: the ZBT SRAM and its controller",
                 [](auto& c) -> auto& { return c.platform.clocks.zbt_mhz; }));
  positive(t.add("platform.clocks.vga_mhz", KeyType::real, "vga_clk: the DVI pixel clock (640 x 480 at 60 Hz)",
                 [](auto& c) -> auto& { return c.platform.clocks.vga_mhz; }));
  positive(t.add("platform.clocks.cpu_mhz", KeyType::real, "the MicroBlaze and its bus",
                 [](auto& c) -> auto& { return c.platform.clocks.cpu_mhz; }));
  positive(t.add("platform.clocks.matrix_mhz", KeyType::real,
                 "clock: matrix -- the matrix transformation units alone (thesis: 309 MHz)",
                 [](auto& c) -> auto& { return c.platform.clocks.matrix_mhz; }));
  positive(t.add("platform.clocks.clipper_mhz", KeyType::real, "clock: clipper -- the clipper alone (thesis: 176 MHz)",
                 [](auto& c) -> auto& { return c.platform.clocks.clipper_mhz; }));
  positive(t.add("platform.clocks.raster_mhz", KeyType::real,
                 "clock: raster -- the rasterizer alone (thesis: 170 MHz)",
                 [](auto& c) -> auto& { return c.platform.clocks.raster_mhz; }));
  positive(t.add("platform.quantum_ns", KeyType::real, "lt: temporal-decoupling quantum of the CPU",
                 [](auto& c) -> auto& { return c.platform.quantum_ns; }));
  t.add("platform.max_sim_time_ms", KeyType::real,
        "a run that reaches this simulated time is stopped (a hung firmware); 0 = no limit",
        [](auto& c) -> auto& { return c.platform.max_sim_time_ms; })
      .min = 0.0;
  t.add("platform.cycle_skip_idle", KeyType::boolean,
        "cycle: skip edges where nothing can change (exact; false evaluates every edge)",
        [](auto& c) -> auto& { return c.platform.cycle_skip_idle; });
  // The resolution's upper bound is the port width's (a rule in
  // load_config.cpp); 65536 is what 16-bit ports hold.
  between(t.add("platform.resolution.width", KeyType::integer, "frame width in pixels (<= 2^ports.x_bits)",
                [](auto& c) -> auto& { return c.platform.resolution.width; }),
          1, 65536);
  between(t.add("platform.resolution.height", KeyType::integer, "frame height in pixels (<= 2^ports.y_bits)",
                [](auto& c) -> auto& { return c.platform.resolution.height; }),
          1, 65536);
  between(t.add("platform.ports.x_bits", KeyType::integer, "width of the rasterizer's x port (thesis: 9 bits)",
                [](auto& c) -> auto& { return c.platform.ports.x_bits; }),
          1, 16);
  between(t.add("platform.ports.y_bits", KeyType::integer, "width of the rasterizer's y port (thesis: 8 bits)",
                [](auto& c) -> auto& { return c.platform.ports.y_bits; }),
          1, 16);
  t.add("platform.elaborate", KeyType::choice,
        "scene: only the units the scene uses; minimal: no clipper either where none is needed; all (same frames)",
        [](auto& c) -> auto& { return c.platform.elaborate; });
  {
    KeySpec& k = t.add("platform.register_base", KeyType::integer, "bus address of the register bank",
                       [](auto& c) -> auto& { return c.platform.register_base; });
    between(k, 0, 4294967292.0, "a 32-bit bus address");
    k.multiple_of = 4;
    k.hex = true;
  }
  between(t.add("platform.cpu.bus_cycles_per_access", KeyType::integer, "CPU clock cycles per bus access",
                [](auto& c) -> auto& { return c.platform.cpu.bus_cycles_per_access; }),
          1, kMaxCycles);
  t.add("platform.cpu.isa", KeyType::choice,
        "the processor of the example firmware: host code, or rv32 (the instruction-set simulator)",
        [](auto& c) -> auto& { return c.platform.cpu.isa; });
  t.add("platform.cpu.firmware", KeyType::string,
        "example (draws the scene, on platform.cpu.isa), or an RV32 ELF or host .so relative to this config",
        [](auto& c) -> auto& { return c.platform.cpu.firmware; })
      .file_path = true;
  {
    KeySpec& k = t.add("platform.cpu.cpi", KeyType::real, "rv32: clock cycles per instruction, bus accesses aside",
                       [](auto& c) -> auto& { return c.platform.cpu.cpi; });
    between(k, 0, 1000);
    k.min_exclusive = true;
  }
  auto page_address = [&](const char* path, const char* doc, auto ref) {
    KeySpec& k = t.add(path, KeyType::integer, doc, ref);
    between(k, 0, 4294963200.0, "a 32-bit address");
    k.multiple_of = 4096;
    k.hex = true;
  };
  page_address("platform.cpu.memory_base", "rv32: local memory (code, data, stack) at this address",
               [](auto& c) -> auto& { return c.platform.cpu.memory_base; });
  {
    KeySpec& k = t.add("platform.cpu.memory_bytes", KeyType::integer, "rv32: size of the local memory",
                       [](auto& c) -> auto& { return c.platform.cpu.memory_bytes; });
    between(k, 4096, 268435456.0, "4 KiB to 256 MiB");
    k.multiple_of = 4096;
  }
  page_address("platform.cpu.scene_base", "rv32: where the scene image is placed (gfx3d_scene())",
               [](auto& c) -> auto& { return c.platform.cpu.scene_base; });

  for (const std::string& s : stage_names()) {
    const std::string p = "ip." + s + ".";
    choices(t.add(p + "clock", KeyType::choice, "clock domain (platform.clocks.<name>_mhz)",
                  [s](auto& c) -> auto& { return c.ip.stage(s).clock; }),
            kClockDomains);
    for (const StageKey& key : stage_keys())
      if (stage_in(key.stages, s))
        between(t.add(p + key.name, KeyType::integer, key.doc,
                      [s, m = key.member](auto& c) -> auto& { return c.ip.stage(s).*m; }),
                key.min, key.max);
  }
  between(t.add("ip.zbt.words", KeyType::integer, "ZBT SRAM size in 36-bit words",
                [](auto& c) -> auto& { return c.ip.zbt.words; }),
          1, 262144, "zbt_addr is 18 bits");

  t.add("display.mode", KeyType::choice,
        "frame: capture each frame; timed: scan out at pixel timing; off",
        [](auto& c) -> auto& { return c.display.mode; });
  t.add("display.double_buffer", KeyType::boolean, "draw into one buffer while the other is shown",
        [](auto& c) -> auto& { return c.display.double_buffer; });

  t.add("scene.model", KeyType::string, "cube, grid, sphere, none, or an OBJ file relative to this config",
        [](auto& c) -> auto& { return c.scene.model; })
      .file_path = true;
  between(t.add("scene.model_params.sphere.triangles", KeyType::integer,
                "triangles of the built-in UV sphere (exact when even)",
                [](auto& c) -> auto& { return c.scene.model_params.sphere_triangles; }),
          6, 10000000);
  between(t.add("scene.model_params.grid.cells", KeyType::integer, "cells per side of the built-in grid",
                [](auto& c) -> auto& { return c.scene.model_params.grid_cells; }),
          1, 1000);
  t.add("scene.transform.translate", KeyType::vec3, "[x, y, z], applied last",
        [](auto& c) -> auto& { return c.scene.transform.translate; });
  t.add("scene.transform.rotate_deg", KeyType::vec3, "[x, y, z] degrees: Rz * Ry * Rx, right-handed",
        [](auto& c) -> auto& { return c.scene.transform.rotate_deg; });
  t.add("scene.transform.scale", KeyType::scale, "a number, or [x, y, z]; applied first",
        [](auto& c) -> auto& { return c.scene.transform.scale; });
  t.add("scene.camera.eye", KeyType::vec3, "camera position (right-handed world space)",
        [](auto& c) -> auto& { return c.scene.camera.eye; });
  t.add("scene.camera.target", KeyType::vec3, "the point the camera looks at",
        [](auto& c) -> auto& { return c.scene.camera.target; });
  t.add("scene.camera.up", KeyType::vec3, "up direction (not along eye -> target)",
        [](auto& c) -> auto& { return c.scene.camera.up; });
  {
    KeySpec& k = t.add("scene.camera.fov_y_deg", KeyType::real, "vertical field of view, as gluPerspective",
                       [](auto& c) -> auto& { return c.scene.camera.fov_y_deg; });
    between(k, 0, 180);
    k.min_exclusive = k.max_exclusive = true;
  }
  positive(t.add("scene.camera.near", KeyType::real, "near plane distance (> 0)",
                 [](auto& c) -> auto& { return c.scene.camera.near; }));
  positive(t.add("scene.camera.far", KeyType::real, "far plane distance (> near)",
                 [](auto& c) -> auto& { return c.scene.camera.far; }));
  t.add("scene.camera.projection", KeyType::choice,
        "perspective (thesis Table 3.2 volume) or parallel (Table 3.1; no divide by w)",
        [](auto& c) -> auto& { return c.scene.camera.projection; });
  t.add("scene.color", KeyType::rgb, "line colour [r, g, b], 0-255",
        [](auto& c) -> auto& { return c.scene.color; });
  t.add("scene.background", KeyType::rgb, "background colour [r, g, b], 0-255",
        [](auto& c) -> auto& { return c.scene.background; });
  between(t.add("scene.frames", KeyType::integer, "frames to draw",
                [](auto& c) -> auto& { return c.scene.frames; }),
          1, 1000000);
  t.add("scene.animation.rotate_deg_per_frame", KeyType::vec3, "frame k adds k * this to rotate_deg",
        [](auto& c) -> auto& { return c.scene.animation.rotate_deg_per_frame; });
  t.add("scene.animation.translate_per_frame", KeyType::vec3, "frame k adds k * this to translate",
        [](auto& c) -> auto& { return c.scene.animation.translate_per_frame; });
  t.add("scene.primitive", KeyType::choice,
        "line_list: two vertices an edge; line_strip: strips through the edges, one vertex a line",
        [](auto& c) -> auto& { return c.scene.primitive; });
  t.add("scene.lines_2d", KeyType::lines2d, "2D lines [[x0, y0, x1, y1], ...] in pixels, drawn in 2D mode",
        [](auto& c) -> auto& { return c.scene.lines_2d; });
  t.add("scene.color_2d", KeyType::rgb, "colour of the 2D lines [r, g, b], 0-255",
        [](auto& c) -> auto& { return c.scene.color_2d; });
  return std::move(t.keys);
}

std::vector<ListSpec> build_lists() {
  std::vector<ListSpec> lists;
  {
    ListSpec l;
    l.path = "scene.objects";
    l.doc = "several objects, each {model, transform, color, animation}; replaces scene.model and its keys";
    l.size = [](const Config& c) { return c.scene.object_list.size(); };
    l.resize = [](Config& c, std::size_t n) { c.scene.object_list.resize(n); };
    Table t;
    t.add_item("model", KeyType::string, "cube, grid, sphere, or an OBJ file relative to this config",
          [](auto& c, std::size_t i) -> auto& { return c.scene.object_list.at(i).model; })
        .file_path = true;
    t.add_item("transform.translate", KeyType::vec3, "[x, y, z], applied last",
          [](auto& c, std::size_t i) -> auto& { return c.scene.object_list.at(i).transform.translate; });
    t.add_item("transform.rotate_deg", KeyType::vec3, "[x, y, z] degrees: Rz * Ry * Rx, right-handed",
          [](auto& c, std::size_t i) -> auto& { return c.scene.object_list.at(i).transform.rotate_deg; });
    t.add_item("transform.scale", KeyType::scale, "a number, or [x, y, z]; applied first",
          [](auto& c, std::size_t i) -> auto& { return c.scene.object_list.at(i).transform.scale; });
    t.add_item("color", KeyType::rgb, "line colour [r, g, b], 0-255",
          [](auto& c, std::size_t i) -> auto& { return c.scene.object_list.at(i).color; });
    t.add_item("animation.rotate_deg_per_frame", KeyType::vec3, "frame k adds k * this to rotate_deg",
          [](auto& c, std::size_t i) -> auto& { return c.scene.object_list.at(i).animation.rotate_deg_per_frame; });
    t.add_item("animation.translate_per_frame", KeyType::vec3, "frame k adds k * this to translate",
          [](auto& c, std::size_t i) -> auto& { return c.scene.object_list.at(i).animation.translate_per_frame; });
    l.items = std::move(t.keys);
    l.required = {"model"};
    lists.push_back(std::move(l));
  }
  {
    ListSpec l;
    l.path = "scene.camera.path";
    l.doc = "key positions {frame, eye, target}; eye and target are linear between keys";
    l.size = [](const Config& c) { return c.scene.camera.path.size(); };
    l.resize = [](Config& c, std::size_t n) { c.scene.camera.path.resize(n); };
    Table t;
    between(t.add_item("frame", KeyType::integer, "the frame this key holds at",
                  [](auto& c, std::size_t i) -> auto& { return c.scene.camera.path.at(i).frame; }),
            0, 1000000);
    t.add_item("eye", KeyType::vec3, "camera position at that frame",
          [](auto& c, std::size_t i) -> auto& { return c.scene.camera.path.at(i).eye; });
    t.add_item("target", KeyType::vec3, "the point looked at at that frame",
          [](auto& c, std::size_t i) -> auto& { return c.scene.camera.path.at(i).target; });
    l.items = std::move(t.keys);
    l.required = {"frame", "eye", "target"};
    lists.push_back(std::move(l));
  }
  return lists;
}

}  // namespace

const std::vector<KeySpec>& schema() {
  static const std::vector<KeySpec> table = build();
  return table;
}

const std::vector<ListSpec>& list_schema() {
  static const std::vector<ListSpec> lists = build_lists();
  return lists;
}

}  // namespace gfx::config
