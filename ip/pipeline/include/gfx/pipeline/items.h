// SPDX-License-Identifier: Apache-2.0
// The items that travel between pipeline stages (the thesis's wires: colour +
// x, y, z, w between the matrix units; two endpoints after the clipper;
// integer endpoints into the rasterizer).
#pragma once

#include <cstdint>

#include "gfx/numeric/vec4.h"

namespace gfx::pipeline {

// A host vertex as written to the vertex port: float32 x, y, z, w.
struct HostVertex {
  float x = 0, y = 0, z = 0, w = 1;
  std::uint32_t color = 0;  // RGB 6:6:6
};

template <class T>
struct Vertex {
  numeric::Vec4<T> v;
  std::uint32_t color = 0;
};

template <class T>
struct Line {
  numeric::Vec4<T> p0, p1;
  std::uint32_t color = 0;
};

struct ScreenLine {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  std::uint32_t color = 0;
};

}  // namespace gfx::pipeline
