// SPDX-License-Identifier: Apache-2.0
// Looking keys up in the schema: by path, by pattern, a list's items, and
// what a key takes in words (vp keys, the loader's messages).
#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "gfx/config/schema.h"
#include "load_parts.h"

namespace gfx::config {

const KeySpec* ListSpec::find_item(const std::string& relative) const {
  for (const KeySpec& k : items)
    if (k.path == relative) return &k;
  return nullptr;
}

bool ListSpec::is_item_section(const std::string& relative) const {
  const detail::KeyNode tree = detail::item_tree(*this);
  const detail::KeyNode* n = tree.find(relative);
  return n != nullptr && n != &tree && n->is_section();
}

std::vector<std::string> ListSpec::children(const std::string& section) const {
  const detail::KeyNode tree = detail::item_tree(*this);
  const detail::KeyNode* n = tree.find(section);
  return n != nullptr && n->is_section() ? n->child_names() : std::vector<std::string>{};
}

const std::vector<std::string>& short_form_object_keys() {
  static const std::vector<std::string> keys = {"scene.model",
                                                "scene.transform.translate",
                                                "scene.transform.rotate_deg",
                                                "scene.transform.scale",
                                                "scene.color",
                                                "scene.animation.rotate_deg_per_frame",
                                                "scene.animation.translate_per_frame"};
  return keys;
}

const ListSpec* find_list(const std::string& path) {
  for (const ListSpec& l : list_schema())
    if (l.path == path) return &l;
  return nullptr;
}

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t start = 0, dot;
  while ((dot = path.find('.', start)) != std::string::npos) {
    parts.push_back(path.substr(start, dot - start));
    start = dot + 1;
  }
  parts.push_back(path.substr(start));
  return parts;
}

const KeySpec* find_key(const std::string& path) {
  static const std::map<std::string, const KeySpec*> index = [] {
    std::map<std::string, const KeySpec*> m;
    for (const KeySpec& k : schema()) m[k.path] = &k;
    return m;
  }();
  auto it = index.find(path);
  return it == index.end() ? nullptr : it->second;
}

namespace {


std::string number_text(double v, bool integer, bool hex) {
  if (integer && hex) return fmt::format("{:#x}", static_cast<long long>(v));
  if (integer) return fmt::format("{}", static_cast<long long>(v));
  return fmt::format("{}", v);
}

std::string range_text(const KeySpec& k, bool integer) {
  std::string what;
  const bool lo = std::isfinite(k.min), hi = std::isfinite(k.max);
  auto num = [&](double v) { return number_text(v, integer, k.hex); };
  if (lo && hi)
    what += fmt::format(" in {}{}, {}{}", k.min_exclusive ? "(" : "[", num(k.min), num(k.max), k.max_exclusive ? ")" : "]");
  else if (lo)
    what += fmt::format(" {} {}", k.min_exclusive ? ">" : ">=", num(k.min));
  else if (hi)
    what += fmt::format(" {} {}", k.max_exclusive ? "<" : "<=", num(k.max));
  if (k.multiple_of > 1) what += fmt::format(", a multiple of {}", k.multiple_of);
  if (!k.range_note.empty()) what += " (" + k.range_note + ")";
  return what;
}

}  // namespace

std::vector<std::string> matching_keys(const std::string& pattern) {
  if (pattern.find('*') == std::string::npos)
    return find_key(pattern) ? std::vector<std::string>{pattern} : std::vector<std::string>{};
  const std::vector<std::string> want = split_path(pattern);
  std::vector<std::string> out;
  for (const KeySpec& spec : schema()) {
    const std::vector<std::string> have = split_path(spec.path);
    if (have.size() != want.size()) continue;
    bool match = true;
    for (std::size_t i = 0; i < want.size() && match; ++i) match = want[i] == "*" || want[i] == have[i];
    if (match) out.push_back(spec.path);
  }
  return out;
}

std::string expectation(const KeySpec& k, bool integer) {
  return (integer ? "an integer" : "a finite number") + range_text(k, integer);
}

std::string type_text(const KeySpec& k) {
  switch (k.type) {
    case KeyType::boolean: return "true or false";
    case KeyType::integer: return expectation(k, true);
    case KeyType::real: return expectation(k, false);
    case KeyType::choice: {
      std::string s = "one of ";
      for (std::size_t i = 0; i < k.choices.size(); ++i) s += (i ? ", " : "") + k.choices[i];
      return s;
    }
    case KeyType::string: return k.file_path ? "a file or a built-in name" : "text";
    case KeyType::vec3: return "[x, y, z]" + range_text(k, false);
    case KeyType::scale: return "a number or [x, y, z]" + range_text(k, false);
    case KeyType::rgb: return "[r, g, b], integers 0-255";
    case KeyType::lines2d: return "a list of [x0, y0, x1, y1]";
  }
  return "";
}

}  // namespace gfx::config
