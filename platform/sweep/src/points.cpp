// SPDX-License-Identifier: Apache-2.0
#include "gfx/sweep/points.h"

#include <fmt/format.h>

namespace gfx::sweep {

std::string point_id(std::size_t index, std::size_t count) {
  std::size_t digits = 3;
  for (std::size_t n = 1000; n < count; n *= 10) ++digits;
  return fmt::format("p{:0{}}", index, digits);
}

std::vector<std::string> Point::overrides(const SweepFile& s) const {
  std::vector<std::string> out;
  for (const FixedOverride& f : s.set)
    for (const std::string& t : f.targets) out.push_back(t + "=" + f.value);
  for (const auto& [key, value] : values)
    for (const std::string& t : s.targets_of(key)) out.push_back(t + "=" + value);
  return out;
}

std::vector<Point> expand_points(const SweepFile& s) {
  std::size_t count = 1;
  for (const Dimension& d : s.dimensions) count *= d.size();
  std::vector<Point> points;
  points.reserve(count);
  std::vector<std::size_t> coords(s.dimensions.size(), 0);
  for (std::size_t i = 0; i < count; ++i) {
    // Mixed-radix digits of i, the last dimension least significant.
    std::size_t rest = i;
    for (std::size_t d = s.dimensions.size(); d-- > 0;) {
      coords[d] = rest % s.dimensions[d].size();
      rest /= s.dimensions[d].size();
    }
    Point p;
    p.index = i;
    p.id = point_id(i, count);
    p.coords = coords;
    for (std::size_t d = 0; d < s.dimensions.size(); ++d)
      for (const SweptKey& k : s.dimensions[d].keys) p.values.emplace_back(k.key, k.values[coords[d]]);
    points.push_back(std::move(p));
  }
  return points;
}

}  // namespace gfx::sweep
