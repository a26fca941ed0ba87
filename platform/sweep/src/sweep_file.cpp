// SPDX-License-Identifier: Apache-2.0
// Loading a sweep file: YAML -> SweepFile, every error an InputError naming
// the sweep file, the line and the key; then each point's overrides checked
// by loading the base config with them.
#include "gfx/sweep/sweep_file.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "gfx/config/config.h"
#include "gfx/config/schema.h"
#include "gfx/sweep/metrics.h"
#include "gfx/sweep/points.h"

namespace gfx::sweep {

namespace fs = std::filesystem;
using config::InputError;

std::vector<std::string> SweepFile::swept_keys() const {
  std::vector<std::string> keys;
  for (const Dimension& d : dimensions)
    for (const SweptKey& k : d.keys) keys.push_back(k.key);
  return keys;
}

std::vector<std::string> SweepFile::targets_of(const std::string& key) const {
  for (const Dimension& d : dimensions)
    for (const SweptKey& k : d.keys)
      if (k.key == key) return k.targets;
  for (const FixedOverride& f : set)
    if (f.key == key) return f.targets;
  return {key};
}

namespace {

const char* const kTopKeys[] = {"base", "set", "grid", "zip", "metrics", "repeat", "time_limit_s", "timing_reference"};

std::string top_keys_text() {
  std::string s;
  for (const char* k : kTopKeys) s += (s.empty() ? "" : ", ") + std::string(k);
  return s;
}

class Parser {
 public:
  explicit Parser(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& message) const {
    throw InputError(file_, line(at), key, message);
  }
  [[noreturn]] void fail(int line, const std::string& key, const std::string& message) const {
    throw InputError(file_, line, key, message);
  }
  int line(const YAML::Node& n, int fallback = 0) const { return n.Mark().line >= 0 ? n.Mark().line + 1 : fallback; }

  SweepFile parse(const YAML::Node& doc) {
    SweepFile s;
    s.path = file_;
    if (doc.IsNull()) fail(1, "", "empty sweep file (expected " + top_keys_text() + ")");
    if (!doc.IsMap()) fail(doc, "", "expected a mapping of keys (" + top_keys_text() + ") at the top level");
    std::map<std::string, int> seen;
    for (const auto& kv : doc) {
      const std::string name = kv.first.IsScalar() ? kv.first.Scalar() : "";
      const int key_line = line(kv.first);
      if (name.empty()) fail(key_line, "", "a key must be a plain name");
      if (auto [it, fresh] = seen.emplace(name, key_line); !fresh)
        fail(key_line, name, fmt::format("duplicate key (first set at line {})", it->second));
      const YAML::Node& v = kv.second;
      if (name == "base") {
        if (!v.IsScalar() || v.Scalar().empty()) fail(v.IsNull() ? key_line : line(v, key_line), name, "expected a config file path");
        const fs::path p(v.Scalar());
        const fs::path dir = fs::path(file_).parent_path();
        s.base = (p.is_absolute() ? p : (dir.empty() ? fs::path(".") : dir) / p).lexically_normal().string();
        s.base_line = line(v, key_line);
      } else if (name == "set") {
        parse_set(s, v, key_line);
      } else if (name == "grid") {
        parse_grid(s, v, key_line);
      } else if (name == "zip") {
        parse_zip(s, v, key_line);
      } else if (name == "metrics") {
        parse_metrics(s, v, key_line);
      } else if (name == "repeat") {
        long long n = 0;
        if (!integer(v, n) || n < 1 || n > 1000)
          fail(line(v, key_line), name, "expected an integer in [1, 1000], got " + describe(v));
        s.repeat = static_cast<int>(n);
      } else if (name == "time_limit_s") {
        double t = 0;
        if (!real(v, t) || !(t > 0.0))
          fail(line(v, key_line), name, "expected a number of seconds > 0, got " + describe(v));
        s.time_limit_s = t;
      } else if (name == "timing_reference") {
        if (!v.IsScalar() || (v.Scalar() != "lt" && v.Scalar() != "at" && v.Scalar() != "cycle"))
          fail(line(v, key_line), name, "expected one of lt, at, cycle, got " + describe(v));
        s.timing_reference = v.Scalar();
      } else {
        fail(key_line, name, "unknown key (expected one of " + top_keys_text() + ")");
      }
    }
    if (s.base.empty()) fail(1, "base", "missing: the platform config the sweep varies (base: PATH)");
    if (s.metrics.empty()) fail(1, "metrics", "missing: the list of stats.json fields to collect");
    return s;
  }

