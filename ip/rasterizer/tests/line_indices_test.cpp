// SPDX-License-Identifier: Apache-2.0
// draw_line_indices against draw_line: the addresses first + y * stride + x
// of the same pixels in the same order, and the same count, for every line
// between two points of a 9 x 9 grid (all octants, every tie of short lines),
// for seeded random lines in the 512 x 256 port range, and for lines outside
// the screen, where the unsigned address wraps as the rasterizer's does.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "gfx/rasterizer/line_indices.h"
#include "line_reference.h"

namespace {

using gfx::rasterizer::draw_line_indices;
using gfx::rasterizer::line_pixel_count;
using gfx::rasterizer::Pixel;
using gfx::rasterizer::test::line_pixels;

void expect_indices_of_draw_line(int x0, int y0, int x1, int y1, std::uint32_t first, std::uint32_t stride) {
  std::vector<std::uint32_t> want;
  for (const Pixel p : line_pixels(x0, y0, x1, y1))
    want.push_back(first + static_cast<std::uint32_t>(p.y) * stride + static_cast<std::uint32_t>(p.x));
  std::vector<std::uint32_t> got;
  const int n = draw_line_indices(x0, y0, x1, y1, first, stride, [&](std::uint32_t i) { got.push_back(i); });
  ASSERT_EQ(n, static_cast<int>(want.size())) << x0 << "," << y0 << " -> " << x1 << "," << y1;
  ASSERT_EQ(line_pixel_count(x0, y0, x1, y1), n);
  ASSERT_EQ(got, want) << x0 << "," << y0 << " -> " << x1 << "," << y1;
}

TEST(LineIndices, EveryLineOfANineByNineGrid) {
  for (int a = 0; a < 81; ++a)
    for (int b = 0; b < 81; ++b)
      expect_indices_of_draw_line(100 + a % 9, 50 + a / 9, 100 + b % 9, 50 + b / 9, 76800, 320);
}

TEST(LineIndices, SeededLongLinesInThePortRange) {
  std::mt19937 rng(0x1D1CE5u);
  std::uniform_int_distribution<int> ux(0, 511), uy(0, 255);
  for (int i = 0; i < 4000; ++i) expect_indices_of_draw_line(ux(rng), uy(rng), ux(rng), uy(rng), 0, 512);
}

TEST(LineIndices, LinesOffTheScreenWrapLikeTheAddress) {
  std::mt19937 rng(0x0FF5C2u);
  std::uniform_int_distribution<int> u(-3000, 3000);
  for (int i = 0; i < 1000; ++i) expect_indices_of_draw_line(u(rng), u(rng), u(rng), u(rng), 153600, 320);
}

}  // namespace
