// SPDX-License-Identifier: Apache-2.0
#include "gfx/sweep/metrics.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>

#include <fmt/format.h>

#include "gfx/config/input_error.h"
#include "gfx/output/stats.h"

namespace gfx::sweep {

namespace {

using nlohmann::json;

std::vector<std::string> split(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t dot = path.find('.', start);
    parts.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) return parts;
    start = dot + 1;
  }
}

// Sections of stats.json whose children are not known in advance (any child
// name is a valid metric; a missing child counts zero).
const std::set<std::string>& open_count_sections() {
  static const std::set<std::string> s = {"lines_rejected_by_reason"};
  return s;
}

// Every leaf path of stats.json that a sweep may name. Built from the
// stats.json writer itself (every key is in every stats.json: a RunStats
// with one entry per pipeline stage has them all).
const std::set<std::string>& stats_fields() {
  static const std::set<std::string> fields = [] {
    output::RunStats sample;
    sample.timed = true;
    for (const std::string& s : config::stage_names()) sample.stage(s);
    std::set<std::string> out;
    std::function<void(const json&, const std::string&)> walk = [&](const json& j, const std::string& prefix) {
      if (j.is_object() && !open_count_sections().count(prefix)) {
        for (auto it = j.begin(); it != j.end(); ++it) walk(it.value(), prefix.empty() ? it.key() : prefix + "." + it.key());
      } else if (j.is_array() && !j.empty() && j.front().is_object() && j.front().contains("name")) {
        for (const json& e : j) {
          const std::string base = prefix + "." + e["name"].get<std::string>();
          for (auto it = e.begin(); it != e.end(); ++it)
            if (it.key() != "name") walk(it.value(), base + "." + it.key());
        }
      } else if (!j.is_object()) {
        out.insert(prefix);
      }
    };
    walk(output::to_json(sample), "");
    return out;
  }();
  return fields;
}

// The stats.json value at a dotted path; nullptr if absent. In an array of
// objects with "name" (the stage list) a part selects the element by name.
const json* lookup(const json& root, const std::string& path) {
  const json* j = &root;
  for (const std::string& part : split(path)) {
    if (j->is_object()) {
      auto it = j->find(part);
      if (it == j->end()) return nullptr;
      j = &*it;
    } else if (j->is_array()) {
      const json* found = nullptr;
      for (const json& e : *j)
        if (e.is_object() && e.contains("name") && e["name"] == part) {
          found = &e;
          break;
        }
      if (!found) return nullptr;
      j = found;
    } else {
      return nullptr;
    }
  }
  return j;
}

std::optional<double> number_at(const json& stats, const std::string& path) {
  const json* j = lookup(stats, path);
  if (!j || !j->is_number()) return std::nullopt;
  return j->get<double>();
}

std::string leaf_text(const json& j) {
  if (j.is_number_unsigned()) return fmt::format("{}", j.get<std::uint64_t>());
  if (j.is_number_integer()) return fmt::format("{}", j.get<std::int64_t>());
  if (j.is_number_float()) return fmt::format("{}", j.get<double>());  // as stats.json has it
  if (j.is_boolean()) return j.get<bool>() ? "true" : "false";
  if (j.is_string()) return j.get<std::string>();
  if (j.is_array()) {
    std::string s;
    for (const json& e : j) s += (s.empty() ? "" : "+") + leaf_text(e);
    return s;
  }
  return "";
}