 private:
  static std::string describe(const YAML::Node& n) {
    if (n.IsNull() || !n.IsDefined()) return "no value";
    if (n.IsSequence()) return fmt::format("a sequence of {}", n.size());
    if (n.IsMap()) return "a mapping";
    return "\"" + n.Scalar() + "\"";
  }
  static bool integer(const YAML::Node& n, long long& out) {
    if (!n.IsScalar()) return false;
    const std::string& t = n.Scalar();
    char* end = nullptr;
    errno = 0;
    out = std::strtoll(t.c_str(), &end, 10);
    return !t.empty() && *end == '\0' && errno == 0;
  }
  static bool real(const YAML::Node& n, double& out) {
    if (!n.IsScalar()) return false;
    const std::string& t = n.Scalar();
    char* end = nullptr;
    out = std::strtod(t.c_str(), &end);
    return !t.empty() && *end == '\0' && std::isfinite(out);
  }
  static std::string flow_text(const YAML::Node& n) {
    YAML::Emitter e;
    e << YAML::Flow << n;
    return e.c_str();
  }

  // The schema keys a sweep key names: itself, or with '*' parts every key
  // that matches part for part.
  static std::vector<std::string> matching_keys(const std::string& pattern) { return config::matching_keys(pattern); }

  // A dotted config key (or pattern) of the schema, whose keys no other
  // entry of the sweep sets; returns the keys it sets.
  std::vector<std::string> config_key(const YAML::Node& k, const std::string& section) {
    const int at = line(k);
    if (!k.IsScalar() || k.Scalar().empty()) fail(at, section, "expected dotted config keys (platform.clocks.sys_mhz)");
    const std::string key = k.Scalar();
    const std::vector<std::string> targets = matching_keys(key);
    if (targets.empty()) {
      bool is_section = false;
      for (const config::KeySpec& spec : config::schema())
        if (spec.path.compare(0, key.size() + 1, key + ".") == 0) is_section = true;
      fail(at, key, is_section ? "a section of the config, not a key: name one of its keys"
                    : key.find('*') != std::string::npos
                        ? "matches no key of the base config's schema ('*' stands for one part of the path)"
                        : "not a key of the base config's schema (see configs/default.yaml)");
    }
    for (const std::string& t : targets)
      if (auto [it, fresh] = used_.emplace(t, at); !fresh)
        fail(at, key, t == key ? fmt::format("set twice in the sweep (first at line {})", it->second)
                               : fmt::format("sets {}, which line {} sets too", t, it->second));
    return targets;
  }

  SweptKey swept_key(const YAML::Node& k, const YAML::Node& values, const std::string& section) {
    SweptKey sk;
    sk.targets = config_key(k, section);
    sk.key = k.Scalar();
    sk.line = line(k);
    if (!values.IsSequence()) fail(line(values, sk.line), sk.key, "expected a list of values, got " + describe(values));
    if (values.size() == 0) fail(line(values, sk.line), sk.key, "empty list of values");
    for (const YAML::Node& v : values) {
      if (v.IsNull()) fail(line(v, sk.line), sk.key, "a value is missing in the list");
      sk.values.push_back(flow_text(v));
      sk.value_lines.push_back(line(v, sk.line));
    }
    return sk;
  }

  void parse_set(SweepFile& s, const YAML::Node& v, int key_line) {
    if (v.IsNull()) return;
    if (!v.IsMap()) fail(line(v, key_line), "set", "expected a mapping of config keys to values");
    for (const auto& kv : v) {
      FixedOverride f;
      f.targets = config_key(kv.first, "set");
      f.key = kv.first.Scalar();
      f.line = line(kv.second, line(kv.first));
      if (kv.second.IsNull()) fail(f.line, f.key, "no value");
      f.value = flow_text(kv.second);
      s.set.push_back(std::move(f));
    }
  }

