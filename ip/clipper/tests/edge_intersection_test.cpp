// SPDX-License-Identifier: Apache-2.0
// The edge intersection calculator: the thesis's bottom-edge example, the
// documented operation order (divide before multiply, clamp of t), the
// numerator/denominator of every plane against the tables' formulas, and the
// intersection point of every plane of every volume.
#include "gfx/clipper/edge_intersection.h"

#include "test_support.h"

namespace gfx::clipper::test {
namespace {

template <class T>
class EdgeIntersectionTest : public ::testing::Test {};
template <class T>
using N = NumberFormat<T>;
TYPED_TEST_SUITE(EdgeIntersectionTest, Formats, FormatNames);

// Thesis 3.2.2: the bottom edge x = x0 + (x1 - x0)(y_min - y0)/(y1 - y0) with
// A = x0, B = F = y_min, C = y0, D = x1, E = y1; section 3.2.1 writes the same
// point as x = (y_min - y1)/m + x1 from the outside end point.
TYPED_TEST(EdgeIntersectionTest, ThesisBottomEdgeExample) {
  using T = TypeParam;
  const double x0 = 1, y0 = -3, x1 = 5, y1 = 5, y_min = -1;
  FloatFlags f;
  const T x = edge_intersection(v<T>(x0), v<T>(y0), v<T>(x1), v<T>(y1), v<T>(y_min), f);
  const double m = (y1 - y0) / (x1 - x0);
  EXPECT_EQ(d(x), (y_min - y0) / m + x0);
  EXPECT_EQ(d(x), 2.0);
  EXPECT_FALSE(f.any());
  // From the other end point: the same point.
  EXPECT_EQ(d(edge_intersection(v<T>(x1), v<T>(y1), v<T>(x0), v<T>(y0), v<T>(y_min), f)), 2.0);
}

// Division first: t = (F - C)/(E - C) is in [0, 1], so (D - A) * t stays
// within the coordinates' size. Multiplying first, (D - A)(F - C) = 300 * 300
// would overflow float18 (largest 65528).
TYPED_TEST(EdgeIntersectionTest, DividesBeforeMultiplying) {
  using T = TypeParam;
  FloatFlags f;
  const T x = edge_intersection(v<T>(0), v<T>(0), v<T>(300), v<T>(400), v<T>(300), f);
  EXPECT_EQ(d(x), 225.0);
  EXPECT_FALSE(f.any());
}

TYPED_TEST(EdgeIntersectionTest, RatioIsClampedToTheSegment) {
  using T = TypeParam;
  FloatFlags f;
  auto t = [&](double num, double den, FloatFlags& fl) { return d(edge_ratio(v<T>(num), v<T>(den), fl).t4); };
  EXPECT_EQ(t(1, 4, f), 0.25);
  EXPECT_EQ(t(-1, -4, f), 0.25);
  EXPECT_EQ(t(5, 4, f), 1.0);   // F beyond E
  EXPECT_EQ(t(-1, 4, f), 0.0);  // F before C
  EXPECT_EQ(t(0, 4, f), 0.0);
  EXPECT_FALSE(edge_ratio(v<T>(0), v<T>(4), f).flushed);
  EXPECT_FALSE(f.any());
  FloatFlags z;
  EXPECT_EQ(t(1, 0, z), 1.0);   // +inf
  EXPECT_EQ(t(-1, 0, z), 0.0);  // -inf
  EXPECT_EQ(z.div_by_zero, 2u);
  FloatFlags n;
  EXPECT_EQ(t(0, 0, n), 0.0);  // NaN: stay at the base
  EXPECT_EQ(n.invalid, 1u);
  // With t clamped, F outside [C, E] gives an end point, not a point beyond.
  EXPECT_EQ(d(edge_intersection(v<T>(1), v<T>(0), v<T>(3), v<T>(1), v<T>(2), f)), 3.0);
}

TYPED_TEST(EdgeIntersectionTest, LerpOrder) {
  using T = TypeParam;
  FloatFlags f;
  const auto quarter = edge_ratio(v<T>(1), v<T>(4), f);
  EXPECT_EQ(d(edge_lerp(v<T>(-2), v<T>(6), quarter, f)), 0.0);
  EXPECT_EQ(d(edge_lerp(v<T>(-2), v<T>(6), edge_ratio(v<T>(0), v<T>(4), f), f)), -2.0);
  EXPECT_EQ(d(edge_lerp(v<T>(-2), v<T>(6), edge_ratio(v<T>(4), v<T>(4), f), f)), 6.0);
  EXPECT_FALSE(f.any());
}

// float18 flushes t = 1.66/54168.66 (below 2^-14) to zero; the calculator
// then goes by the slope (D - A)/(E - C), so the offset (D - A) t = 0.4955
// is not lost.
TYPED_TEST(EdgeIntersectionTest, FlushedRatioGoesBySlope) {
  using T = TypeParam;
  FloatFlags f;
  const double a = 0.66, c = -0.66, dd = 16168, e = 54168, fv = 1;
  const auto k = edge_ratio(N<T>::sub(v<T>(fv), v<T>(c), f), N<T>::sub(v<T>(e), v<T>(c), f), f);
  EXPECT_EQ(k.flushed, (std::is_same_v<T, Float18>));
  const double exact = a + (dd - a) * (fv - c) / (e - c);
  EXPECT_NEAR(d(edge_intersection(v<T>(a), v<T>(c), v<T>(dd), v<T>(e), v<T>(fv), f)), exact, 8 * Precision<T>::eps);
  // A negative ratio flushed to -0 stays at the base (clamped), no fallback.
  EXPECT_FALSE(edge_ratio(v<T>(-1e-3), v<T>(60000), f).flushed);
}

// h(P) for a plane, computed in double from the tables.
double h_ref(Volume k, Plane p, double x, double y, double z, double w, double z_min) {
  switch (k) {
    case Volume::parallel: {
      const double h[] = {1 - y, -1 - y, 1 - x, -1 - x, -1 - z, -z};
      return h[static_cast<int>(p)];
    }
    case Volume::perspective: {
      const double h[] = {-z - y, z - y, -z - x, z - x, -1 - z, z_min - z};
      return h[static_cast<int>(p)];
    }
    case Volume::homogeneous: {
      const double h[] = {w - y, -w - y, w - x, -w - x, w - z, -w - z};
      return h[static_cast<int>(p)];
    }
  }
  return 0;
}

// On multiples of 1/16 in [-4, 4] every operation is exact in every format,
// so the calculator's terms must equal the tables' formulas exactly.
TYPED_TEST(EdgeIntersectionTest, NumeratorAndDenominatorFollowTheTables) {
  using T = TypeParam;
  Rng rng(0xC11);
  const double z_min = -0.125;
  for (Volume k : {Volume::parallel, Volume::perspective, Volume::homogeneous}) {
    const ClipVolume<T> vol{k, v<T>(z_min)};
    for (int n = 0; n < 200; ++n) {
      double c[8];
      for (double& e : c) e = (rng.index(129) - 64) / 16.0;
      const Vec4<T> p = vec<T>(c[0], c[1], c[2], c[3]);
      const Vec4<T> q = vec<T>(c[4], c[5], c[6], c[7]);
      for (int pl = 0; pl < kPlaneCount; ++pl) {
        const auto plane = static_cast<Plane>(pl);
        FloatFlags f;
        const double hp = h_ref(k, plane, c[0], c[1], c[2], c[3], z_min);
        const double hq = h_ref(k, plane, c[4], c[5], c[6], c[7], z_min);
        EXPECT_EQ(d(plane_numerator(plane, p, vol, f)), hp);
        EXPECT_EQ(d(plane_denominator(plane, p, q, vol, f)), hp - hq);
        EXPECT_FALSE(f.any());
      }
    }
  }
}

// For each plane of each volume: a point X on the plane and a direction
// through it; P = X + d is outside that one plane only, Q = X - d inside.
// Then t = 1/2 and every operation is exact: the intersection is X.
struct PlaneCase {
  Volume kind;
  Plane plane;
  double x[4];  // X (w = 1 for parallel/perspective)
  double dir[4];
};

const PlaneCase kPlaneCases[] = {
    {Volume::parallel, Plane::above, {0.25, 1, -0.5, 1}, {0.5, 1, 0.25, 0}},
    {Volume::parallel, Plane::below, {0.25, -1, -0.5, 1}, {0.5, -1, 0.25, 0}},
    {Volume::parallel, Plane::right, {1, 0.25, -0.5, 1}, {1, 0.5, 0.25, 0}},
    {Volume::parallel, Plane::left, {-1, 0.25, -0.5, 1}, {-1, 0.5, 0.25, 0}},
    {Volume::parallel, Plane::behind, {0.25, -0.5, -1, 1}, {0.5, 0.25, -1, 0}},
    {Volume::parallel, Plane::front, {0.25, -0.5, 0, 1}, {0.5, 0.25, 0.5, 0}},
    {Volume::perspective, Plane::above, {0.125, 0.5, -0.5, 1}, {0, 0.5, 0.25, 0}},
    {Volume::perspective, Plane::below, {0.125, -0.5, -0.5, 1}, {0, -0.5, 0.25, 0}},
    {Volume::perspective, Plane::right, {0.5, 0.125, -0.5, 1}, {0.5, 0, 0.25, 0}},
    {Volume::perspective, Plane::left, {-0.5, 0.125, -0.5, 1}, {-0.5, 0, 0.25, 0}},
    {Volume::perspective, Plane::behind, {0.25, -0.25, -1, 1}, {0.125, 0.125, -0.5, 0}},
    {Volume::perspective, Plane::front, {0.03125, -0.03125, -0.125, 1}, {0.0078125, 0.0078125, 0.0625, 0}},
    {Volume::homogeneous, Plane::above, {0.25, 1, 0.5, 1}, {0.125, 1, 0.125, -0.25}},
    {Volume::homogeneous, Plane::below, {0.25, -1, 0.5, 1}, {0.125, -1, 0.125, -0.25}},
    {Volume::homogeneous, Plane::right, {1, 0.25, 0.5, 1}, {1, 0.125, 0.125, -0.25}},
    {Volume::homogeneous, Plane::left, {-1, 0.25, 0.5, 1}, {-1, 0.125, 0.125, -0.25}},
    {Volume::homogeneous, Plane::behind, {0.25, 0.5, 1, 1}, {0.125, 0.125, 1, -0.25}},
    {Volume::homogeneous, Plane::front, {0.25, 0.5, -1, 1}, {0.125, 0.125, -1, -0.25}},
};

TYPED_TEST(EdgeIntersectionTest, EveryPlaneOfEveryVolume) {
  using T = TypeParam;
  for (const PlaneCase& c : kPlaneCases) {
    SCOPED_TRACE(std::string(plane_name(c.plane)) + " of volume " + std::to_string(static_cast<int>(c.kind)));
    const ClipVolume<T> vol{c.kind, v<T>(-0.125)};
    const Vec4<T> p = vec<T>(c.x[0] + c.dir[0], c.x[1] + c.dir[1], c.x[2] + c.dir[2], c.x[3] + c.dir[3]);
    const Vec4<T> q = vec<T>(c.x[0] - c.dir[0], c.x[1] - c.dir[1], c.x[2] - c.dir[2], c.x[3] - c.dir[3]);
    FloatFlags f;
    ASSERT_EQ(outcode(p, vol, f), plane_bit(c.plane));
    ASSERT_EQ(outcode(q, vol, f), 0);
    Vec4<T> r;
    ASSERT_TRUE(intersect_plane(c.plane, p, q, vol, r, f));
    EXPECT_EQ(d(r.x), c.x[0]);
    EXPECT_EQ(d(r.y), c.x[1]);
    EXPECT_EQ(d(r.z), c.x[2]);
    EXPECT_EQ(d(r.w), c.x[3]);
    EXPECT_EQ(outcode(r, vol, f), 0);
    // From the inside point the calculator meets the plane at the same X.
    ASSERT_TRUE(intersect_plane(c.plane, q, p, vol, r, f));
    EXPECT_EQ(d(r.x), c.x[0]);
    EXPECT_EQ(d(r.z), c.x[2]);
    EXPECT_FALSE(f.any());
  }
}

// Parallel and perspective volumes: w passes through (the clipped endpoint
// keeps its own w). Homogeneous: w is interpolated.
TYPED_TEST(EdgeIntersectionTest, WPassesThroughOrIsInterpolated) {
  using T = TypeParam;
  FloatFlags f;
  Vec4<T> r;
  ASSERT_TRUE(intersect_plane(Plane::above, vec<T>(0, 3, -0.5, 2), vec<T>(0, -1, -0.5, 1), parallel_volume<T>(), r, f));
  EXPECT_EQ(d(r.w), 2.0);
  ASSERT_TRUE(intersect_plane(Plane::behind, vec<T>(0, 0, -3, 5), vec<T>(0, 0, -0.5, 1),
                              perspective_volume<T>(v<T>(-0.125)), r, f));
  EXPECT_EQ(d(r.w), 5.0);
  EXPECT_EQ(d(r.z), -1.0);
  // x = w between (0, 0, 0, 1) and (4, 0, 0, 2): t = 1/3, w = x = 4/3.
  ASSERT_TRUE(intersect_plane(Plane::right, vec<T>(4, 0, 0, 2), vec<T>(0, 0, 0, 1), homogeneous_volume<T>(), r, f));
  EXPECT_NEAR(d(r.w), 4.0 / 3.0, 4.0 / 3.0 * Precision<T>::eps * 4);
  EXPECT_EQ(bits_of(r.x), bits_of(r.w));  // snapped: x := w
}

// The base of the calculator is the endpoint nearer the plane, so a far-away
// endpoint does not smear its rounding over the result. Here the line from
// Q = (0.25, 0.5) inside to P = (8192, 8192) meets y = 1 at x = 0.750015...;
// from P as the base float18 would be off by about 1 (its spacing at 8192
// is 2), from Q it is off by about its spacing near 1.
TYPED_TEST(EdgeIntersectionTest, BaseIsTheEndpointNearerThePlane) {
  using T = TypeParam;
  FloatFlags f;
  Vec4<T> r;
  const Vec4<T> p = vec<T>(8192, 8192, -0.5), q = vec<T>(0.25, 0.5, -0.5);
  ASSERT_TRUE(intersect_plane(Plane::above, p, q, parallel_volume<T>(), r, f));
  const double exact = 0.25 + (8192 - 0.25) * (1 - 0.5) / (8192 - 0.5);
  EXPECT_NEAR(d(r.x), exact, 8 * Precision<T>::eps);
  EXPECT_EQ(d(r.y), 1.0);
}

TYPED_TEST(EdgeIntersectionTest, OverflowIsReported) {
  using T = TypeParam;
  FloatFlags f;
  Vec4<T> r;
  const double big = Precision<T>::max * 0.75;
  EXPECT_FALSE(intersect_plane(Plane::left, vec<T>(-big, 0, -0.5), vec<T>(big, 0, -0.5), parallel_volume<T>(), r, f));
  EXPECT_GT(f.overflow, 0u);
}

}  // namespace
}  // namespace gfx::clipper::test
