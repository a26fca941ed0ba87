// SPDX-License-Identifier: Apache-2.0
// The effective config written back out, walking the schema in order.
#include <algorithm>
#include <functional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "gfx/config/json.h"
#include "gfx/config/schema.h"

namespace gfx::config {

namespace {

// Numbers as their shortest round-trip text (169.578, not 169.57800000000001).
std::string number(double v) { return fmt::format("{}", v); }

void emit_value(YAML::Emitter& out, const KeySpec& k, const Value& v) {
  if (auto b = std::get_if<bool>(&v)) {
    out << (*b ? "true" : "false");
  } else if (auto i = std::get_if<long long>(&v)) {
    out << (k.hex ? fmt::format("{:#x}", *i) : fmt::format("{}", *i));
  } else if (auto d = std::get_if<double>(&v)) {
    out << number(*d);
  } else if (auto s = std::get_if<std::string>(&v)) {
    out << *s;
  } else if (auto v3 = std::get_if<glm::dvec3>(&v)) {
    if (k.type == KeyType::scale && v3->x == v3->y && v3->y == v3->z) {
      out << number(v3->x);
    } else {
      out << YAML::Flow << YAML::BeginSeq << number(v3->x) << number(v3->y) << number(v3->z) << YAML::EndSeq;
    }
  } else if (auto c = std::get_if<Rgb>(&v)) {
    out << YAML::Flow << YAML::BeginSeq << c->r << c->g << c->b << YAML::EndSeq;
  } else if (auto l = std::get_if<Lines2d>(&v)) {
    out << YAML::Flow << YAML::BeginSeq;
    for (const auto& line : *l) {
      out << YAML::Flow << YAML::BeginSeq;
      for (double x : line) out << number(x);
      out << YAML::EndSeq;
    }
    out << YAML::EndSeq;
  }
}

std::string join_parts(const std::vector<std::string>& parts, std::size_t n) {
  std::string out;
  for (std::size_t i = 0; i < n; ++i) out += (i ? "." : "") + parts[i];
  return out;
}

// Closes the open YAML maps that `path` is not inside (calling
// `before_close` with each one's dotted path first) and opens its parent
// sections; returns its leaf, the key to write next.
std::string enter_sections(YAML::Emitter& out, std::vector<std::string>& open, const std::string& path,
                           const std::function<void(const std::string&)>& before_close) {
  std::vector<std::string> parts = split_path(path);
  const std::string leaf = parts.back();
  parts.pop_back();
  std::size_t common = 0;
  while (common < open.size() && common < parts.size() && open[common] == parts[common]) ++common;
  while (open.size() > common) {
    if (before_close) before_close(join_parts(open, open.size()));
    out << YAML::EndMap;
    open.pop_back();
  }
  while (open.size() < parts.size()) {
    out << YAML::Key << parts[open.size()] << YAML::Value << YAML::BeginMap;
    open.push_back(parts[open.size()]);
  }
  return leaf;
}

// The lists (scene.objects, ...) whose parent section is `section`, as YAML
// sequences of mappings; empty lists are left out (they are the default).
void emit_lists(YAML::Emitter& out, const Config& c, const std::string& section) {
  for (const ListSpec& l : list_schema()) {
    const std::size_t dot = l.path.rfind('.');
    if (l.path.substr(0, dot) != section || l.size(c) == 0) continue;
    out << YAML::Key << l.path.substr(dot + 1) << YAML::Value << YAML::BeginSeq;
    for (std::size_t i = 0; i < l.size(c); ++i) {
      out << YAML::Flow << YAML::BeginMap;
      std::vector<std::string> open;
      for (const KeySpec& k : l.items) {
        out << YAML::Key << enter_sections(out, open, k.path, {}) << YAML::Value;
        emit_value(out, k, k.get_at(c, i));
      }
      while (!open.empty()) {
        out << YAML::EndMap;
        open.pop_back();
      }
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
}

nlohmann::json json_value(const Value& v) {
  if (auto b = std::get_if<bool>(&v)) return *b;
  if (auto i = std::get_if<long long>(&v)) return *i;
  if (auto d = std::get_if<double>(&v)) return *d;
  if (auto s = std::get_if<std::string>(&v)) return *s;
  if (auto v3 = std::get_if<glm::dvec3>(&v)) return {v3->x, v3->y, v3->z};
  if (auto rgb = std::get_if<Rgb>(&v)) return {rgb->r, rgb->g, rgb->b};
  if (auto l = std::get_if<Lines2d>(&v)) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& line : *l) a.push_back({line[0], line[1], line[2], line[3]});
    return a;
  }
  return nullptr;
}

}  // namespace

std::string value_text(const KeySpec& k, const Value& v) {
  YAML::Emitter out;
  emit_value(out, k, v);
  return out.c_str();
}

std::string dump_yaml(const Config& c, bool with_docs) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  std::vector<std::string> open;  // the sections currently open
  const std::vector<std::string>& short_form = short_form_object_keys();
  for (const KeySpec& k : schema()) {
    // With scene.objects the one-object short form is not written (it would
    // not load back next to the list).
    if (!c.scene.object_list.empty() && std::find(short_form.begin(), short_form.end(), k.path) != short_form.end())
      continue;
    const std::string leaf =
        enter_sections(out, open, k.path, [&](const std::string& section) { emit_lists(out, c, section); });
    out << YAML::Key << leaf << YAML::Value;
    emit_value(out, k, k.get(c));
    if (with_docs) out << YAML::Comment(k.doc);
  }
  while (!open.empty()) {
    emit_lists(out, c, join_parts(open, open.size()));
    out << YAML::EndMap;
    open.pop_back();
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

nlohmann::json to_json(const Config& c) {
  nlohmann::json j = nlohmann::json::object();
  for (const KeySpec& k : schema()) {
    nlohmann::json* node = &j;
    for (const std::string& part : split_path(k.path)) node = &(*node)[part];
    *node = json_value(k.get(c));
  }
  for (const ListSpec& l : list_schema()) {
    if (l.size(c) == 0) continue;
    nlohmann::json* node = &j;
    for (const std::string& part : split_path(l.path)) node = &(*node)[part];
    *node = nlohmann::json::array();
    for (std::size_t i = 0; i < l.size(c); ++i) {
      nlohmann::json item = nlohmann::json::object();
      for (const KeySpec& k : l.items) {
        nlohmann::json* at = &item;
        for (const std::string& part : split_path(k.path)) at = &(*at)[part];
        *at = json_value(k.get_at(c, i));
      }
      node->push_back(std::move(item));
    }
  }
  return j;
}

}  // namespace gfx::config
