// SPDX-License-Identifier: Apache-2.0
// draw_line: a whole Bresenham line at once, calling plot(x, y) per pixel in
// drawing order (see line_drawer.h for the pixel set and the tie rule).
#pragma once

#include <cstddef>

#include "gfx/rasterizer/line_drawer.h"

namespace gfx::rasterizer {

// Returns the number of pixels plotted: max(|dx|, |dy|) + 1.
template <class Plot>
std::size_t draw_line(int x0, int y0, int x1, int y1, Plot&& plot) {
  LineDrawer d;
  d.start(x0, y0, x1, y1);
  std::size_t n = 0;
  for (; !d.done(); d.step(), ++n) {
    const Pixel p = d.pixel();
    plot(p.x, p.y);
  }
  return n;
}

}  // namespace gfx::rasterizer
