// SPDX-License-Identifier: Apache-2.0
// draw_line_interior against draw_line: the same pixels but the two
// endpoints, in the same order, and the same count, for every line between
// two points of a 9 x 9 grid (all octants, every tie of short lines) and for
// seeded random long lines in the 512 x 256 port range.
#include <gtest/gtest.h>

#include <cstddef>
#include <random>
#include <vector>

#include "gfx/rasterizer/line_interior.h"
#include "line_reference.h"

namespace {

using gfx::rasterizer::draw_line_interior;
using gfx::rasterizer::Pixel;
using gfx::rasterizer::test::line_pixels;

constexpr std::ptrdiff_t kStride = 512;

void expect_interior_of_draw_line(int x0, int y0, int x1, int y1) {
  const std::vector<Pixel> all = line_pixels(x0, y0, x1, y1);
  std::vector<std::size_t> want;
  for (std::size_t k = 1; k + 1 < all.size(); ++k)
    want.push_back(static_cast<std::size_t>(all[k].y) * kStride + static_cast<std::size_t>(all[k].x));
  std::vector<std::size_t> got;
  const int n = draw_line_interior(x0, y0, x1, y1, kStride, [&](std::size_t i) { got.push_back(i); });
  ASSERT_EQ(n, static_cast<int>(all.size())) << x0 << "," << y0 << " -> " << x1 << "," << y1;
  ASSERT_EQ(got, want) << x0 << "," << y0 << " -> " << x1 << "," << y1;
}

TEST(LineInterior, EveryLineOfANineByNineGrid) {
  for (int a = 0; a < 81; ++a)
    for (int b = 0; b < 81; ++b) expect_interior_of_draw_line(100 + a % 9, 50 + a / 9, 100 + b % 9, 50 + b / 9);
}

TEST(LineInterior, SeededLongLinesInThePortRange) {
  std::mt19937 rng(0x1A7E510u);
  std::uniform_int_distribution<int> ux(0, 511), uy(0, 255);
  for (int i = 0; i < 4000; ++i) expect_interior_of_draw_line(ux(rng), uy(rng), ux(rng), uy(rng));
}

TEST(LineInterior, OneAndTwoPixelLinesHaveNoInterior) {
  int calls = 0;
  auto plot = [&](std::size_t) { ++calls; };
  EXPECT_EQ(draw_line_interior(5, 5, 5, 5, kStride, plot), 1);
  EXPECT_EQ(draw_line_interior(5, 5, 6, 6, kStride, plot), 2);
  EXPECT_EQ(draw_line_interior(5, 5, 4, 5, kStride, plot), 2);
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(draw_line_interior(0, 0, 0, 2, kStride, plot), 3);
  EXPECT_EQ(calls, 1);
}

}  // namespace