  void parse_grid(SweepFile& s, const YAML::Node& v, int key_line) {
    if (!v.IsMap() || v.size() == 0)
      fail(line(v, key_line), "grid", "expected a mapping of config keys to lists of values");
    for (const auto& kv : v) {
      Dimension d;
      d.keys.push_back(swept_key(kv.first, kv.second, "grid"));
      s.dimensions.push_back(std::move(d));
    }
  }

  void parse_zip_group(SweepFile& s, const YAML::Node& g, int key_line) {
    if (!g.IsMap() || g.size() == 0)
      fail(line(g, key_line), "zip", "expected a mapping of config keys to lists of one length");
    Dimension d;
    d.zip = true;
    for (const auto& kv : g) {
      SweptKey k = swept_key(kv.first, kv.second, "zip");
      if (!d.keys.empty() && k.values.size() != d.keys.front().values.size())
        fail(k.line, k.key,
             fmt::format("{} values, but {} (line {}) has {}: zipped lists advance together and need one length",
                         k.values.size(), d.keys.front().key, d.keys.front().line, d.keys.front().values.size()));
      d.keys.push_back(std::move(k));
    }
    s.dimensions.push_back(std::move(d));
  }

  void parse_zip(SweepFile& s, const YAML::Node& v, int key_line) {
    if (v.IsSequence()) {
      if (v.size() == 0) fail(line(v, key_line), "zip", "empty list of zip groups");
      for (const YAML::Node& g : v) parse_zip_group(s, g, line(g, key_line));
    } else {
      parse_zip_group(s, v, key_line);
    }
  }

  void parse_metrics(SweepFile& s, const YAML::Node& v, int key_line) {
    if (!v.IsSequence()) fail(line(v, key_line), "metrics", "expected a list of metric names, got " + describe(v));
    if (v.size() == 0) fail(line(v, key_line), "metrics", "empty list of metrics");
    std::set<std::string> seen;
    for (const YAML::Node& m : v) {
      const int at = line(m, key_line);
      if (!m.IsScalar() || m.Scalar().empty()) fail(at, "metrics", "expected a metric name, got " + describe(m));
      const std::string name = m.Scalar();
      if (const std::string why = check_metric(name); !why.empty()) fail(at, name, why);
      if (!seen.insert(name).second) fail(at, name, "listed twice in metrics");
      s.metrics.push_back(name);
      s.metric_lines.push_back(at);
    }
  }

  std::string file_;
  std::map<std::string, int> used_;  // config keys set by the sweep -> line
};

// Loads the base config with every point's overrides, so a value of the
// wrong type or out of range is reported where the sweep file sets it.
void check_points(const SweepFile& s) {
  {
    std::error_code ec;
    if (!fs::is_regular_file(s.base, ec))
      throw InputError(s.path, s.base_line, "base", "cannot open the base config " + s.base);
  }
  config::load_config(s.base);  // errors in the base config itself name the base file
  for (const Point& p : expand_points(s)) {
    try {
      config::load_config(s.base, p.overrides(s));
    } catch (const InputError& e) {
      // The override that failed is "--set KEY=VALUE"; find its line in the sweep file.
      int at = 0;
      std::string key = e.key;
      auto sets = [&](const std::vector<std::string>& targets) {
        return std::find(targets.begin(), targets.end(), e.key) != targets.end();
      };
      for (const Dimension& d : s.dimensions)
        for (const SweptKey& k : d.keys)
          if (sets(k.targets)) at = k.value_lines[p.coords[&d - s.dimensions.data()]], key = k.key;
      for (const FixedOverride& f : s.set)
        if (sets(f.targets)) at = f.line, key = f.key;
      if (at == 0 && e.file.compare(0, 6, "--set ") != 0) throw;  // not from the sweep
      std::string where;
      for (const auto& [k, v] : p.values) where += (where.empty() ? "" : ", ") + k + "=" + v;
      throw InputError(s.path, at, key,
                       e.message + " (point " + p.id + (where.empty() ? "" : ": " + where) + ")");
    }
  }
}

}  // namespace

SweepFile parse_sweep(const std::string& text, const std::string& path) {
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(path, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "not valid YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(path, 0, "", "not valid YAML: " + e.msg);
  }
  SweepFile s = Parser(path).parse(doc);
  check_points(s);
  return s;
}

SweepFile load_sweep(const std::string& path) {
  return parse_sweep(config::read_input_file(path, "sweep file"), path);
}

}  // namespace gfx::sweep
