// SPDX-License-Identifier: Apache-2.0
// Loading a config: YAML text -> schema-checked values -> Config, then
// --set overrides, then the rules between keys. Every error is an InputError
// naming the file (or the override), the line and the dotted key.
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include "gfx/config/config.h"
#include "gfx/config/schema.h"
#include "load_parts.h"

namespace gfx::config {

using namespace detail;

namespace {

// --- scalars ----------------------------------------------------------------

bool is_quoted(const YAML::Node& n) { return n.Tag() == "!"; }

std::string shorten(const std::string& s) { return s.size() <= 40 ? s : s.substr(0, 37) + "..."; }

bool parse_integer(const std::string& text, long long& out) {
  std::string s = text;
  bool neg = false;
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
    neg = s[0] == '-';
    s.erase(0, 1);
  }
  int base = 10;
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) base = 16;
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'o' || s[1] == 'O')) base = 8;
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'b' || s[1] == 'B')) base = 2;
  if (base != 10) s.erase(0, 2);
  if (s.empty()) return false;
  for (char ch : s) {
    int d = std::isdigit(static_cast<unsigned char>(ch)) ? ch - '0'
            : std::isxdigit(static_cast<unsigned char>(ch)) ? std::tolower(ch) - 'a' + 10
                                                            : 99;
    if (d >= base) return false;
  }
  errno = 0;
  char* end = nullptr;
  unsigned long long v = std::strtoull(s.c_str(), &end, base);
  if (errno == ERANGE || *end != '\0' || v > 9223372036854775807ull) return false;
  out = neg ? -static_cast<long long>(v) : static_cast<long long>(v);
  return true;
}

// false: not a number; nullopt-like non-finite results are reported apart.
bool parse_real(const std::string& text, double& out) {
  long long i = 0;
  if (parse_integer(text, i)) {
    out = static_cast<double>(i);
    return true;
  }
  static const std::set<std::string> specials = {".inf", "+.inf", "-.inf", ".Inf", "+.Inf", "-.Inf",
                                                 ".INF", "+.INF", "-.INF", ".nan", ".NaN", ".NAN"};
  if (specials.count(text)) {
    out = text.find("nan") != std::string::npos || text.find("NaN") != std::string::npos ||
                  text.find("NAN") != std::string::npos
              ? std::nan("")
              : (text[0] == '-' ? -HUGE_VAL : HUGE_VAL);
    return true;
  }
  // Decimal numbers only ([+-]digits[.digits][e[+-]digits]); strtod would
  // also take "nan", "infinity" and hex floats.
  for (char ch : text)
    if (!(std::isdigit(static_cast<unsigned char>(ch)) || ch == '.' || ch == 'e' || ch == 'E' || ch == '+' ||
          ch == '-'))
      return false;
  if (text.empty()) return false;
  errno = 0;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return *end == '\0' && end != text.c_str();
}

// "got ..." part of a message.
std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined: return "no value";
    case YAML::NodeType::Sequence: return fmt::format("a sequence of {}", n.size());
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Scalar: break;
  }
  double d = 0;
  if (!is_quoted(n) && parse_real(n.Scalar(), d)) return n.Scalar();
  return "\"" + shorten(n.Scalar()) + "\"";
}

bool in_range(const KeySpec& k, double v) {
  if (k.min_exclusive ? !(v > k.min) : !(v >= k.min)) return false;
  if (k.max_exclusive ? !(v < k.max) : !(v <= k.max)) return false;
  return true;
}

// --- the loader -------------------------------------------------------------

// Where values come from: a file with lines, or one --set override.
struct Source {
  std::string file;
  bool has_lines = true;
};

class Loader {
 public:
  Loader(Config& c, Source src) : c_(c), src_(std::move(src)) {}

  // The document: the mapping of the tree's root.
  void apply_document(const YAML::Node& doc) { apply_section(key_tree(), doc, "", 1, nullptr); }

  // Applies `value` to the key, list or section at a dotted path (--set).
  void apply(const std::string& path, const YAML::Node& value, int key_line) {
    const KeyNode* n = key_tree().find(path);
    if (n == nullptr) fail(key_line, path, unknown_key_message(path));
    apply_node(*n, path, value, key_line, nullptr);
  }

  [[noreturn]] void fail(int line, const std::string& key, const std::string& message) const {
    throw InputError(src_.file, src_.has_lines ? line : 0, key, message);
  }

 private:
  // One item of a list being read: its keys are named "<list>[index].<key>"
  // in errors and origins.
  struct Item {
    const ListSpec& list;
    std::size_t index;
    std::string name;                   // "scene.objects[1]"
    std::set<std::string> set_keys;     // relative paths
  };

