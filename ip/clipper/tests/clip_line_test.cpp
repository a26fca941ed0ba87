// SPDX-License-Identifier: Apache-2.0
// Cohen-Sutherland 3D clipping: the outcomes one by one on hand-made
// segments (the seeded property tests are in clip_line_property_test.cpp).
#include "gfx/clipper/clip_line.h"

#include "test_support.h"

namespace gfx::clipper::test {
namespace {

TEST(ClipStatusTest, ReasonNamesAreStable) {
  EXPECT_EQ(reason_name(ClipStatus::accepted), "accepted");
  EXPECT_EQ(reason_name(ClipStatus::clipped), "clipped");
  EXPECT_EQ(reason_name(ClipStatus::rejected_outside), "rejected_outside");
  EXPECT_EQ(reason_name(ClipStatus::rejected_non_finite), "rejected_non_finite");
  EXPECT_EQ(reason_name(ClipStatus::rejected_clipped_away), "rejected_clipped_away");
  EXPECT_EQ(reason_name(ClipStatus::rejected_overflow), "rejected_overflow");
  int drawn = 0;
  for (ClipStatus s : kAllClipStatuses) drawn += is_drawn(s) ? 1 : 0;
  EXPECT_EQ(drawn, 2);
}

template <class T>
class ClipLineTest : public ::testing::Test {};
TYPED_TEST_SUITE(ClipLineTest, Formats, FormatNames);

TYPED_TEST(ClipLineTest, TrivialAcceptReturnsTheInputsBitForBit) {
  using T = TypeParam;
  FloatFlags f;
  // -0 and an odd w survive untouched.
  const Vec4<T> a = vec<T>(-0.0, 1, -1, 7), b = vec<T>(0.3, -0.7, -0.0, -3);
  const auto r = clip_line(a, b, parallel_volume<T>(), f);
  EXPECT_EQ(r.status, ClipStatus::accepted);
  EXPECT_TRUE(same_bits(r.p0, a));
  EXPECT_TRUE(same_bits(r.p1, b));
  EXPECT_EQ(r.outcode0, 0);
  EXPECT_EQ(r.outcode1, 0);
  EXPECT_EQ(r.planes_clipped, 0);
  EXPECT_FALSE(f.any());
}

TYPED_TEST(ClipLineTest, TrivialRejectWhenOutcodesShareABit) {
  using T = TypeParam;
  FloatFlags f;
  const auto r = clip_line(vec<T>(-3, 2, -0.5), vec<T>(3, 1.5, -0.5), parallel_volume<T>(), f);
  EXPECT_EQ(r.status, ClipStatus::rejected_outside);
  EXPECT_EQ(r.outcode0, kAbove | kLeft);
  EXPECT_EQ(r.outcode1, kAbove | kRight);
  EXPECT_EQ(r.planes_clipped, 0);
}

// One endpoint outside one plane: clipped onto it, exactly (t = 1/2 on
// dyadic values), the inside endpoint returned bit for bit.
TYPED_TEST(ClipLineTest, OnePlaneEachVolume) {
  using T = TypeParam;
  struct Case {
    ClipVolume<T> vol;
    Vec4<T> out, in, expect;
  };
  const Case cases[] = {
      {parallel_volume<T>(), vec<T>(0.75, 2, -0.25), vec<T>(-0.25, 0, -0.75), vec<T>(0.25, 1, -0.5)},
      {perspective_volume<T>(v<T>(-0.125)), vec<T>(1, 0.125, -0.25), vec<T>(0, 0.125, -0.75), vec<T>(0.5, 0.125, -0.5)},
      {homogeneous_volume<T>(), vec<T>(0.375, 0.625, -2, 0.75), vec<T>(0.125, 0.375, 0, 1.25),
       vec<T>(0.25, 0.5, -1, 1)},
  };
  for (const Case& c : cases) {
    FloatFlags f;
    for (int order = 0; order < 2; ++order) {
      const auto r = order == 0 ? clip_line(c.out, c.in, c.vol, f) : clip_line(c.in, c.out, c.vol, f);
      ASSERT_EQ(r.status, ClipStatus::clipped);
      EXPECT_EQ(r.planes_clipped, 1);
      const Vec4<T>& moved = order == 0 ? r.p0 : r.p1;
      const Vec4<T>& kept = order == 0 ? r.p1 : r.p0;
      EXPECT_TRUE(same_bits(kept, c.in));
      EXPECT_EQ(d(moved.x), d(c.expect.x));
      EXPECT_EQ(d(moved.y), d(c.expect.y));
      EXPECT_EQ(d(moved.z), d(c.expect.z));
      EXPECT_EQ(d(moved.w), d(c.expect.w));
    }
    EXPECT_FALSE(f.any());
  }
}

TYPED_TEST(ClipLineTest, ThroughTheVolumeBothEndsClipped) {
  using T = TypeParam;
  FloatFlags f;
  const auto r = clip_line(vec<T>(-3, 0.5, -0.5, 2), vec<T>(3, 0.5, -0.5, 3), parallel_volume<T>(), f);
  ASSERT_EQ(r.status, ClipStatus::clipped);
  EXPECT_EQ(r.planes_clipped, 2);
  EXPECT_EQ(d(r.p0.x), -1.0);
  EXPECT_EQ(d(r.p1.x), 1.0);
  EXPECT_EQ(d(r.p0.y), 0.5);
  EXPECT_EQ(d(r.p0.w), 2.0);  // w passes through
  EXPECT_EQ(d(r.p1.w), 3.0);
}

// Endpoints above and right (no common bit), the line passing beyond the
// corner (1, 1): rejected only after clipping.
TYPED_TEST(ClipLineTest, PassingBesideACornerIsClippedAway) {
  using T = TypeParam;
  FloatFlags f;
  const auto r = clip_line(vec<T>(0.5, 3, -0.5), vec<T>(3, 0.5, -0.5), parallel_volume<T>(), f);
  EXPECT_EQ(r.status, ClipStatus::rejected_clipped_away);
  EXPECT_EQ(r.outcode0, kAbove);
  EXPECT_EQ(r.outcode1, kRight);
  EXPECT_GE(r.planes_clipped, 1);
  // Through the corner itself: touches the volume in one point, drawn.
  const auto c = clip_line(vec<T>(0, 2, -0.5), vec<T>(2, 0, -0.5), parallel_volume<T>(), f);
  ASSERT_EQ(c.status, ClipStatus::clipped);
  EXPECT_EQ(d(c.p0.x), 1.0);
  EXPECT_EQ(d(c.p0.y), 1.0);
  EXPECT_EQ(d(c.p1.x), 1.0);
  EXPECT_EQ(d(c.p1.y), 1.0);
}

// From behind the eye (z > 0: outside every side plane and the near plane)
// to beyond the far plane, along the view axis.
TYPED_TEST(ClipLineTest, PerspectiveCrossingTheEyePlane) {
  using T = TypeParam;
  FloatFlags f;
  const auto vol = perspective_volume<T>(v<T>(-0.125));
  const auto r = clip_line(vec<T>(0, 0, 1), vec<T>(0, 0, -2), vol, f);
  ASSERT_EQ(r.status, ClipStatus::clipped);
  EXPECT_EQ(r.outcode0, kAbove | kBelow | kRight | kLeft | kFront);
  EXPECT_EQ(r.outcode1, kBehind);
  EXPECT_EQ(d(r.p0.z), -0.125);
  EXPECT_EQ(d(r.p1.z), -1.0);
  EXPECT_EQ(d(r.p0.x), 0.0);
  EXPECT_LE(std::fabs(d(r.p0.y)), 0.125);
  EXPECT_LE(r.planes_clipped, 6);
  EXPECT_EQ(outcode(r.p0, vol, f), 0);
  // Off axis, crossing z = 0 beside the eye: outside a side plane all along.
  const auto s = clip_line(vec<T>(2, 0, 0.5), vec<T>(2, 0, -1.5), vol, f);
  EXPECT_FALSE(is_drawn(s.status));
}

TYPED_TEST(ClipLineTest, HomogeneousInterpolatesW) {
  using T = TypeParam;
  FloatFlags f;
  const auto r = clip_line(vec<T>(0, 0, 0, 1), vec<T>(4, 0, 0, 2), homogeneous_volume<T>(), f);
  ASSERT_EQ(r.status, ClipStatus::clipped);
  EXPECT_NEAR(d(r.p1.w), 4.0 / 3.0, 8 * Precision<T>::eps);
  EXPECT_EQ(bits_of(r.p1.x), bits_of(r.p1.w));
}

TYPED_TEST(ClipLineTest, NonFiniteIsRejectedWithoutArithmetic) {
  using T = TypeParam;
  const double bad[] = {std::nan(""), INFINITY, -INFINITY};
  for (double b : bad) {
    for (int c = 0; c < 8; ++c) {
      double e[8] = {0.1, 0.2, -0.3, 1, 0.4, -0.5, -0.6, 1};
      e[c] = b;
      FloatFlags f;
      const Vec4<T> p0 = vec<T>(e[0], e[1], e[2], e[3]), p1 = vec<T>(e[4], e[5], e[6], e[7]);
      for (Volume k : {Volume::parallel, Volume::perspective, Volume::homogeneous}) {
        const auto r = clip_line(p0, p1, ClipVolume<T>{k, v<T>(-0.125)}, f);
        EXPECT_EQ(r.status, ClipStatus::rejected_non_finite);
        EXPECT_EQ(r.planes_clipped, 0);
      }
      EXPECT_FALSE(f.any());
    }
  }
}

TYPED_TEST(ClipLineTest, OverflowingDifferencesAreRejected) {
  using T = TypeParam;
  FloatFlags f;
  const double big = Precision<T>::max * 0.75;
  const auto r = clip_line(vec<T>(-big, 0.5, -0.5), vec<T>(big, 0.5, -0.5), parallel_volume<T>(), f);
  EXPECT_EQ(r.status, ClipStatus::rejected_overflow);
  EXPECT_GT(f.overflow, 0u);
  // Large but representable differences clip fine.
  const double large = Precision<T>::max / 8;
  const auto s = clip_line(vec<T>(-large, 0.5, -0.5), vec<T>(large, 0.5, -0.5), parallel_volume<T>(), f);
  ASSERT_EQ(s.status, ClipStatus::clipped);
  EXPECT_EQ(d(s.p0.x), -1.0);
  EXPECT_EQ(d(s.p1.x), 1.0);
  EXPECT_EQ(d(s.p0.y), 0.5);
}

TYPED_TEST(ClipLineTest, DegenerateSegment) {
  using T = TypeParam;
  FloatFlags f;
  const Vec4<T> in = vec<T>(0.5, 0.5, -0.5), out = vec<T>(0.5, 1.5, -0.5);
  EXPECT_EQ(clip_line(in, in, parallel_volume<T>(), f).status, ClipStatus::accepted);
  EXPECT_EQ(clip_line(out, out, parallel_volume<T>(), f).status, ClipStatus::rejected_outside);
}

// A float18 segment (found by search) whose first clipped endpoint ends up
// marginally outside a plane it was already clipped onto: the final clamp
// puts it back; without the clamp the loop's last check would refuse it.
template <class T>
struct WithoutFinalClamp : detail::VolumeGeometry<T> {
  void snap_inside(Vec4<T>&, FloatFlags&) const {}
};

TEST(ClipLineResidueTest, FinalClampRepairsARoundingResidue) {
  using T = Float18;
  const auto vol = perspective_volume<T>(v<T>(-0.125));
  const Vec4<T> p0 = vec<T>(-0.0094738006591796875, 0.26788330078125, -0.192901611328125);
  const Vec4<T> p1 = vec<T>(-1.30224609375, -2.7626953125, 1.2470703125);
  FloatFlags f;
  const auto r = clip_line(p0, p1, vol, f);
  ASSERT_EQ(r.status, ClipStatus::clipped);
  EXPECT_EQ(r.outcode0, kAbove);
  EXPECT_EQ(r.outcode1, kBelow | kLeft | kFront);
  EXPECT_EQ(outcode(r.p0, vol, f), 0);
  EXPECT_EQ(outcode(r.p1, vol, f), 0);
  EXPECT_EQ(bits_of(r.p0.y), bits_of(NumberFormat<T>::neg(r.p0.z)));  // on y = -z
  const WithoutFinalClamp<T> raw{{vol}};
  const auto o = detail::cohen_sutherland(raw, p0, p1, f);
  EXPECT_EQ(o.status, ClipStatus::rejected_clipped_away);
  EXPECT_EQ(o.planes_clipped, r.planes_clipped);
}

}  // namespace
}  // namespace gfx::clipper::test
