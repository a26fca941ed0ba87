// SPDX-License-Identifier: Apache-2.0
// The points of a sweep: the cartesian product of its dimensions (a grid key,
// or a zip group advancing together), the first dimension outermost and the
// last varying fastest. The order and the ids depend only on the sweep file.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "gfx/sweep/sweep_file.h"

namespace gfx::sweep {

struct Point {
  std::size_t index = 0;                                     // 0-based, in point order
  std::string id;                                            // "p000", "p001", ... (at least 3 digits)
  std::vector<std::size_t> coords;                           // index into each dimension
  std::vector<std::pair<std::string, std::string>> values;   // swept key -> value text, column order

  // `--set` arguments for `vp run`: the sweep's fixed overrides, then this
  // point's values ("key=value").
  std::vector<std::string> overrides(const SweepFile& s) const;
};

std::vector<Point> expand_points(const SweepFile& s);

// The id of point `index` in a sweep of `count` points.
std::string point_id(std::size_t index, std::size_t count);

}  // namespace gfx::sweep
