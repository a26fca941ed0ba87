// SPDX-License-Identifier: Apache-2.0
// The effective config written back out (YAML, JSON): walks of the key tree.
#include <algorithm>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "gfx/config/json.h"
#include "gfx/config/schema.h"
#include "load_parts.h"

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
  // Each key as `leaf: value`, with its description as a comment where
  // asked (not in a list's items); sections as block maps, a list's items as
  // flow maps.
  struct Yaml : detail::KeyVisitor {
    YAML::Emitter out;
    bool with_docs = false;
    int in_item = 0;
    void begin_section(const std::string& name) override { out << YAML::Key << name << YAML::Value << YAML::BeginMap; }
    void end_section() override { out << YAML::EndMap; }
    void key(const std::string& name, const KeySpec& k, const Value& v) override {
      out << YAML::Key << name << YAML::Value;
      emit_value(out, k, v);
      if (with_docs && !in_item) out << YAML::Comment(k.doc);
    }
    void begin_list(const std::string& name, const ListSpec&) override {
      out << YAML::Key << name << YAML::Value << YAML::BeginSeq;
    }
    void end_list() override { out << YAML::EndSeq; }
    void begin_item(std::size_t) override {
      out << YAML::Flow << YAML::BeginMap;
      ++in_item;
    }
    void end_item() override {
      out << YAML::EndMap;
      --in_item;
    }
  } y;
  y.with_docs = with_docs;
  // With scene.objects the one-object short form is not written (it would
  // not load back next to the list).
  const std::vector<std::string>& short_form = short_form_object_keys();
  y.out << YAML::BeginMap;
  detail::walk_keys(c, y, [&](const KeySpec& k) {
    return c.scene.object_list.empty() || std::find(short_form.begin(), short_form.end(), k.path) == short_form.end();
  });
  y.out << YAML::EndMap;
  return std::string(y.out.c_str()) + "\n";
}

nlohmann::json to_json(const Config& c) {
  // Sections as objects, lists as arrays of objects; every key.
  struct Json : detail::KeyVisitor {
    nlohmann::json root = nlohmann::json::object();
    std::vector<nlohmann::json*> open{&root};
    void begin_section(const std::string& name) override { open.push_back(&(*open.back())[name]); }
    void end_section() override { open.pop_back(); }
    void key(const std::string& name, const KeySpec&, const Value& v) override { (*open.back())[name] = json_value(v); }
    void begin_list(const std::string& name, const ListSpec&) override {
      nlohmann::json& a = (*open.back())[name] = nlohmann::json::array();
      open.push_back(&a);
    }
    void end_list() override { open.pop_back(); }
    void begin_item(std::size_t) override { open.push_back(&open.back()->emplace_back(nlohmann::json::object())); }
    void end_item() override { open.pop_back(); }
  } j;
  detail::walk_keys(c, j);
  return j.root;
}

}  // namespace gfx::config