// Derived rates: numerator field per simulated second.
const std::map<std::string, std::string>& rates() {
  static const std::map<std::string, std::string> m = {{"vertices_per_s", "vertices_in"},
                                                       {"lines_per_s", "lines_in"},
                                                       {"pixels_per_s", "pixels_written"},
                                                       {"frames_per_s", "frames"}};
  return m;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

const std::vector<std::string>& derived_metrics() {
  static const std::vector<std::string> v = {"vertices_per_s",  "lines_per_s",     "pixels_per_s",
                                             "frames_per_s",    "speed_ratio",     "bounding_stage",
                                             "bounding_stage_busy_pct", "timing_error_pct", "pixels_differing"};
  return v;
}

std::string check_metric(const std::string& name) {
  const auto& derived = derived_metrics();
  if (std::find(derived.begin(), derived.end(), name) != derived.end()) return "";
  if (stats_fields().count(name)) return "";
  for (const std::string& open : open_count_sections())
    if (name.size() > open.size() + 1 && name.compare(0, open.size() + 1, open + ".") == 0) return "";
  // A section rather than a field?
  std::vector<std::string> children;
  for (const std::string& f : stats_fields())
    if (f.size() > name.size() && f.compare(0, name.size() + 1, name + ".") == 0) children.push_back(f);
  if (!children.empty()) {
    std::string list;
    for (std::size_t i = 0; i < children.size() && i < 6; ++i) list += (i ? ", " : "") + children[i];
    return "a section of stats.json, not a field (name one of its fields: " + list +
           (children.size() > 6 ? ", ..." : "") + ")";
  }
  std::string best;
  std::size_t best_d = std::string::npos;
  auto consider = [&](const std::string& c) {
    const std::size_t d = config::edit_distance(name, c);
    if (d < best_d) best_d = d, best = c;
  };
  for (const std::string& f : stats_fields()) consider(f);
  for (const std::string& d : derived) consider(d);
  if (best_d <= 3) return "unknown metric (did you mean " + best + "?)";
  return "unknown metric (a stats.json field such as stages.clipper.busy_cycles, or one of vertices_per_s, "
         "lines_per_s, pixels_per_s, frames_per_s, speed_ratio, bounding_stage, bounding_stage_busy_pct, "
         "timing_error_pct, pixels_differing)";
}

bool needs_double_reference(const std::vector<std::string>& metrics) {
  return std::find(metrics.begin(), metrics.end(), "pixels_differing") != metrics.end();
}

bool needs_timing_reference(const std::vector<std::string>& metrics) {
  return std::find(metrics.begin(), metrics.end(), "timing_error_pct") != metrics.end();
}

std::string format_number(double v) {
  if (!std::isfinite(v)) return "";
  if (v == std::floor(v) && std::fabs(v) < 1e15) return fmt::format("{}", static_cast<long long>(v));
  const double rounded = std::stod(fmt::format("{:.7g}", v));
  return fmt::format("{}", rounded);
}

BoundingUnit bounding_unit(const json& stats, const config::Config& cfg) {
  struct Candidate {
    std::string name;
    double busy_ns;
  };
  std::vector<Candidate> units;
  if (auto it = stats.find("stages"); it != stats.end() && it->is_array()) {
    for (const json& s : *it) {
      if (!s.contains("busy_cycles") || !s.contains("name")) continue;
      const std::string name = s["name"].get<std::string>();
      double mhz = cfg.platform.clocks.sys_mhz;
      try {
        mhz = cfg.platform.clocks.mhz(cfg.ip.stage(name).clock);
      } catch (const std::out_of_range&) {
        // a stage the config does not time: the sys clock
      }
      units.push_back({name, s["busy_cycles"].get<double>() * 1e3 / mhz});
    }
  }
  if (units.empty()) return {};
  // The CPU's cycles: its instructions x CPI (RV32) and its bus accesses.
  const auto reads = number_at(stats, "cpu.reads"), writes = number_at(stats, "cpu.writes");
  if (const auto cycles = number_at(stats, "cpu.cycles"))
    units.push_back({"cpu", *cycles * 1e3 / cfg.platform.clocks.cpu_mhz});
  else if (reads && writes)
    units.push_back({"cpu", (*reads + *writes) * cfg.platform.cpu.bus_cycles_per_access * 1e3 /
                                cfg.platform.clocks.cpu_mhz});
  double most = 0.0;
  for (const Candidate& c : units) most = std::max(most, c.busy_ns);
  if (most <= 0.0) return {};  // nothing was busy (reference: no time)
  BoundingUnit b;
  b.busy_ns = most;
  for (const Candidate& c : units)
    if (c.busy_ns == most) b.name += (b.name.empty() ? "" : "+") + c.name;
  return b;
}

std::string evaluate_metric(const std::string& name, const MetricInputs& in) {
  const json& stats = *in.stats;
  const std::optional<double> sim_ns = number_at(stats, "sim_time_ns");
  const bool timed = sim_ns && *sim_ns > 0.0;

  if (auto r = rates().find(name); r != rates().end()) {
    const auto n = number_at(stats, r->second);
    if (!timed || !n) return "";
    return format_number(*n / (*sim_ns * 1e-9));
  }
  if (name == "speed_ratio") {
    const auto wall = number_at(stats, "wall_s");
    if (!timed || !wall || *wall <= 0.0) return "";
    return format_number(*sim_ns * 1e-9 / *wall);
  }
  if (name == "bounding_stage" || name == "bounding_stage_busy_pct") {
    const BoundingUnit b = bounding_unit(stats, *in.config);
    if (b.name.empty()) return "";
    if (name == "bounding_stage") return b.name;
    return timed ? format_number(100.0 * b.busy_ns / *sim_ns) : "";
  }
  if (name == "timing_error_pct") {
    if (!timed || !in.reference_sim_time_ns || *in.reference_sim_time_ns <= 0.0) return "";
    return format_number(100.0 * (*sim_ns - *in.reference_sim_time_ns) / *in.reference_sim_time_ns);
  }
  if (name == "pixels_differing") return in.pixels_differing ? fmt::format("{}", *in.pixels_differing) : "";

  const json* j = lookup(stats, name);
  if (!j) {
    for (const std::string& open : open_count_sections())
      if (name.compare(0, open.size() + 1, open + ".") == 0 && lookup(stats, open)) return "0";
    return "";
  }
  return leaf_text(*j);
}

std::string metric_unit(const std::string& name) {
  static const std::map<std::string, std::string> exact = {
      {"vertices_per_s", "vertices/s, simulated"},
      {"lines_per_s", "lines/s, simulated"},
      {"pixels_per_s", "pixels/s, simulated"},
      {"frames_per_s", "frames/s, simulated"},
      {"speed_ratio", "simulated s per wall s"},
      {"bounding_stage", "unit with the most busy time"},
      {"bounding_stage_busy_pct", "% of simulated time"},
      {"timing_error_pct", "% of the timing reference's sim time"},
      {"pixels_differing", "pixels"},
      {"point_wall_s", "s, wall clock"},
      {"sim_time_ns", "ns, simulated"},
      {"wall_s", "s, wall clock"},
      {"frames", "frames"},
      {"vertices_in", "vertices"},
      {"pixels_written", "pixels"},
      {"coordinates_saturated", "coordinates"},
      {"zbt.reads", "ZBT words"},
      {"zbt.writes", "ZBT words"},
      {"zbt.conflict_cycles", "ZBT cycles"},
      {"dvi.frames", "frames"},
      {"dvi.underruns", "underruns"},
      {"cpu.reads", "bus accesses"},
      {"cpu.writes", "bus accesses"},
      {"cpu.bus_errors", "bus accesses"},
  };
  if (auto it = exact.find(name); it != exact.end()) return it->second;
  const std::string leaf = split(name).back();
  if (ends_with(leaf, "_cycles")) return "cycles";
  if (leaf == "max_fifo_occupancy") return "FIFO entries";
  if (leaf == "items_in" || leaf == "items_out") return "items";
  if (name.compare(0, 6, "lines_") == 0) return "lines";
  if (name.find("float_exceptions.") != std::string::npos) return "exceptions";
  return "count";
}

std::string key_unit(const std::string& key) {
  const std::string leaf = split(key).back();
  if (ends_with(leaf, "_mhz")) return "MHz";
  if (ends_with(leaf, "_ns")) return "ns";
  if (ends_with(leaf, "_deg") || leaf == "rotate_deg_per_frame") return "degrees";
  if (ends_with(leaf, "_cycles") || leaf == "bus_cycles_per_access" || leaf == "cycles_per_pixel") return "cycles";
  if (leaf == "fifo_depth" || leaf == "almost_full") return "FIFO entries";
  if (leaf == "words") return "36-bit words";
  if (leaf == "triangles") return "triangles";
  if (leaf == "cells") return "cells";
  if (leaf == "width" || leaf == "height") return "pixels";
  if (leaf == "frames") return "frames";
  return "";
}

}  // namespace gfx::sweep
