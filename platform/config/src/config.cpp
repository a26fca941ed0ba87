// SPDX-License-Identifier: Apache-2.0
#include "gfx/config/config.h"

#include <filesystem>
#include <stdexcept>

#include "enum_names.h"

namespace gfx::config {

double Clocks::mhz(const std::string& domain) const {
  if (domain == "sys") return sys_mhz;
  if (domain == "zbt") return zbt_mhz;
  if (domain == "vga") return vga_mhz;
  if (domain == "cpu") return cpu_mhz;
  if (domain == "matrix") return matrix_mhz;
  if (domain == "clipper") return clipper_mhz;
  if (domain == "raster") return raster_mhz;
  throw std::out_of_range("no clock domain named \"" + domain + "\"");
}

const std::vector<std::string>& stage_names() {
  static const std::vector<std::string> names = {"input",      "world",  "view",         "clipper",
                                                 "projection", "screen", "float_to_int", "rasterizer"};
  return names;
}

bool stage_in(StageSet set, const std::string& stage) {
  switch (set) {
    case StageSet::every_stage: return true;
    case StageSet::matrix_units: return stage == "world" || stage == "view" || stage == "projection" || stage == "screen";
    case StageSet::rasterizer_only: break;
  }
  return stage == "rasterizer";
}

const std::vector<StageKey>& stage_keys() {
  static const std::vector<StageKey> keys = {
#define GFX_STAGE_ROW(key, default_value, lo, hi, set, doc) {#key, &StageConfig::key, lo, hi, StageSet::set, doc},
      GFX_STAGE_KEYS(GFX_STAGE_ROW)
#undef GFX_STAGE_ROW
  };
  return keys;
}

std::map<std::string, StageConfig> default_stages() {
  // A matrix transformation unit: multiplier 23 cycles + input FIFO 3 = 26,
  // plus 16 for the optional divide by w; not pipelined (ii = latency).
  StageConfig matrix;
  matrix.latency_cycles = 26;
  matrix.ii_cycles = 26;
  matrix.divide_latency_cycles = 16;

  StageConfig clipper;
  clipper.latency_cycles = 30;
  clipper.ii_cycles = 30;

  StageConfig rasterizer;  // 10 cycles of line set-up, then one pixel a cycle
  rasterizer.latency_cycles = 10;
  rasterizer.ii_cycles = 10;
  rasterizer.cycles_per_pixel = 1;

  return {{"input", StageConfig{}},     {"world", matrix},  {"view", matrix},
          {"clipper", clipper},         {"projection", matrix}, {"screen", matrix},
          {"float_to_int", StageConfig{}}, {"rasterizer", rasterizer}};
}

StageConfig& Ip::stage(const std::string& name) {
  auto it = stages.find(name);
  if (it == stages.end()) throw std::out_of_range("no pipeline stage named \"" + name + "\"");
  return it->second;
}

const StageConfig& Ip::stage(const std::string& name) const {
  auto it = stages.find(name);
  if (it == stages.end()) throw std::out_of_range("no pipeline stage named \"" + name + "\"");
  return it->second;
}

std::string Config::resolve_path(const std::string& p) const {
  std::filesystem::path fp(p);
  if (fp.is_absolute()) return p;
  return (std::filesystem::path(dir.empty() ? "." : dir) / fp).lexically_normal().string();
}

InputError Config::error_at(const std::string& key, const std::string& message) const {
  auto it = origins.find(key);
  if (it != origins.end()) return InputError(it->second.file, it->second.line, key, message);
  return InputError(path.empty() ? "(defaults)" : path, 0, key, message);
}

std::string fidelity_name(Fidelity f) { return detail::name_of(f); }
std::string display_mode_name(DisplayMode m) { return detail::name_of(m); }
std::string projection_name(Projection p) { return detail::name_of(p); }
std::string isa_name(Isa i) { return detail::name_of(i); }
std::string elaborate_name(Elaborate e) { return detail::name_of(e); }
std::string primitive_name(Primitive p) { return detail::name_of(p); }

std::vector<Object> Scene::objects() const {
  if (!object_list.empty()) return object_list;
  Object o;
  o.model = model;
  o.transform = transform;
  o.color = color;
  o.animation = animation;
  return {o};
}

}  // namespace gfx::config
