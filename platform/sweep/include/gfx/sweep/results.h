// SPDX-License-Identifier: Apache-2.0
// The results of a sweep: one PointResult per point, kept as
// DIR/points/<id>/result.json by whoever ran the point (vp sweep, or the
// command --list printed), and gathered into DIR/results.csv:
//
//   point,<swept key>...,<metric>...,status,reason,point_wall_s
//
// one row per point in point order, whatever order the points finished in.
// status is "ok" or "failed" (reason says why: exit status and the last line
// of stderr, the signal, or the time limit). point_wall_s is the median wall
// time of the point's `vp run` processes; every other column depends only on
// the sweep, so two runs of one sweep give CSVs equal but for that column.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "gfx/sweep/points.h"
#include "gfx/sweep/sweep_file.h"

namespace gfx::sweep {

struct PointResult {
  std::string id;
  std::vector<std::pair<std::string, std::string>> values;  // swept key -> value text
  std::map<std::string, std::string> metrics;               // name -> CSV text ("" if none)
  std::string status;                                       // "ok" or "failed"
  std::string reason;                                       // why it failed ("" if ok)
  double wall_s = 0.0;                                      // median over the runs
  std::vector<double> wall_runs;                            // every run's wall time

  bool ok() const { return status == "ok"; }
  // Whether this result belongs to `p` of sweep `s`: same id, same swept
  // values, and a value for every metric.
  bool matches(const SweepFile& s, const Point& p) const;
};

nlohmann::json to_json(const PointResult& r);
PointResult point_result_from_json(const nlohmann::json& j);  // throws std::runtime_error

// DIR/points/<id>
std::string point_dir(const std::string& out_dir, const std::string& id);
void write_point_result(const std::string& path, const PointResult& r);
std::optional<PointResult> read_point_result(const std::string& path);  // nullopt if absent or unreadable

// The CSV text: the header, then a row for each point that has a result.
std::string results_csv(const SweepFile& s, const std::vector<Point>& points,
                        const std::map<std::string, PointResult>& results);
// Writes it atomically (a temporary file renamed over the old one).
void write_results_csv(const std::string& path, const SweepFile& s, const std::vector<Point>& points,
                       const std::map<std::string, PointResult>& results);
// Reads a results.csv back into PointResults for the sweep's points (rows
// whose columns do not fit the sweep are left out). Missing file: empty.
std::map<std::string, PointResult> read_results_csv(const std::string& path, const SweepFile& s);

// RFC 4180: fields with a comma, quote or line break are quoted.
std::string csv_field(const std::string& s);
std::vector<std::vector<std::string>> parse_csv(const std::string& text);

double median(std::vector<double> v);

}  // namespace gfx::sweep
