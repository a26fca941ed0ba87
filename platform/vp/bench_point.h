// SPDX-License-Identifier: Apache-2.0
// `vp bench`'s options, its measured points and what writes them out
// (bench_command.cpp measures, bench_report.cpp writes bench.json and
// bench.md).
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench_util.h"
#include "softpipe_bench.h"

namespace gfx::vp::bench_data {

using bench_util::median;
using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

struct BenchOptions {
  std::string out_dir = "out/bench";
  int repeat = 5;
  std::vector<std::string> levels = {"reference", "lt", "at", "cycle"};
  std::vector<std::string> formats = {"float18", "float32"};
  std::vector<std::string> scenes = {"cube", "teapot", "bunny", "sphere70k"};
  std::vector<std::string> isas = {"host", "rv32"};  // platform.cpu.isa at the timed levels
  std::vector<std::string> overrides;  // --set, passed to every run
};

struct Point {
  std::string scene, level, format, isa = "host";
  fs::path config, dir;
  double sys_mhz = 0;
  std::vector<double> wall_s, process_wall_s, process_cpu_s;
  double sim_time_ns = 0;
  int frames = 0;
  std::uint64_t lines_in = 0, pixels_written = 0;
  long max_rss_kb = 0;
  std::string failure;  // non-empty: a run failed (first line of its output)
  std::optional<bool> frames_equal_reference;

  bool timed() const { return level != "reference"; }
  double wall() const { return median(wall_s); }
  double cpu() const { return median(process_cpu_s); }
  std::optional<double> speed_ratio() const {
    if (!timed() || wall() <= 0) return std::nullopt;
    return sim_time_ns * 1e-9 / wall();
  }
  std::optional<double> cycles_per_s() const {
    if (!timed() || wall() <= 0) return std::nullopt;
    return sim_time_ns * sys_mhz / 1000.0 / wall();
  }
  // The same two per second of the child process's CPU time.
  double cpu_speed_ratio() const { return sim_time_ns * 1e-9 / cpu(); }
  double cycles_per_cpu_s() const { return sim_time_ns * sys_mhz / 1000.0 / cpu(); }
  // Frames per wall-clock second of the run (not the simulated frames/s).
  std::optional<double> wall_frames_per_s() const {
    if (wall() <= 0) return std::nullopt;
    return frames / wall();
  }
};

inline Json opt_json(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

// Everything the run measured, for the two reports.
struct BenchReport {
  const BenchOptions& options;
  const std::vector<Point>& points;
  const std::vector<bench_util::Goal>& goals;
  const std::map<std::string, std::string>& absent;  // level -> what vp run said
  const SoftpipeRuns& softpipe;
  const Json& machine;
  double total_s;
};

void write_bench_json(const BenchReport& r, const fs::path& file);
void write_bench_md(const BenchReport& r, const fs::path& file);

}  // namespace gfx::vp::bench_data
