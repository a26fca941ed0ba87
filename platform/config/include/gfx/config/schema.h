// SPDX-License-Identifier: Apache-2.0
// The config schema: one table with every key of a platform config (dotted
// path, type, range or choices, one-line description) and how it maps onto
// Config. The loader, the defaults check, the YAML/JSON dumps and the docs
// all walk this table; no key is handled by code of its own.
#pragma once

#include <functional>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include <glm/vec3.hpp>

#include "gfx/config/config.h"

namespace gfx::config {

enum class KeyType {
  boolean,  // true / false
  integer,  // decimal or 0x hex
  real,     // any number
  choice,   // one of `choices`
  string,   // any scalar
  vec3,     // [x, y, z]
  scale,    // a number s (= [s, s, s]) or [x, y, z]
  rgb,      // [r, g, b], integers 0-255
  lines2d,  // a list of [x0, y0, x1, y1] (numbers), possibly empty
};

// A key's value once validated.
using Value = std::variant<bool, long long, double, std::string, glm::dvec3, Rgb, Lines2d>;

struct KeySpec {
  std::string path;  // "platform.clocks.sys_mhz"
  KeyType type = KeyType::real;
  std::string doc;   // one line, for configs/default.yaml and the docs
  // integer, real (and each component of vec3 / scale): value range.
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool max_exclusive = false;
  std::string range_note;            // why, e.g. "the rasterizer's x port is 9 bits"
  std::vector<std::string> choices;  // choice
  long long multiple_of = 0;         // integer: must be a multiple of this (0: any)
  bool hex = false;                  // integer: dump as 0x...
  // string: a file, relative to the config's folder unless absolute (or a
  // built-in name such as scene.model's "cube"); the effective config that
  // vp run writes gives it absolute.
  bool file_path = false;
  std::function<Value(const Config&)> get;
  std::function<void(Config&, const Value&)> set;
  // A key of a list item (ListSpec::items): get/set address item `index`.
  std::function<Value(const Config&, std::size_t)> get_at;
  std::function<void(Config&, std::size_t, const Value&)> set_at;
};

// A list of mappings (scene.objects, scene.camera.path). Its items' keys are
// KeySpecs whose paths are relative to an item ("model",
// "transform.translate") and which use get_at / set_at; errors name the item,
// e.g. "scene.objects[1].model". A list in a file or a --set replaces the
// whole list.
struct ListSpec {
  std::string path;  // "scene.objects"
  std::string doc;
  std::size_t min_items = 1;
  std::function<std::size_t(const Config&)> size;
  std::function<void(Config&, std::size_t)> resize;  // new items are default
  std::vector<KeySpec> items;
  std::vector<std::string> required;  // item keys that every item must set

  const KeySpec* find_item(const std::string& relative) const;
  bool is_item_section(const std::string& relative) const;
  std::vector<std::string> children(const std::string& relative_section) const;
};

// Every key, in the order of configs/default.yaml.
const std::vector<KeySpec>& schema();

// The key with this dotted path, or nullptr.
const KeySpec* find_key(const std::string& path);
// "ip.clipper.ii_cycles" -> {"ip", "clipper", "ii_cycles"}.
std::vector<std::string> split_path(const std::string& path);

// The keys of the one-object short form (scene.model, scene.transform.*,
// scene.color, scene.animation.*) that scene.objects replaces.
const std::vector<std::string>& short_form_object_keys();

// The schema keys a dotted pattern names: the key itself, or with '*' parts
// every key that matches part for part ("ip.*.fifo_depth": one a stage).
// Empty when none does. --set and sweep files take these patterns.
std::vector<std::string> matching_keys(const std::string& pattern);

// What a key takes, in words: "an integer in [1, 65536]", "a finite number
// > 0", "one of reference, lt, at, cycle", "[x, y, z]" (for vp keys and the
// loader's messages). `integer`: the range as integers (a vec3's components
// are numbers).
std::string expectation(const KeySpec& k, bool integer);
std::string type_text(const KeySpec& k);
// A value as the YAML a config would give it ("169.578", "[0, 0, 4]",
// "0x80000000"); dump.cpp.
std::string value_text(const KeySpec& k, const Value& v);

// Every list of mappings, and the one at this dotted path (or nullptr).
const std::vector<ListSpec>& list_schema();
const ListSpec* find_list(const std::string& path);

}  // namespace gfx::config