  // Applies the mapping `map` to the section `node`, whose path is `rel`
  // (from the config's root, or from the item's).
  void apply_section(const KeyNode& node, const YAML::Node& map, const std::string& rel, int line, Item* item) {
    const std::string here = item == nullptr ? rel : rel.empty() ? item->name : item->name + "." + rel;
    if (map.IsNull()) return;  // "display:" with nothing under it
    if (!map.IsMap())
      fail(line_of(map, line), here,
           item == nullptr && rel.empty()
               ? "expected a mapping of keys (" + join(node.child_names()) + ") at the top level, got " + describe(map)
               : "expected a mapping (keys " + join(node.child_names()) + "), got " + describe(map));
    auto sub_of = [&](const std::string& name) { return rel.empty() ? name : rel + "." + name; };
    auto full_of = [&](const std::string& name) { return item == nullptr ? sub_of(name) : item->name + "." + sub_of(name); };
    for_each_key(map, line, here, full_of, [&](const std::string& name, const YAML::Node& value, int key_line) {
      if (const KeyNode* n = node.find(name)) return apply_node(*n, sub_of(name), value, key_line, item);
      fail(key_line, full_of(name),
           item == nullptr ? unknown_key_message(full_of(name))
                           : "unknown key (expected one of " + join(node.child_names()) + " under " + here + ")");
    });
  }

  // Applies `value` to a node of the tree at `rel`.
  void apply_node(const KeyNode& n, const std::string& rel, const YAML::Node& value, int key_line, Item* item) {
    if (n.list) return apply_list(*n.list, value, key_line);
    if (!n.key) return apply_section(n, value, rel, key_line, item);
    const int line = value.IsNull() ? key_line : line_of(value, key_line);
    if (item == nullptr) {
      n.key->set(c_, parse_value(*n.key, value, line));
      c_.origins[rel] = Origin{src_.file, line};
      return;
    }
    KeySpec named = *n.key;  // errors name the item's key
    named.path = item->name + "." + rel;
    n.key->set_at(c_, item->index, parse_value(named, value, line));
    c_.origins[named.path] = Origin{src_.file, line};
    item->set_keys.insert(rel);
  }

  // A list of mappings replaces the list.
  void apply_list(const ListSpec& l, const YAML::Node& value, int key_line) {
    const int line = line_of(value, key_line);
    const KeyNode items = item_tree(l);
    if (!value.IsSequence())
      fail(line, l.path, "expected a list of mappings (keys " + join(items.child_names()) + "), got " + describe(value));
    if (value.size() < l.min_items)
      fail(line, l.path, fmt::format("expected at least {} item{}, got an empty list", l.min_items,
                                     l.min_items == 1 ? "" : "s"));
    for (auto it = c_.origins.begin(); it != c_.origins.end();)  // the old list's items
      it = it->first.compare(0, l.path.size() + 1, l.path + "[") == 0 ? c_.origins.erase(it) : std::next(it);
    l.resize(c_, 0);
    l.resize(c_, value.size());
    for (std::size_t i = 0; i < value.size(); ++i) {
      Item item{l, i, fmt::format("{}[{}]", l.path, i), {}};
      const int item_line = line_of(value[i], line);
      if (!value[i].IsMap())
        fail(item_line, item.name, "expected a mapping (keys " + join(items.child_names()) + "), got " + describe(value[i]));
      apply_section(items, value[i], "", item_line, &item);
      for (const std::string& r : l.required)
        if (!item.set_keys.count(r)) fail(item_line, item.name + "." + r, "missing (every item of " + l.path + " needs it)");
    }
    c_.origins[l.path] = Origin{src_.file, line};
  }

  // fn(name, value, key_line) for each key of `map`, after the checks every
  // mapping's keys get: a plain name (else an error at `where`), not set
  // twice in it (an error at path_of(name)).
  template <class PathOf, class Fn>
  void for_each_key(const YAML::Node& map, int line, const std::string& where, PathOf path_of, Fn fn) const {
    std::map<std::string, int> seen;
    for (const auto& kv : map) {
      const int key_line = line_of(kv.first, line);
      if (!kv.first.IsScalar() || kv.first.Scalar().empty())
        fail(key_line, where, "a key must be a plain name, got " + describe(kv.first));
      const std::string name = kv.first.Scalar();
      auto [it, fresh] = seen.emplace(name, key_line);
      if (!fresh) fail(key_line, path_of(name), fmt::format("duplicate key (first set at line {})", it->second));
      fn(name, kv.second, key_line);
    }
  }

