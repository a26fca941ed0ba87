// SPDX-License-Identifier: Apache-2.0
// draw_line_interior: draw_line's pixels without its two endpoints, for a
// caller that plots each endpoint itself (once per vertex, where many lines
// share one: the reference level's per-object pass, whose lines all have one
// colour, so the order of the writes does not change the frame).
//
// The walk is LineDrawer's (line_drawer.h: canonical order, decision
// variable, tie rule), on the pixel index i = y * stride + x instead of
// (x, y): a major step adds +-1 (x-major) or +-stride (y-major), a minor step
// stride or 1. The interior is pixels 1 .. count - 2 of the walk, in its
// order; lines of one or two pixels have none.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <utility>

namespace gfx::rasterizer {

// Plots plot(i) for each interior pixel of the line from (x0, y0) to (x1, y1)
// and returns draw_line's pixel count, max(|dx|, |dy|) + 1. The indices are
// y * stride + x of the pixels draw_line would give.
template <class Plot>
int draw_line_interior(int x0, int y0, int x1, int y1, std::ptrdiff_t stride, Plot&& plot) {
  const int dx = x1 - x0, dy = y1 - y0;
  const bool x_major = std::abs(dx) >= std::abs(dy);
  int d_minor = x_major ? dy : dx;
  int d_major = x_major ? dx : dy;
  const int dm = std::abs(d_major);
  if (dm < 2) return dm + 1;
  if (d_minor < 0 || (d_minor == 0 && d_major < 0)) {  // canonical order (LineDrawer::start)
    std::swap(x0, x1);
    std::swap(y0, y1);
    d_minor = -d_minor;
    d_major = -d_major;
  }
  const std::ptrdiff_t major_delta = x_major ? (d_major < 0 ? -1 : 1) : (d_major < 0 ? -stride : stride);
  const std::ptrdiff_t minor_delta = x_major ? stride : 1;
  const int de_minus = 2 * d_minor, de_plus = 2 * (d_minor - dm);
  int e = -dm + de_minus;  // after the first pixel's decision (always stay)
  std::ptrdiff_t i = static_cast<std::ptrdiff_t>(y0) * stride + x0;
  for (int k = 1; k < dm; ++k) {  // LineDrawer::step, without branches
    const bool minor_step = e > 0;
    e += minor_step ? de_plus : de_minus;
    i += major_delta + (minor_step ? minor_delta : 0);
    plot(static_cast<std::size_t>(i));
  }
  return dm + 1;
}

}  // namespace gfx::rasterizer
