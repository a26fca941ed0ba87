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

namespace gfx::config {

namespace {

// --- the shape of the key tree --------------------------------------------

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

std::string join(const std::vector<std::string>& v, const char* sep = ", ") {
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

  // Applies a mapping found at `prefix` ("" for the document).
  void apply_section(const YAML::Node& map, const std::string& prefix, int line) {
    if (map.IsNull()) return;  // "display:" with nothing under it
    if (!map.IsMap())
      fail(line_of(map, line), prefix,
           prefix.empty() ? "expected a mapping of keys (" + join(sections().at("")) + ") at the top level, got " +
                                describe(map)
                          : "expected a mapping (keys " + join(sections().at(prefix)) + "), got " + describe(map));
    auto path_of = [&](const std::string& name) { return prefix.empty() ? name : prefix + "." + name; };
    for_each_key(map, line, prefix, path_of, [&](const std::string& name, const YAML::Node& value, int key_line) {
      apply(path_of(name), value, key_line);
    });
  }

  // Applies `value` to the key or section at `path`.
  void apply(const std::string& path, const YAML::Node& value, int key_line) {
    if (const KeySpec* k = find_key(path)) {
      const int line = value.IsNull() ? key_line : line_of(value, key_line);
      k->set(c_, parse_value(*k, value, line));
      c_.origins[path] = Origin{src_.file, line};
    } else if (const ListSpec* l = find_list(path)) {
      apply_list(*l, value, key_line);
    } else if (is_section(path)) {
      apply_section(value, path, key_line);
    } else {
      fail(key_line, path, unknown_key_message(path));
    }
  }

  // A list of mappings replaces the list: item i's keys are named
  // "<list>[i].<key>" in errors and origins.
  void apply_list(const ListSpec& l, const YAML::Node& value, int key_line) {
    const int line = line_of(value, key_line);
    if (!value.IsSequence())
      fail(line, l.path, "expected a list of mappings (keys " + join(l.children("")) + "), got " + describe(value));
    if (value.size() < l.min_items)
      fail(line, l.path, fmt::format("expected at least {} item{}, got an empty list", l.min_items,
                                     l.min_items == 1 ? "" : "s"));
    for (auto it = c_.origins.begin(); it != c_.origins.end();)  // the old list's items
      it = it->first.compare(0, l.path.size() + 1, l.path + "[") == 0 ? c_.origins.erase(it) : std::next(it);
    l.resize(c_, 0);
    l.resize(c_, value.size());
    for (std::size_t i = 0; i < value.size(); ++i) {
      const YAML::Node item = value[i];
      const std::string prefix = fmt::format("{}[{}]", l.path, i);
      const int item_line = line_of(item, line);
      if (!item.IsMap())
        fail(item_line, prefix, "expected a mapping (keys " + join(l.children("")) + "), got " + describe(item));
      std::set<std::string> set_keys;
      apply_item_section(l, i, item, "", prefix, item_line, set_keys);
      for (const std::string& r : l.required)
        if (!set_keys.count(r)) fail(item_line, prefix + "." + r, "missing (every item of " + l.path + " needs it)");
    }
    c_.origins[l.path] = Origin{src_.file, line};
  }

  void apply_item_section(const ListSpec& l, std::size_t index, const YAML::Node& map, const std::string& rel,
                          const std::string& prefix, int line, std::set<std::string>& set_keys) {
    const std::string here = rel.empty() ? prefix : prefix + "." + rel;
    if (map.IsNull()) return;
    if (!map.IsMap()) fail(line_of(map, line), here, "expected a mapping (keys " + join(l.children(rel)) + "), got " + describe(map));
    auto sub_of = [&](const std::string& name) { return rel.empty() ? name : rel + "." + name; };
    auto full_of = [&](const std::string& name) { return prefix + "." + sub_of(name); };
    for_each_key(map, line, here, full_of, [&](const std::string& name, const YAML::Node& value, int key_line) {
      const std::string sub = sub_of(name), full = full_of(name);
      if (const KeySpec* k = l.find_item(sub)) {
        KeySpec named = *k;
        named.path = full;
        const int vline = value.IsNull() ? key_line : line_of(value, key_line);
        k->set_at(c_, index, parse_value(named, value, vline));
        c_.origins[full] = Origin{src_.file, vline};
        set_keys.insert(sub);
      } else if (l.is_item_section(sub)) {
        apply_item_section(l, index, value, sub, prefix, key_line, set_keys);
      } else {
        fail(key_line, full, "unknown key (expected one of " + join(l.children(rel)) + " under " + here + ")");
      }
    });
  }

  [[noreturn]] void fail(int line, const std::string& key, const std::string& message) const {
    throw InputError(src_.file, src_.has_lines ? line : 0, key, message);
  }

 private:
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

// --- rules between keys -----------------------------------------------------

struct Rule {
  std::vector<std::string> keys;  // the error is reported at the first one that was set
  std::function<std::optional<std::string>(const Config&)> violated;
};

std::string vec_text(const glm::dvec3& v) { return fmt::format("[{}, {}, {}]", v.x, v.y, v.z); }

std::vector<Rule> rules() {
  std::vector<Rule> r;
  for (const std::string& s : stage_names()) {
    const std::string af = "ip." + s + ".almost_full", depth = "ip." + s + ".fifo_depth";
    r.push_back({{af, depth}, [s, af, depth](const Config& c) -> std::optional<std::string> {
                   const StageConfig& t = c.ip.stage(s);
                   if (t.almost_full <= t.fifo_depth) return std::nullopt;
                   std::string m = fmt::format("{} ({}) must not exceed {} ({})", af, t.almost_full, depth, t.fifo_depth);
                   if (!c.origins.count(af))  // the depth was lowered below the default threshold
                     m += fmt::format("; {} is at its default: set it too (for example {}={})", af, af,
                                      std::max(1, t.fifo_depth - 2));
                   return m;
                 }});
  }
  // A coordinate 0 .. size-1 must fit the rasterizer's unsigned port.
  for (const char* axis : {"x", "y"}) {
    const bool x = axis[0] == 'x';
    const std::string size = x ? "platform.resolution.width" : "platform.resolution.height";
    const std::string bits = std::string("platform.ports.") + axis + "_bits";
    r.push_back({{size, bits}, [x, axis, size, bits](const Config& c) -> std::optional<std::string> {
                   const int n = x ? c.platform.resolution.width : c.platform.resolution.height;
                   const int b = x ? c.platform.ports.x_bits : c.platform.ports.y_bits;
                   if (n <= (1 << b)) return std::nullopt;
                   return fmt::format("{} ({}) does not fit the rasterizer's {}-bit {} port ({} = {}: at most {}); "
                                      "widen the port or lower the resolution",
                                      size, n, b, axis, bits, b, 1 << b);
                 }});
  }
  // The frame buffer(s) live in the ZBT, two pixels a word (at every level:
  // the reference level has no ZBT but must not draw a frame that cannot fit).
  r.push_back({{"ip.zbt.words", "platform.resolution.width", "platform.resolution.height", "display.double_buffer"},
               [](const Config& c) -> std::optional<std::string> {
                 const Resolution& res = c.platform.resolution;
                 const long long buffers = c.display.double_buffer ? 2 : 1;
                 const long long need = buffers * ((static_cast<long long>(res.width) * res.height + 1) / 2);
                 if (need <= static_cast<long long>(c.ip.zbt.words)) return std::nullopt;
                 return fmt::format("{} frame buffer{} of {} x {} need {} words (two pixels a word), more than "
                                    "ip.zbt.words ({})",
                                    buffers == 2 ? "two" : "one", buffers == 2 ? "s" : "", res.width, res.height, need,
                                    c.ip.zbt.words);
               }});
  r.push_back({{"scene.camera.far", "scene.camera.near"}, [](const Config& c) -> std::optional<std::string> {
                 const Camera& cam = c.scene.camera;
                 if (cam.far > cam.near) return std::nullopt;
                 return fmt::format("scene.camera.far ({}) must be greater than scene.camera.near ({})", cam.far,
                                    cam.near);
               }});
  r.push_back({{"scene.camera.eye", "scene.camera.target"}, [](const Config& c) -> std::optional<std::string> {
                 const Camera& cam = c.scene.camera;
                 if (cam.eye != cam.target) return std::nullopt;
                 return "scene.camera.eye and scene.camera.target are the same point " + vec_text(cam.eye) +
                        ": the view has no direction";
               }});
  r.push_back({{"scene.camera.up", "scene.camera.eye", "scene.camera.target"},
               [](const Config& c) -> std::optional<std::string> {
                 const Camera& cam = c.scene.camera;
                 const glm::dvec3 dir = cam.target - cam.eye;
                 const double sin_angle = glm::length(glm::cross(dir, cam.up)) / (glm::length(dir) * glm::length(cam.up));
                 if (glm::length(cam.up) > 0 && sin_angle > 1e-9) return std::nullopt;
                 return "scene.camera.up " + vec_text(cam.up) + " must not be zero or along the view direction " +
                        vec_text(dir);
               }});
  // scene.objects replaces the short form of a one-object scene.
  r.push_back({short_form_object_keys(), [](const Config& c) -> std::optional<std::string> {
                 if (c.scene.object_list.empty()) return std::nullopt;
                 for (const std::string& k : short_form_object_keys())
                   if (c.origins.count(k))
                     return k + " is the short form of a one-object scene: with scene.objects, give it in each "
                                "object instead";
                 return std::nullopt;
               }});
  return r;
}

// The camera path's keys: frames strictly increasing, eye != target.
void check_camera_path(const Config& c) {
  const auto& path = c.scene.camera.path;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const std::string item = fmt::format("scene.camera.path[{}]", i);
    if (i > 0 && path[i].frame <= path[i - 1].frame)
      throw c.error_at(item + ".frame", fmt::format("frames must increase along the path (key {} is at frame {}, "
                                                    "this one at {})",
                                                    i - 1, path[i - 1].frame, path[i].frame));
    if (path[i].eye == path[i].target)
      throw c.error_at(item + ".target", "eye and target are the same point " + vec_text(path[i].eye) +
                                             ": the view has no direction");
    const glm::dvec3 dir = path[i].target - path[i].eye;
    const glm::dvec3& up = c.scene.camera.up;
    if (glm::length(glm::cross(dir, up)) / (glm::length(dir) * glm::length(up)) <= 1e-9)
      throw c.error_at(item + ".eye", "the view direction " + vec_text(dir) + " is along scene.camera.up " +
                                          vec_text(up));
  }
}

void check_rules(const Config& c) {
  for (const Rule& rule : rules()) {
    std::optional<std::string> message = rule.violated(c);
    if (!message) continue;
    std::string at = rule.keys.front();
    for (const std::string& k : rule.keys)
      if (c.origins.count(k)) {
        at = k;
        break;
      }
    throw c.error_at(at, *message);
  }
  check_camera_path(c);
}

// --- entry points -----------------------------------------------------------

void reject_binary(const std::string& text, const std::string& file) {
  int line = 1, column = 1;
  for (unsigned char ch : text) {
    if (ch == '\n') {
      ++line;
      column = 1;
      continue;
    }
    if (ch < 0x20 && ch != '\t' && ch != '\r')
      throw InputError(file, line, "", fmt::format("not a text file (byte {:#04x} at column {})", ch, column));
    ++column;
  }
}

// yaml-cpp 0.7's parser can stop making progress on some malformed text
// (",:\n-" for one): every HandleNextDocument then starts another empty
// document at the same place, and YAML::LoadAll never returns (found by
// tests/fuzz/fuzz_config). Walk the documents first and refuse text where a
// document starts where the previous one did.
struct DocumentStarts : YAML::EventHandler {
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& m) override { starts.push_back(m); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

void check_documents(const std::string& text, const std::string& file) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts d;
  while (parser.HandleNextDocument(d)) {
    const std::size_t n = d.starts.size();
    if (n >= 2 && d.starts[n - 1].pos <= d.starts[n - 2].pos) {
      const YAML::Mark& m = d.starts[n - 1];
      throw InputError(file, m.line + 1, "",
                       fmt::format("not valid YAML: nothing can be read from here on (column {})", m.column + 1));
    }
  }
}

// The first line up to `last` whose indentation has a tab (line, column),
// if any: yaml-cpp reports it as whatever the tab makes of the structure
// ("illegal map value"), so a parse error there is named for what it is.
std::optional<std::pair<int, int>> tab_indentation(const std::string& text, int last) {
  int line = 1;
  for (std::size_t pos = 0; pos < text.size() && line <= last; ++line) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::size_t content = text.find_first_not_of(" \t", pos);
    if (content < end) {
      const std::size_t tab = text.find('\t', pos);
      if (tab < content) return std::make_pair(line, static_cast<int>(tab - pos) + 1);
    }
    pos = end + 1;
  }
  return std::nullopt;
}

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
  if (!docs.empty()) Loader(c, Source{path, true}).apply_section(docs[0], "", 1);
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
