// SPDX-License-Identifier: Apache-2.0
// The names the config's enums have in YAML, one table an enum, in the
// order the schema lists them as choices: config.cpp's *_name() functions,
// the schema's choices and its conversion from a validated name all read
// them. Private to gfx_config.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "gfx/config/config.h"

namespace gfx::config::detail {

template <class E>
using NameTable = std::vector<std::pair<E, const char*>>;

// names(E{}): E's table (built at its first use, whenever that is).
#define GFX_ENUM_NAMES(E, ...)                       \
  inline const NameTable<E>& names(E) {              \
    static const NameTable<E> table = {__VA_ARGS__}; \
    return table;                                    \
  }
GFX_ENUM_NAMES(Fidelity, {Fidelity::reference, "reference"}, {Fidelity::lt, "lt"}, {Fidelity::at, "at"},
               {Fidelity::cycle, "cycle"})
GFX_ENUM_NAMES(DisplayMode, {DisplayMode::frame, "frame"}, {DisplayMode::timed, "timed"}, {DisplayMode::off, "off"})
GFX_ENUM_NAMES(Projection, {Projection::perspective, "perspective"}, {Projection::parallel, "parallel"})
GFX_ENUM_NAMES(Elaborate, {Elaborate::scene, "scene"}, {Elaborate::minimal, "minimal"}, {Elaborate::all, "all"})
GFX_ENUM_NAMES(Isa, {Isa::host, "host"}, {Isa::rv32, "rv32"})
GFX_ENUM_NAMES(Primitive, {Primitive::line_list, "line_list"}, {Primitive::line_strip, "line_strip"})
#undef GFX_ENUM_NAMES

template <class E>
std::string name_of(E e) {
  for (const auto& [value, name] : names(E{}))
    if (value == e) return name;
  return "";
}

// The value named `s`; false (and `out` unchanged) for another name.
template <class E>
bool value_of(const std::string& s, E& out) {
  for (const auto& [value, name] : names(E{}))
    if (s == name) {
      out = value;
      return true;
    }
  return false;
}

template <class E>
std::vector<std::string> all_names() {
  std::vector<std::string> out;
  for (const auto& entry : names(E{})) out.push_back(entry.second);
  return out;
}

}  // namespace gfx::config::detail
