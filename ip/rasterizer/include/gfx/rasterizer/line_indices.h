// SPDX-License-Identifier: Apache-2.0
// draw_line_indices: draw_line's pixels as frame buffer addresses, for the
// rasterizer stage, which writes each line's pixels to the ZBT as one burst.
//
// The walk is LineDrawer's (line_drawer.h: canonical order, decision
// variable, tie rule) on the address first + y * stride + x instead of
// (x, y), in std::uint32_t as the stage's address arithmetic is: a major
// step adds +-1 (x-major) or +-stride (y-major), a minor step stride or 1.
// Unsigned arithmetic wraps, so stepping gives the address computed from
// (x, y) for every pixel, whatever the coordinates.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <utility>

namespace gfx::rasterizer {

// draw_line's pixel count, max(|dx|, |dy|) + 1.
inline int line_pixel_count(int x0, int y0, int x1, int y1) {
  return std::max(std::abs(x1 - x0), std::abs(y1 - y0)) + 1;
}

// Plots plot(first + y * stride + x) for each pixel draw_line gives, in its
// order; returns the pixel count.
template <class Plot>
int draw_line_indices(int x0, int y0, int x1, int y1, std::uint32_t first, std::uint32_t stride, Plot&& plot) {
  const int dx = x1 - x0, dy = y1 - y0;
  const bool x_major = std::abs(dx) >= std::abs(dy);
  int d_minor = x_major ? dy : dx;
  int d_major = x_major ? dx : dy;
  if (d_minor < 0 || (d_minor == 0 && d_major < 0)) {  // canonical order (LineDrawer::start)
    std::swap(x0, x1);
    std::swap(y0, y1);
    d_minor = -d_minor;
    d_major = -d_major;
  }
  const int dm = std::abs(d_major);
  const std::uint32_t major_delta = x_major ? (d_major < 0 ? ~std::uint32_t{0} : 1u) : (d_major < 0 ? 0u - stride : stride);
  const std::uint32_t minor_delta = x_major ? stride : 1u;
  const int de_minus = 2 * d_minor, de_plus = 2 * (d_minor - dm);
  int e = -dm + de_minus;  // after the first pixel's decision (always stay)
  std::uint32_t i = first + static_cast<std::uint32_t>(y0) * stride + static_cast<std::uint32_t>(x0);
  plot(i);
  for (int k = 0; k < dm; ++k) {  // LineDrawer::step, without branches
    const bool minor_step = e > 0;
    e += minor_step ? de_plus : de_minus;
    i += major_delta + (minor_step ? minor_delta : 0u);
    plot(i);
  }
  return dm + 1;
}

}  // namespace gfx::rasterizer
