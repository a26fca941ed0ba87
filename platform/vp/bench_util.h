// SPDX-License-Identifier: Apache-2.0
// Helpers of `vp bench`: medians, the scene
// lookup, the machine's description, file comparison, number formatting.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gfx/sweep/results.h"

namespace gfx::vp::bench_util {

using sweep::median;  // one median for bench, sweep and tradeoff
std::string first_line(const std::string& s);
// A scene name (configs/scenes/NAME.yaml, looked up from the working
// directory, then beside the vp executable's source tree) or a config path.
std::optional<std::filesystem::path> find_scene(const std::string& s);
std::string cpu_model();     // lscpu's model name
std::string load_average();  // /proc/loadavg's three numbers
std::string utc_now();
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);
// Three significant digits, without exponent notation for ordinary sizes.
std::string sig3(double v);
std::string sig3_opt(const std::optional<double>& v);

// A goal measured on each scene (or on one): value per scene, target, met.
struct Goal {
  std::string name, unit, comparison;  // comparison: "<=" or ">="
  double target = 0;
  std::string format;
  std::map<std::string, std::optional<double>> by_scene;  // scene -> value (nullopt: n/a)
  std::map<std::string, std::optional<double>> by_scene_cpu;  // the same from process CPU time
  std::string note;  // why n/a

  // A scene's value from the wall times and from the process CPU times.
  void set(const std::string& scene, std::optional<double> from_wall, std::optional<double> from_cpu) {
    by_scene[scene] = from_wall;
    by_scene_cpu[scene] = from_cpu;
  }

  std::optional<double> worst() const {
    std::optional<double> w;
    for (const auto& [s, v] : by_scene)
      if (v && (!w || (comparison == "<=" ? *v > *w : *v < *w))) w = v;
    return w;
  }
  std::optional<bool> met() const {
    const auto w = worst();
    if (!w) return std::nullopt;
    return comparison == "<=" ? *w <= target : *w >= target;
  }
};

inline Goal make_goal(std::string name, std::string unit, std::string comparison, double target, std::string format) {
  Goal g;
  g.name = std::move(name);
  g.unit = std::move(unit);
  g.comparison = std::move(comparison);
  g.target = target;
  g.format = std::move(format);
  return g;
}

}  // namespace gfx::vp::bench_util
