// SPDX-License-Identifier: Apache-2.0
// A sweep file: a base platform config, the keys to vary (grid: cartesian
// product; zip: keys whose lists advance together), the metrics to collect
// from each point's stats.json, and how to run the points.
//
//   base: ../scenes/bunny.yaml            # platform config, relative to this file
//   set: {platform.fidelity: at}          # optional: fixed overrides for every point
//   grid:                                 # each key a non-empty list of values
//     ip.clipper.ii_cycles: [1, 30]
//   zip:                                  # one group (a mapping) or a list of groups;
//     ip.clipper.fifo_depth: [2, 4, 16]   # the lists of a group have one length
//     ip.clipper.almost_full: [2, 4, 14]
//   metrics: [frames_per_s, bounding_stage, stages.clipper.stall_out_cycles]
//
// A '*' in a key stands for one whole part of the path and sets every
// schema key it matches to the same value: `ip.*.fifo_depth: [2, 16]` gives
// every stage's input FIFO 2 entries, then 16 (one column, ip.*.fifo_depth).
//   repeat: 3                             # optional: runs per point (median wall time)
//   time_limit_s: 120                     # optional: per run; default 600
//   timing_reference: at                  # optional: for timing_error_pct; default cycle
//
// Validated like the configs: an unknown key, a swept key the base config's
// schema does not have, an empty list, zip lists of unequal length, an
// unknown metric, or a value the config loader rejects for its key (each
// point is loaded with its overrides) is a config::InputError naming the
// sweep file, the line and the key.
#pragma once

#include <string>
#include <vector>

#include "gfx/config/input_error.h"

namespace gfx::sweep {

// A key and its values; each value as YAML flow text ("30", "float18",
// "[0, 0, 5]"), which is also what `vp run --set key=value` takes.
struct SweptKey {
  std::string key;                   // as written (may hold '*')
  std::vector<std::string> targets;  // the config keys it sets
  std::vector<std::string> values;
  std::vector<int> value_lines;  // line of each value in the sweep file
  int line = 0;                  // line of the key
};

// One axis of the sweep: a grid key alone, or a zip group (keys advancing
// together, all lists of one length).
struct Dimension {
  std::vector<SweptKey> keys;
  bool zip = false;
  std::size_t size() const { return keys.empty() ? 0 : keys.front().values.size(); }
};

struct FixedOverride {
  std::string key, value;
  std::vector<std::string> targets;
  int line = 0;
};

struct SweepFile {
  std::string path;  // the sweep file as given
  std::string base;  // the base config, resolved against the sweep file's folder
  int base_line = 0;
  std::vector<FixedOverride> set;
  // In the order the file writes them: the grid's keys (one dimension each)
  // and the zip groups, as their sections appear. The first dimension is
  // the outermost loop of the point order; its first key is the plots' x axis.
  std::vector<Dimension> dimensions;
  std::vector<std::string> metrics;
  std::vector<int> metric_lines;
  int repeat = 1;
  double time_limit_s = 600.0;
  std::string timing_reference = "cycle";

  // Every swept key in column order (dimension by dimension).
  std::vector<std::string> swept_keys() const;
  // The config keys that sweep key `key` (swept or fixed) sets.
  std::vector<std::string> targets_of(const std::string& key) const;
};

// Throws config::InputError on any bad input.
SweepFile load_sweep(const std::string& path);
// The same from text; `path` names it in errors and resolves `base`.
SweepFile parse_sweep(const std::string& text, const std::string& path);

}  // namespace gfx::sweep