  int line_of(const YAML::Node& n, int fallback) const {
    if (!src_.has_lines) return 0;
    return n.Mark().line >= 0 ? n.Mark().line + 1 : fallback;
  }

  double real_component(const KeySpec& k, const YAML::Node& n, int line, const std::string& what) {
    double v = 0;
    if (!n.IsScalar() || is_quoted(n) || !parse_real(n.Scalar(), v))
      fail(line, k.path, what + "expected a number, got " + describe(n));
    if (!std::isfinite(v)) fail(line, k.path, what + "expected a finite number, got " + describe(n));
    if (!in_range(k, v)) fail(line, k.path, what + "expected " + expectation(k, false) + ", got " + describe(n));
    return v;
  }

  glm::dvec3 vec3(const KeySpec& k, const YAML::Node& n, int line) {
    if (!n.IsSequence() || n.size() != 3)
      fail(line, k.path, "expected [x, y, z] (3 numbers), got " + describe(n));
    glm::dvec3 v;
    for (int i = 0; i < 3; ++i)
      v[i] = real_component(k, n[i], line_of(n[i], line), fmt::format("{} (element {}): ", "xyz"[i], i + 1));
    return v;
  }

  Value parse_value(const KeySpec& k, const YAML::Node& n, int line) {
    switch (k.type) {
      case KeyType::boolean: {
        static const std::set<std::string> yes = {"true", "True", "TRUE", "yes", "Yes", "YES", "on", "On", "ON"};
        static const std::set<std::string> no = {"false", "False", "FALSE", "no", "No", "NO", "off", "Off", "OFF"};
        if (n.IsScalar() && !is_quoted(n) && yes.count(n.Scalar())) return true;
        if (n.IsScalar() && !is_quoted(n) && no.count(n.Scalar())) return false;
        fail(line, k.path, "expected true or false, got " + describe(n));
      }
      case KeyType::integer: {
        long long v = 0;
        double d = 0;
        if (!n.IsScalar() || is_quoted(n) || !parse_integer(n.Scalar(), v)) {
          const bool fractional = n.IsScalar() && !is_quoted(n) && parse_real(n.Scalar(), d);
          fail(line, k.path,
               (fractional ? "expected " + expectation(k, true) : std::string("expected an integer")) +
                   ", got " + describe(n));
        }
        if (!in_range(k, static_cast<double>(v)) || (k.multiple_of > 1 && v % k.multiple_of != 0))
          fail(line, k.path, "expected " + expectation(k, true) + ", got " + describe(n));
        return v;
      }
      case KeyType::real: return real_component(k, n, line, "");
      case KeyType::choice: {
        if (!n.IsScalar() || std::find(k.choices.begin(), k.choices.end(), n.Scalar()) == k.choices.end())
          fail(line, k.path, "expected one of " + join(k.choices) + ", got " + describe(n));
        return n.Scalar();
      }
      case KeyType::string: {
        if (!n.IsScalar()) fail(line, k.path, "expected a string, got " + describe(n));
        if (n.Scalar().empty()) fail(line, k.path, "expected a non-empty string");
        return n.Scalar();
      }
      case KeyType::vec3: return vec3(k, n, line);
      case KeyType::scale: {
        if (n.IsScalar()) {
          double s = real_component(k, n, line, "");
          return glm::dvec3(s, s, s);
        }
        if (!n.IsSequence() || n.size() != 3)
          fail(line, k.path, "expected a number or [x, y, z] (3 numbers), got " + describe(n));
        return vec3(k, n, line);
      }
      case KeyType::rgb: {
        if (!n.IsSequence() || n.size() != 3)
          fail(line, k.path, "expected [r, g, b] (3 integers 0-255), got " + describe(n));
        Rgb c;
        int* channel[3] = {&c.r, &c.g, &c.b};
        for (int i = 0; i < 3; ++i) {
          long long v = 0;
          const YAML::Node e = n[i];
          if (!e.IsScalar() || is_quoted(e) || !parse_integer(e.Scalar(), v) || v < 0 || v > 255)
            fail(line_of(e, line), k.path,
                 fmt::format("{} (element {}): expected an integer in [0, 255], got {}", "rgb"[i], i + 1,
                             describe(e)));
          *channel[i] = static_cast<int>(v);
        }
        return c;
      }
      case KeyType::lines2d: {
        if (n.IsNull()) return Lines2d{};
        if (!n.IsSequence())
          fail(line, k.path, "expected a list of [x0, y0, x1, y1] lines, got " + describe(n));
        Lines2d lines;
        for (std::size_t i = 0; i < n.size(); ++i) {
          const YAML::Node e = n[i];
          const int el = line_of(e, line);
          if (!e.IsSequence() || e.size() != 4)
            fail(el, k.path, fmt::format("entry {}: expected [x0, y0, x1, y1] (4 numbers), got {}", i + 1, describe(e)));
          std::array<double, 4> l{};
          for (int j = 0; j < 4; ++j)
            l[j] = real_component(k, e[j], line_of(e[j], el), fmt::format("entry {} element {}: ", i + 1, j + 1));
          lines.push_back(l);
        }
        return lines;
      }
    }
    fail(line, k.path, "unsupported key type");
  }

