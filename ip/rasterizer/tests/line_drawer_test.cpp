// SPDX-License-Identifier: Apache-2.0
// Bresenham unit tests: the thesis's first-octant walk with its decision
// variable, each octant, horizontal/vertical/diagonal/single-pixel lines,
// the tie rule, and the LineDrawer stepping interface.
#include <gtest/gtest.h>

#include <vector>

#include "gfx/rasterizer/draw_line.h"
#include "gfx/rasterizer/line_drawer.h"
#include "line_reference.h"

namespace {

using gfx::rasterizer::draw_line;
using gfx::rasterizer::LineDrawer;
using gfx::rasterizer::Pixel;
using gfx::rasterizer::test::line_pixels;
using gfx::rasterizer::test::sorted;
using P = std::vector<Pixel>;

// Thesis 3.3.1, first octant (0 <= slope <= 1), (5, 8) to (9, 11):
// dX = 4, dY = 3, E = -dX = -4, dE- = 2 dY = 6, dE+ = 2 (dY - dX) = -2.
//   X=5: E=-4 <= 0 stay, E=2   -> (5, 8)
//   X=6: E= 2 >  0 step, E=0   -> (6, 9)
//   X=7: E= 0 <= 0 stay, E=6   -> (7, 9)   tie: ideal y = 9.5, smaller y wins
//   X=8: E= 6 >  0 step, E=4   -> (8, 10)
//   X=9: E= 4 >  0 step, E=2   -> (9, 11)
TEST(LineDrawer, ThesisFirstOctantWalkAndDecisionVariable) {
  LineDrawer d;
  d.start(5, 8, 9, 11);
  EXPECT_EQ(d.pixel_count(), 5);
  const P want = {{5, 8}, {6, 9}, {7, 9}, {8, 10}, {9, 11}};
  const std::vector<int> e_after = {2, 0, 6, 4, 2};
  for (std::size_t i = 0; i < want.size(); ++i) {
    ASSERT_FALSE(d.done());
    EXPECT_EQ(d.pixel(), want[i]) << i;
    EXPECT_EQ(d.decision_variable(), e_after[i]) << i;
    d.step();
  }
  EXPECT_TRUE(d.done());
}

TEST(LineDrawer, SinglePixel) {
  EXPECT_EQ(line_pixels(7, 3, 7, 3), (P{{7, 3}}));
  EXPECT_EQ(line_pixels(0, 0, 0, 0), (P{{0, 0}}));
}

TEST(LineDrawer, HorizontalBothDirections) {
  const P want = {{2, 5}, {3, 5}, {4, 5}, {5, 5}};
  EXPECT_EQ(line_pixels(2, 5, 5, 5), want);
  EXPECT_EQ(sorted(line_pixels(5, 5, 2, 5)), want);
}

TEST(LineDrawer, VerticalBothDirections) {
  const P want = {{4, 1}, {4, 2}, {4, 3}};
  EXPECT_EQ(line_pixels(4, 1, 4, 3), want);
  EXPECT_EQ(sorted(line_pixels(4, 3, 4, 1)), want);
}

TEST(LineDrawer, DiagonalsAllFourDirections) {
  EXPECT_EQ(sorted(line_pixels(0, 0, 3, 3)), (P{{0, 0}, {1, 1}, {2, 2}, {3, 3}}));
  EXPECT_EQ(sorted(line_pixels(3, 3, 0, 0)), (P{{0, 0}, {1, 1}, {2, 2}, {3, 3}}));
  EXPECT_EQ(sorted(line_pixels(0, 3, 3, 0)), (P{{0, 3}, {1, 2}, {2, 1}, {3, 0}}));
  EXPECT_EQ(sorted(line_pixels(3, 0, 0, 3)), (P{{0, 3}, {1, 2}, {2, 1}, {3, 0}}));
}

// An odd major length has no ties, so the eight octants are exact mirror
// images of the first: (dx, dy) = (7, 3) from (100, 100) hand-checked, the
// others by reflecting it.
TEST(LineDrawer, EachOctantIsTheMirrorOfTheFirst) {
  // ideal y = 100 + 3k/7: 0, .43, .86, 1.29, 1.71, 2.14, 2.57, 3 -> 0 0 1 1 2 2 3 3
  const P first = {{100, 100}, {101, 100}, {102, 101}, {103, 101},
                   {104, 102}, {105, 102}, {106, 103}, {107, 103}};
  ASSERT_EQ(line_pixels(100, 100, 107, 103), first);
  struct Octant { int sx, sy; bool swap; };
  const Octant octants[] = {{1, 1, false},  {1, 1, true},   {-1, 1, true},  {-1, 1, false},
                            {-1, -1, false}, {-1, -1, true}, {1, -1, true},  {1, -1, false}};
  for (const Octant& o : octants) {
    auto map = [&](Pixel p) {
      int u = p.x - 100, v = p.y - 100;
      if (o.swap) std::swap(u, v);
      return Pixel{100 + o.sx * u, 100 + o.sy * v};
    };
    P want;
    for (Pixel p : first) want.push_back(map(p));
    const Pixel end = map(Pixel{107, 103});
    const P got = line_pixels(100, 100, end.x, end.y);
    EXPECT_EQ(sorted(got), sorted(want)) << "to " << end.x << "," << end.y;
    EXPECT_EQ(got.size(), 8u);
  }
}

// Tie rule: midway between two pixels, the smaller minor coordinate wins,
// whichever endpoint comes first.
TEST(LineDrawer, TieRuleSmallerMinorCoordinateWins) {
  // x-major, ideal y = x / 2: ties at x = 1 (0.5 -> 0) and x = 3 (1.5 -> 1).
  const P down = {{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}};
  EXPECT_EQ(sorted(line_pixels(0, 0, 4, 2)), down);
  EXPECT_EQ(sorted(line_pixels(4, 2, 0, 0)), down);
  // x-major, ideal y = -x / 2: -0.5 -> -1, -1.5 -> -2 (upwards on screen).
  const P up = {{0, 0}, {1, -1}, {2, -1}, {3, -2}, {4, -2}};
  EXPECT_EQ(sorted(line_pixels(0, 0, 4, -2)), sorted(up));
  EXPECT_EQ(sorted(line_pixels(4, -2, 0, 0)), sorted(up));
  // y-major, ideal x = y / 2: 0.5 -> 0, 1.5 -> 1 (the left pixel).
  const P right = {{0, 0}, {0, 1}, {1, 2}, {1, 3}, {2, 4}};
  EXPECT_EQ(sorted(line_pixels(0, 0, 2, 4)), right);
  EXPECT_EQ(sorted(line_pixels(2, 4, 0, 0)), right);
  // y-major, ideal x = -y / 2: -0.5 -> -1, -1.5 -> -2.
  const P left = {{0, 0}, {-1, 1}, {-1, 2}, {-2, 3}, {-2, 4}};
  EXPECT_EQ(sorted(line_pixels(0, 0, -2, 4)), sorted(left));
  EXPECT_EQ(sorted(line_pixels(-2, 4, 0, 0)), sorted(left));
}

TEST(LineDrawer, DefaultIsDoneAndStepPastEndStaysDone) {
  LineDrawer d;
  EXPECT_TRUE(d.done());
  EXPECT_EQ(d.pixel_count(), 0);
  d.start(0, 0, 1, 0);
  EXPECT_FALSE(d.done());
  d.step();
  EXPECT_FALSE(d.done());
  EXPECT_EQ(d.pixel(), (Pixel{1, 0}));
  d.step();
  EXPECT_TRUE(d.done());
  d.step();
  EXPECT_TRUE(d.done());
  d.start(9, 9, 9, 9);  // reusable
  EXPECT_FALSE(d.done());
  EXPECT_EQ(d.pixel(), (Pixel{9, 9}));
  EXPECT_EQ(d.pixel_count(), 1);
}

TEST(LineDrawer, DrawLineReturnsThePixelCount) {
  int calls = 0;
  EXPECT_EQ(draw_line(0, 0, 319, 239, [&](int, int) { ++calls; }), 320u);
  EXPECT_EQ(calls, 320);
  EXPECT_EQ(draw_line(10, 200, 12, 0, [](int, int) {}), 201u);
}

}  // namespace
