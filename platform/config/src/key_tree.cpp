// SPDX-License-Identifier: Apache-2.0
// The shape of the key tree (the sections above the schema's keys) and the
// message for a key that is not in it.
#include <algorithm>

#include "gfx/config/schema.h"
#include "load_parts.h"

namespace gfx::config::detail {

// Every proper prefix of a schema path ("platform", "platform.clocks", ...)
// with its children in schema order.
const std::map<std::string, std::vector<std::string>>& sections() {
  static const std::map<std::string, std::vector<std::string>> m = [] {
    std::map<std::string, std::vector<std::string>> out;
    auto add_child = [&](const std::string& parent, const std::string& child) {
      auto& v = out[parent];
      if (std::find(v.begin(), v.end(), child) == v.end()) v.push_back(child);
    };
    auto add_path = [&](const std::string& path) {
      std::string parent;
      std::size_t start = 0;
      for (;;) {
        std::size_t dot = path.find('.', start);
        std::string name = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
        add_child(parent, name);
        if (dot == std::string::npos) break;
        parent = path.substr(0, dot);
        start = dot + 1;
      }
    };
    for (const KeySpec& k : schema()) add_path(k.path);
    for (const ListSpec& l : list_schema()) add_path(l.path);
    return out;
  }();
  return m;
}

bool is_section(const std::string& path) { return sections().count(path) != 0; }

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

std::string unknown_key_message(const std::string& path) {
  std::string best;
  std::size_t best_d = std::string::npos;
  auto consider = [&](const std::string& candidate) {
    std::size_t d = edit_distance(path, candidate);
    if (d < best_d) best_d = d, best = candidate;
  };
  for (const KeySpec& k : schema()) consider(k.path);
  for (const ListSpec& l : list_schema()) consider(l.path);
  for (const auto& s : sections())
    if (!s.first.empty()) consider(s.first);
  std::size_t dot = path.rfind('.');
  const std::size_t leaf_size = path.size() - (dot == std::string::npos ? 0 : dot + 1);
  if (best_d <= std::clamp<std::size_t>(leaf_size / 3, 1, 3)) return "unknown key (did you mean " + best + "?)";

  std::string parent = dot == std::string::npos ? "" : path.substr(0, dot);
  auto it = sections().find(parent);
  if (it == sections().end()) return "unknown key";
  return "unknown key (expected one of " + join(it->second) + (parent.empty() ? "" : " under " + parent) + ")";
}


}  // namespace gfx::config::detail
