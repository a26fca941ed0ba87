// SPDX-License-Identifier: Apache-2.0
// Outcodes: every bit of every volume, points exactly on each plane (inside),
// and the thesis's code generator example (Fig. 4.7).
#include "gfx/clipper/outcode.h"

#include <limits>
#include <random>
#include <vector>

#include "test_support.h"

namespace gfx::clipper::test {
namespace {

template <class T>
class OutcodeTest : public ::testing::Test {
 protected:
  std::uint8_t code(const Vec4<T>& p, const ClipVolume<T>& vol) {
    FloatFlags f;
    const std::uint8_t c = outcode(p, vol, f);
    EXPECT_FALSE(f.any()) << "finite compares raise no flag";
    return c;
  }
};
TYPED_TEST_SUITE(OutcodeTest, Formats, FormatNames);

TYPED_TEST(OutcodeTest, BitValuesFollowTheThesisTables) {
  EXPECT_EQ(kAbove, 0x01);
  EXPECT_EQ(kBelow, 0x02);
  EXPECT_EQ(kRight, 0x04);
  EXPECT_EQ(kLeft, 0x08);
  EXPECT_EQ(kBehind, 0x10);
  EXPECT_EQ(kFront, 0x20);
  for (int p = 0; p < kPlaneCount; ++p) EXPECT_EQ(plane_bit(static_cast<Plane>(p)), 1u << p);
}

TYPED_TEST(OutcodeTest, ParallelEachBitAndOnPlane) {
  using T = TypeParam;
  const auto vol = parallel_volume<T>();
  EXPECT_EQ(this->code(vec<T>(0, 0, -0.5), vol), 0);
  EXPECT_EQ(this->code(vec<T>(0, 1.25, -0.5), vol), kAbove);
  EXPECT_EQ(this->code(vec<T>(0, -1.25, -0.5), vol), kBelow);
  EXPECT_EQ(this->code(vec<T>(1.25, 0, -0.5), vol), kRight);
  EXPECT_EQ(this->code(vec<T>(-1.25, 0, -0.5), vol), kLeft);
  EXPECT_EQ(this->code(vec<T>(0, 0, -1.25), vol), kBehind);
  EXPECT_EQ(this->code(vec<T>(0, 0, 0.25), vol), kFront);
  // Exactly on each plane, and on the corners: inside.
  EXPECT_EQ(this->code(vec<T>(0, 1, -0.5), vol), 0);
  EXPECT_EQ(this->code(vec<T>(0, -1, -0.5), vol), 0);
  EXPECT_EQ(this->code(vec<T>(1, 0, -0.5), vol), 0);
  EXPECT_EQ(this->code(vec<T>(-1, 0, -0.5), vol), 0);
  EXPECT_EQ(this->code(vec<T>(0, 0, -1), vol), 0);
  EXPECT_EQ(this->code(vec<T>(0, 0, 0), vol), 0);
  EXPECT_EQ(this->code(vec<T>(0, 0, -0.0), vol), 0);
  EXPECT_EQ(this->code(vec<T>(1, -1, -1), vol), 0);
  EXPECT_EQ(this->code(vec<T>(-1, 1, 0), vol), 0);
  // Several bits at once; w is ignored.
  EXPECT_EQ(this->code(vec<T>(2, 2, 2, -7), vol), kAbove | kRight | kFront);
  EXPECT_EQ(this->code(vec<T>(-2, -2, -2, 0), vol), kBelow | kLeft | kBehind);
}

TYPED_TEST(OutcodeTest, PerspectiveEachBitAndOnPlane) {
  using T = TypeParam;
  const auto vol = perspective_volume<T>(v<T>(-0.125));
  EXPECT_EQ(this->code(vec<T>(0, 0, -0.5), vol), 0);
  EXPECT_EQ(this->code(vec<T>(0, 0.75, -0.5), vol), kAbove);   // y > -z
  EXPECT_EQ(this->code(vec<T>(0, -0.75, -0.5), vol), kBelow);  // y < z
  EXPECT_EQ(this->code(vec<T>(0.75, 0, -0.5), vol), kRight);   // x > -z
  EXPECT_EQ(this->code(vec<T>(-0.75, 0, -0.5), vol), kLeft);   // x < z
  EXPECT_EQ(this->code(vec<T>(0, 0, -1.5), vol), kBehind);     // z < -1
  EXPECT_EQ(this->code(vec<T>(0, 0, -0.0625), vol), kFront);   // z > z_min
  // Exactly on each plane: inside.
  EXPECT_EQ(this->code(vec<T>(0, 0.5, -0.5), vol), 0);
  EXPECT_EQ(this->code(vec<T>(0, -0.5, -0.5), vol), 0);
  EXPECT_EQ(this->code(vec<T>(0.5, 0, -0.5), vol), 0);
  EXPECT_EQ(this->code(vec<T>(-0.5, 0, -0.5), vol), 0);
  EXPECT_EQ(this->code(vec<T>(0, 0, -1), vol), 0);
  EXPECT_EQ(this->code(vec<T>(0, 0, -0.125), vol), 0);
  EXPECT_EQ(this->code(vec<T>(1, -1, -1), vol), 0);
  EXPECT_EQ(this->code(vec<T>(0.125, 0.125, -0.125), vol), 0);
  // Behind the eye (z > 0) a point is on the wrong side of both side planes
  // of a pair, and in front of the near plane.
  EXPECT_EQ(this->code(vec<T>(0, 0, 0.5), vol), kAbove | kBelow | kRight | kLeft | kFront);
  // The apex with z_min = 0 is the volume's only point at z = 0.
  const auto apex = perspective_volume<T>(v<T>(0));
  EXPECT_EQ(this->code(vec<T>(0, 0, 0), apex), 0);
  EXPECT_EQ(this->code(vec<T>(0, 0.25, 0), apex), kAbove);
  EXPECT_EQ(this->code(vec<T>(-0.25, 0, 0), apex), kLeft);
}

TYPED_TEST(OutcodeTest, HomogeneousEachBitAndOnPlane) {
  using T = TypeParam;
  const auto vol = homogeneous_volume<T>();
  EXPECT_EQ(this->code(vec<T>(0, 0, 0, 2), vol), 0);
  EXPECT_EQ(this->code(vec<T>(0, 2.5, 0, 2), vol), kAbove);    // y > w
  EXPECT_EQ(this->code(vec<T>(0, -2.5, 0, 2), vol), kBelow);   // y < -w
  EXPECT_EQ(this->code(vec<T>(2.5, 0, 0, 2), vol), kRight);    // x > w
  EXPECT_EQ(this->code(vec<T>(-2.5, 0, 0, 2), vol), kLeft);    // x < -w
  EXPECT_EQ(this->code(vec<T>(0, 0, 2.5, 2), vol), kBehind);   // z > w: beyond far
  EXPECT_EQ(this->code(vec<T>(0, 0, -2.5, 2), vol), kFront);   // z < -w: nearer than near
  // Exactly on each plane: inside.
  EXPECT_EQ(this->code(vec<T>(0, 2, 0, 2), vol), 0);
  EXPECT_EQ(this->code(vec<T>(0, -2, 0, 2), vol), 0);
  EXPECT_EQ(this->code(vec<T>(2, 0, 0, 2), vol), 0);
  EXPECT_EQ(this->code(vec<T>(-2, 0, 0, 2), vol), 0);
  EXPECT_EQ(this->code(vec<T>(0, 0, 2, 2), vol), 0);
  EXPECT_EQ(this->code(vec<T>(0, 0, -2, 2), vol), 0);
  EXPECT_EQ(this->code(vec<T>(2, -2, 2, 2), vol), 0);
  EXPECT_EQ(this->code(vec<T>(0, 0, 0, 0), vol), 0);
  // w < 0: no point but the origin is inside; each coordinate is outside on
  // at least one side.
  EXPECT_EQ(this->code(vec<T>(0, 0, 0, -1), vol), kAbove | kBelow | kRight | kLeft | kBehind | kFront);
}

// Thesis Fig. 4.7: "outcode[5:0] = 000001, the value of x_in is below x_min".
// The RTL numbers its bits from "left" upwards (as the 2D text: bit 1 for
// left); the tables' "Fourth Bit: Left of Clipping Volume" is our bit 3, so
// the same vertex has our outcode 0b001000.
TYPED_TEST(OutcodeTest, ThesisFigure47XBelowXMin) {
  using T = TypeParam;
  EXPECT_EQ(this->code(vec<T>(-1.5, 0, -0.5), parallel_volume<T>()), 0b001000);
  EXPECT_EQ(this->code(vec<T>(-1.5, 0, -0.5), parallel_volume<T>()), kLeft);
}

TYPED_TEST(OutcodeTest, NanSetsNoBitButRaisesInvalid) {
  using T = TypeParam;
  FloatFlags f;
  const T nan = v<T>(std::nan(""));
  EXPECT_EQ(outcode(Vec4<T>{nan, v<T>(0), v<T>(-0.5), v<T>(1)}, parallel_volume<T>(), f), 0);
  EXPECT_EQ(f.invalid, 2u);  // x > 1 and x < -1
  FloatFlags g;
  const T inf = v<T>(INFINITY);
  EXPECT_EQ(outcode(Vec4<T>{inf, v<T>(0), v<T>(-0.5), v<T>(1)}, parallel_volume<T>(), g), kRight);
  EXPECT_FALSE(g.any());
}

TYPED_TEST(OutcodeTest, VolumeValidity) {
  using T = TypeParam;
  EXPECT_TRUE(is_valid(parallel_volume<T>()));
  EXPECT_TRUE(is_valid(homogeneous_volume<T>()));
  EXPECT_TRUE(is_valid(perspective_volume<T>(v<T>(-0.125))));
  EXPECT_TRUE(is_valid(perspective_volume<T>(v<T>(0))));
  EXPECT_FALSE(is_valid(perspective_volume<T>(v<T>(-1))));
  EXPECT_FALSE(is_valid(perspective_volume<T>(v<T>(0.25))));
  EXPECT_FALSE(is_valid(perspective_volume<T>(v<T>(std::nan("")))));
}

// The batch form against outcode() vertex by vertex, in every volume, on
// random points near and across the planes, on the planes, signed zeros and
// non-finite coordinates.
TYPED_TEST(OutcodeTest, BatchFormMatchesOutcode) {
  using T = TypeParam;
  using N = NumberFormat<T>;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-2.5, 1.0);
  const double specials[] = {0.0, -0.0, 1.0, -1.0, -0.125, 0.125, std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()};
  std::vector<T> c[4];
  FloatFlags ignored;
  for (int i = 0; i < 3000; ++i)
    for (auto& col : c) {
      const double d = (rng() % 5 == 0) ? specials[rng() % (i < 2900 ? 6 : 9)] : u(rng);
      col.push_back(N::from_double(d, ignored));
    }
  for (const ClipVolume<T>& vol : {parallel_volume<T>(), perspective_volume<T>(v<T>(-0.125)), homogeneous_volume<T>()}) {
    std::vector<std::uint8_t> got(c[0].size());
    outcodes(c[0].data(), c[1].data(), c[2].data(), c[3].data(), got.size(), vol, got.data());
    for (std::size_t i = 0; i < got.size(); ++i) {
      const Vec4<T> p{c[0][i], c[1][i], c[2][i], c[3][i]};
      if (!(N::is_finite(p.x) && N::is_finite(p.y) && N::is_finite(p.z) && N::is_finite(p.w))) {
        EXPECT_EQ(got[i], kNonFiniteCode) << i;
        continue;
      }
      FloatFlags f;
      ASSERT_EQ(got[i], outcode(p, vol, f)) << "vertex " << i << " volume " << static_cast<int>(vol.kind);
      EXPECT_FALSE(f.any());
    }
  }
}

// Every length and start of a short run (the four-at-a-time float32 path and
// its scalar tail, from any alignment) against outcode() vertex by vertex.
TYPED_TEST(OutcodeTest, BatchFormOnEveryShortRun) {
  using T = TypeParam;
  using N = NumberFormat<T>;
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-2.5, 1.0);
  const double specials[] = {1.0, -1.0, -0.125, std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::quiet_NaN()};
  std::vector<T> c[4];
  FloatFlags ignored;
  for (int i = 0; i < 24; ++i)
    for (auto& col : c) col.push_back(N::from_double(rng() % 6 == 0 ? specials[rng() % 5] : u(rng), ignored));
  for (const ClipVolume<T>& vol : {parallel_volume<T>(), perspective_volume<T>(v<T>(-0.125)), homogeneous_volume<T>()})
    for (std::size_t first = 0; first < 5; ++first)
      for (std::size_t n = 0; first + n <= c[0].size(); ++n) {
        std::vector<std::uint8_t> got(n + 1, 0x5A);
        outcodes(c[0].data() + first, c[1].data() + first, c[2].data() + first, c[3].data() + first, n, vol,
                 got.data());
        ASSERT_EQ(got[n], 0x5A) << "wrote past the run";
        for (std::size_t i = 0; i < n; ++i) {
          const Vec4<T> p{c[0][first + i], c[1][first + i], c[2][first + i], c[3][first + i]};
          FloatFlags f;
          const bool finite = N::is_finite(p.x) && N::is_finite(p.y) && N::is_finite(p.z) && N::is_finite(p.w);
          ASSERT_EQ(got[i], finite ? outcode(p, vol, f) : kNonFiniteCode) << first << " + " << i << " of " << n;
        }
      }
}

}  // namespace
}  // namespace gfx::clipper::test
