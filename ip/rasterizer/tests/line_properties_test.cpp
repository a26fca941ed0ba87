// SPDX-License-Identifier: Apache-2.0
// Seeded property tests of the rasterizer invariants over many random lines
// within 512 x 256 (the 9-bit x / 8-bit y port range): pixel count, both
// endpoints, 8-connectivity, order independence, half-pixel distance with
// the tie rule, and equality with an independent reference pixel set.
#include <gtest/gtest.h>

#include <cstdlib>
#include <random>
#include <vector>

#include "gfx/rasterizer/line_drawer.h"
#include "line_reference.h"

namespace {

using gfx::rasterizer::LineDrawer;
using gfx::rasterizer::Pixel;
using gfx::rasterizer::test::line_pixels;
using gfx::rasterizer::test::reference_pixels;
using gfx::rasterizer::test::sorted;

struct Line { int x0, y0, x1, y1; };

// Long lines anywhere in the ports' range, and short ones (ties are common).
std::vector<Line> random_lines(unsigned seed, int n) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> ux(0, 511), uy(0, 255), ud(-6, 6);
  std::vector<Line> out;
  for (int i = 0; i < n; ++i) {
    Line l{ux(rng), uy(rng), ux(rng), uy(rng)};
    if (i % 2) {  // short line near the first endpoint, clamped to the range
      l.x1 = std::clamp(l.x0 + ud(rng), 0, 511);
      l.y1 = std::clamp(l.y0 + ud(rng), 0, 255);
    }
    out.push_back(l);
  }
  return out;
}

class LineProperties : public ::testing::Test {
 protected:
  const std::vector<Line> lines = random_lines(0x5EED0001u, 6000);
};

TEST_F(LineProperties, CountIsMaxDeltaPlusOneAndBothEndpointsDrawn) {
  for (const Line& l : lines) {
    const auto px = line_pixels(l.x0, l.y0, l.x1, l.y1);
    const int want = std::max(std::abs(l.x1 - l.x0), std::abs(l.y1 - l.y0)) + 1;
    ASSERT_EQ(static_cast<int>(px.size()), want);
    LineDrawer d;
    d.start(l.x0, l.y0, l.x1, l.y1);
    ASSERT_EQ(d.pixel_count(), want);
    const Pixel a{l.x0, l.y0}, b{l.x1, l.y1};
    ASSERT_TRUE((px.front() == a && px.back() == b) || (px.front() == b && px.back() == a))
        << l.x0 << "," << l.y0 << " -> " << l.x1 << "," << l.y1;
  }
}

TEST_F(LineProperties, EightConnectedOneStepAlongTheMajorAxis) {
  for (const Line& l : lines) {
    const auto px = line_pixels(l.x0, l.y0, l.x1, l.y1);
    const bool x_major = std::abs(l.x1 - l.x0) >= std::abs(l.y1 - l.y0);
    for (std::size_t i = 1; i < px.size(); ++i) {
      const int ddx = std::abs(px[i].x - px[i - 1].x), ddy = std::abs(px[i].y - px[i - 1].y);
      ASSERT_LE(std::max(ddx, ddy), 1) << "gap in line " << l.x0 << "," << l.y0;
      ASSERT_EQ(x_major ? ddx : ddy, 1) << "major axis must advance every pixel";
    }
  }
}

TEST_F(LineProperties, SamePixelSetWhicheverEndpointComesFirst) {
  for (const Line& l : lines) {
    ASSERT_EQ(sorted(line_pixels(l.x0, l.y0, l.x1, l.y1)),
              sorted(line_pixels(l.x1, l.y1, l.x0, l.y0)))
        << l.x0 << "," << l.y0 << " -> " << l.x1 << "," << l.y1;
  }
}

// Along the minor axis each pixel is within half a pixel of the ideal line;
// exactly half only at a tie, and then on the smaller-coordinate side.
// In integers: err2 = 2 (n dM - ideal numerator), -dM <= err2 < dM.
TEST_F(LineProperties, WithinHalfAPixelWithTheTieRule) {
  long long ties = 0;
  for (const Line& l : lines) {
    const bool x_major = std::abs(l.x1 - l.x0) >= std::abs(l.y1 - l.y0);
    const long long m0 = x_major ? l.x0 : l.y0, m1 = x_major ? l.x1 : l.y1;
    const long long n0 = x_major ? l.y0 : l.x0, n1 = x_major ? l.y1 : l.x1;
    if (m0 == m1) continue;  // single pixel: covered by the endpoint test
    long long dm = m1 - m0, dn = n1 - n0;
    const long long sign = dm < 0 ? -1 : 1;
    for (Pixel p : line_pixels(l.x0, l.y0, l.x1, l.y1)) {
      const long long m = x_major ? p.x : p.y, n = x_major ? p.y : p.x;
      // ideal n = n0 + (m - m0) dn / dm; scaled by |dm|:
      const long long ideal_num = sign * (n0 * dm + (m - m0) * dn);
      const long long err2 = 2 * (n * sign * dm - ideal_num);
      const long long adm = sign * dm;
      ASSERT_GE(err2, -adm) << "more than half a pixel off";
      ASSERT_LT(err2, adm) << "more than half a pixel off, or a tie decided upwards";
      if (err2 == -adm) ++ties;
    }
  }
  EXPECT_GT(ties, 100) << "the sample must exercise the tie rule";
}

TEST_F(LineProperties, MatchesTheIndependentReference) {
  for (const Line& l : lines) {
    ASSERT_EQ(sorted(line_pixels(l.x0, l.y0, l.x1, l.y1)),
              reference_pixels(l.x0, l.y0, l.x1, l.y1))
        << l.x0 << "," << l.y0 << " -> " << l.x1 << "," << l.y1;
  }
}

// Every line of the small window [-8, 8]^2 between any two endpoints: all
// octants, all slopes and all tie positions at short lengths.
TEST(LinePropertiesExhaustive, AllShortLinesMatchTheReference) {
  for (int x0 = -4; x0 <= 4; ++x0)
    for (int y0 = -4; y0 <= 4; ++y0)
      for (int x1 = -8; x1 <= 8; ++x1)
        for (int y1 = -8; y1 <= 8; ++y1)
          ASSERT_EQ(sorted(line_pixels(x0, y0, x1, y1)), reference_pixels(x0, y0, x1, y1))
              << x0 << "," << y0 << " -> " << x1 << "," << y1;
}

}  // namespace
