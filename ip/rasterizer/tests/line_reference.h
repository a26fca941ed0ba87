// SPDX-License-Identifier: Apache-2.0
// Test helpers: a line's pixels via draw_line, and an independent reference
// pixel set computed from the ideal line with exact integer rationals
// (minor = ideal rounded to nearest, ties to the smaller minor coordinate).
#pragma once

#include <algorithm>
#include <cstdlib>
#include <ostream>
#include <vector>

#include "gfx/rasterizer/draw_line.h"

namespace gfx::rasterizer {
// GoogleTest prints pixels as (x, y).
inline void PrintTo(Pixel p, std::ostream* os) { *os << "(" << p.x << ", " << p.y << ")"; }
}  // namespace gfx::rasterizer

namespace gfx::rasterizer::test {

inline std::vector<Pixel> line_pixels(int x0, int y0, int x1, int y1) {
  std::vector<Pixel> out;
  draw_line(x0, y0, x1, y1, [&](int x, int y) { out.push_back(Pixel{x, y}); });
  return out;
}

inline bool pixel_less(Pixel a, Pixel b) { return a.x != b.x ? a.x < b.x : a.y < b.y; }

inline std::vector<Pixel> sorted(std::vector<Pixel> v) {
  std::sort(v.begin(), v.end(), pixel_less);
  return v;
}

// ceil(a / b) for b > 0, any sign of a.
inline long long ceil_div(long long a, long long b) { return a >= 0 ? (a + b - 1) / b : -((-a) / b); }

// Reference: for each major coordinate m, the ideal minor value is
// n0 + (m - m0) * dn / dm; the pixel is ceil(ideal - 1/2), i.e. the nearest
// integer with an exact half going to the smaller one. Sorted.
inline std::vector<Pixel> reference_pixels(int x0, int y0, int x1, int y1) {
  const bool x_major = std::abs(x1 - x0) >= std::abs(y1 - y0);
  const long long m0 = x_major ? x0 : y0, m1 = x_major ? x1 : y1;
  const long long n0 = x_major ? y0 : x0, n1 = x_major ? y1 : x1;
  std::vector<Pixel> out;
  if (m0 == m1) {
    out.push_back(Pixel{x0, y0});
    return out;
  }
  long long dm = m1 - m0, dn = n1 - n0;
  if (dm < 0) dm = -dm, dn = -dn;  // so walking m from min to max uses dm > 0
  const long long mlo = std::min(m0, m1);
  const long long nlo = m0 < m1 ? n0 : n1;
  for (long long m = mlo; m <= mlo + dm; ++m) {
    // ideal = nlo + (m - mlo) * dn / dm = num / dm
    const long long num = nlo * dm + (m - mlo) * dn;
    const long long n = ceil_div(2 * num - dm, 2 * dm);
    out.push_back(x_major ? Pixel{static_cast<int>(m), static_cast<int>(n)}
                          : Pixel{static_cast<int>(n), static_cast<int>(m)});
  }
  return sorted(out);
}

}  // namespace gfx::rasterizer::test