  Config& c_;
  Source src_;
};

// --- entry points -----------------------------------------------------------

void apply_override(Config& c, const std::string& text) {
  const std::string where = "--set " + text;
  const std::size_t eq = text.find('=');
  std::string key = eq == std::string::npos ? "" : text.substr(0, eq);
  while (!key.empty() && std::isspace(static_cast<unsigned char>(key.back()))) key.pop_back();
  while (!key.empty() && std::isspace(static_cast<unsigned char>(key.front()))) key.erase(0, 1);
  if (key.empty()) throw InputError(where, 0, "", "expected KEY=VALUE (for example platform.fidelity=at)");
  const bool pattern = key.find('*') != std::string::npos;
  const std::vector<std::string> targets = pattern ? matching_keys(key) : std::vector<std::string>{key};
  if (pattern && targets.empty())
    throw InputError(where, 0, key, "matches no key ('*' stands for one part of the path; vp keys lists them)");
  if (!pattern && !find_key(key) && !is_section(key) && !find_list(key))
    throw InputError(where, 0, key, unknown_key_message(key));
  YAML::Node value;
  try {
    value = YAML::Load(text.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw InputError(where, 0, key, "value is not valid YAML: " + e.msg);
  }
  for (const std::string& t : targets) Loader(c, Source{where, false}).apply(t, value, 0);
}

}  // namespace

Config parse_config(const std::string& text, const std::string& path, const std::vector<std::string>& overrides) {
  Config c;
  c.path = path;
  std::filesystem::path parent = std::filesystem::path(path).parent_path();
  c.dir = parent.empty() ? "." : parent.string();

  reject_binary(text, path);
  std::vector<YAML::Node> docs;
  try {
    check_documents(text, path);  // before LoadAll, which can loop forever
    docs = YAML::LoadAll(text);
  } catch (const YAML::ParserException& e) {
    if (const auto tab = tab_indentation(text, e.mark.line >= 0 ? e.mark.line + 1 : 1 << 30))
      throw InputError(path, tab->first, "",
                       fmt::format("a tab in the indentation (column {}): YAML indents with spaces", tab->second));
    throw InputError(path, e.mark.line >= 0 ? e.mark.line + 1 : 0, "",
                     e.mark.column >= 0 ? fmt::format("not valid YAML: {} (column {})", e.msg, e.mark.column + 1)
                                        : "not valid YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(path, 0, "", "not valid YAML: " + e.msg);
  }
  if (docs.size() > 1)
    throw InputError(path, docs[1].Mark().line >= 0 ? docs[1].Mark().line + 1 : 0, "",
                     "expected one YAML document, found " + std::to_string(docs.size()));
  if (!docs.empty()) Loader(c, Source{path, true}).apply_document(docs[0]);
  apply_overrides(c, overrides);
  return c;
}

Config load_config(const std::string& path, const std::vector<std::string>& overrides) {
  const std::string text = read_input_file(path, "config");
  Config c = parse_config(text, path, overrides);
  // A file with no keys (empty, or comments only) would run the defaults:
  // more likely the wrong file than a wish for the built-in cube.
  if (YAML::Load(text).IsNull())
    throw InputError(path, 0, "",
                     "empty config: no keys, only comments or nothing (configs/default.yaml sets every key; "
                     "vp keys lists them)");
  return c;
}

void apply_overrides(Config& c, const std::vector<std::string>& overrides) {
  for (const std::string& o : overrides) apply_override(c, o);
  // A scene with 2D lines and no scene.model has no 3D geometry: the value
  // says so, so that the effective config (dump_yaml) reads the same.
  if (!c.origins.count("scene.model") && !c.scene.lines_2d.empty()) c.scene.model = "none";
  check_rules(c);
}

}  // namespace gfx::config
