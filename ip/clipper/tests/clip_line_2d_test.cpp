// SPDX-License-Identifier: Apache-2.0
// 2D clipping against a window (the accelerator's 2D mode): unit cases and
// seeded property tests with the same invariants as the 3D ones
// (clip_line_property_test.cpp; here without the near-scale check), in every
// number format, against a 320 x 240 screen, the unit square, an off-centre
// window and a window of zero width.
#include "gfx/clipper/clip_line_2d.h"

#include <cstdio>

#include "test_support.h"

namespace gfx::clipper::test {
namespace {

template <class T>
Vec2<T> p2(double x, double y) {
  return {v<T>(x), v<T>(y)};
}
template <class T>
ClipWindow<T> window(double x_min, double y_min, double x_max, double y_max) {
  return {v<T>(x_min), v<T>(y_min), v<T>(x_max), v<T>(y_max)};
}
template <class T>
bool same_bits2(const Vec2<T>& a, const Vec2<T>& b) {
  return bits_of(a.x) == bits_of(b.x) && bits_of(a.y) == bits_of(b.y);
}

template <class T>
class ClipLine2dTest : public ::testing::Test {};
TYPED_TEST_SUITE(ClipLine2dTest, Formats, FormatNames);

TYPED_TEST(ClipLine2dTest, OutcodeBitsAndEdgesInside) {
  using T = TypeParam;
  const auto w = window<T>(0, 0, 320, 240);
  FloatFlags f;
  EXPECT_EQ(outcode_2d(p2<T>(100, 100), w, f), 0);
  EXPECT_EQ(outcode_2d(p2<T>(100, 241), w, f), kAbove);
  EXPECT_EQ(outcode_2d(p2<T>(100, -1), w, f), kBelow);
  EXPECT_EQ(outcode_2d(p2<T>(321, 100), w, f), kRight);
  EXPECT_EQ(outcode_2d(p2<T>(-1, 100), w, f), kLeft);
  EXPECT_EQ(outcode_2d(p2<T>(-1, 241), w, f), kAbove | kLeft);
  for (const auto& p : {p2<T>(0, 0), p2<T>(320, 240), p2<T>(0, 240), p2<T>(320, 0), p2<T>(160, 240)})
    EXPECT_EQ(outcode_2d(p, w, f), 0);
  // The thesis numbers left, right, below, above as bits 1..4 from the
  // right: its 0001 (left) is our kLeft = 1000.
  EXPECT_EQ(outcode_2d(p2<T>(-5, 100), w, f), 0b1000);
  EXPECT_FALSE(f.any());
}

// Thesis 3.2.1: a point below the window moves to y = y_min,
// x = (y_min - y1)/m + x1.
TYPED_TEST(ClipLine2dTest, ThesisBottomEdgeExample) {
  using T = TypeParam;
  FloatFlags f;
  const auto r = clip_line_2d(p2<T>(1, -3), p2<T>(5, 5), window<T>(-4, -1, 8, 8), f);
  ASSERT_EQ(r.status, ClipStatus::clipped);
  EXPECT_EQ(r.outcode0, kBelow);
  EXPECT_EQ(d(r.p0.x), 2.0);
  EXPECT_EQ(d(r.p0.y), -1.0);
  EXPECT_TRUE(same_bits2(r.p1, p2<T>(5, 5)));
  EXPECT_EQ(r.planes_clipped, 1);
  EXPECT_FALSE(f.any());
}

TYPED_TEST(ClipLine2dTest, Outcomes) {
  using T = TypeParam;
  const auto w = window<T>(-1, -1, 1, 1);
  FloatFlags f;
  const Vec2<T> a = p2<T>(-0.0, 0.25), b = p2<T>(1, -1);
  const auto acc = clip_line_2d(a, b, w, f);
  EXPECT_EQ(acc.status, ClipStatus::accepted);
  EXPECT_TRUE(same_bits2(acc.p0, a) && same_bits2(acc.p1, b));
  EXPECT_EQ(clip_line_2d(p2<T>(-3, 2), p2<T>(3, 1.5), w, f).status, ClipStatus::rejected_outside);
  EXPECT_EQ(clip_line_2d(p2<T>(0.5, 3), p2<T>(3, 0.5), w, f).status, ClipStatus::rejected_clipped_away);
  const auto both = clip_line_2d(p2<T>(-3, 0.5), p2<T>(3, 0.5), w, f);
  ASSERT_EQ(both.status, ClipStatus::clipped);
  EXPECT_EQ(d(both.p0.x), -1.0);
  EXPECT_EQ(d(both.p1.x), 1.0);
  EXPECT_EQ(both.planes_clipped, 2);
  EXPECT_EQ(clip_line_2d(p2<T>(0, 0), p2<T>(0, std::nan("")), w, f).status, ClipStatus::rejected_non_finite);
  EXPECT_EQ(clip_line_2d(p2<T>(INFINITY, 0), p2<T>(0, 0), w, f).status, ClipStatus::rejected_non_finite);
  EXPECT_EQ(clip_line_2d(p2<T>(0.5, 0.5), p2<T>(0.5, 0.5), w, f).status, ClipStatus::accepted);
  EXPECT_FALSE(f.any());
  const double big = Precision<T>::max * 0.75;
  EXPECT_EQ(clip_line_2d(p2<T>(-big, 0), p2<T>(big, 0), w, f).status, ClipStatus::rejected_overflow);
  // A window of zero width: a vertical line segment.
  const auto thin = clip_line_2d(p2<T>(0, 0.5), p2<T>(2, 0.5), window<T>(1, -1, 1, 1), f);
  ASSERT_EQ(thin.status, ClipStatus::clipped);
  EXPECT_EQ(d(thin.p0.x), 1.0);
  EXPECT_EQ(d(thin.p1.x), 1.0);
}

// ---- property tests ----

template <class T>
class Gen2d {
 public:
  Gen2d(const ClipWindow<T>& w, std::uint64_t seed) : w_(w), rng_(seed) {
    cx_ = (d(w.x_min) + d(w.x_max)) / 2;
    cy_ = (d(w.y_min) + d(w.y_max)) / 2;
    hx_ = std::max((d(w.x_max) - d(w.x_min)) / 2, (d(w.y_max) - d(w.y_min)) / 8);
    hy_ = std::max((d(w.y_max) - d(w.y_min)) / 2, hx_ / 4);
  }
  Vec2<T> around() { return p2<T>(cx_ + u(-3, 3) * hx_, cy_ + u(-3, 3) * hy_); }
  void onto(Vec2<T>& p, int edge) {
    switch (edge) {
      case 0: p.y = w_.y_max; break;
      case 1: p.y = w_.y_min; break;
      case 2: p.x = w_.x_max; break;
      default: p.x = w_.x_min; break;
    }
  }
  Vec2<T> corner() {
    Vec2<T> c{rng_.coin() ? w_.x_min : w_.x_max, rng_.coin() ? w_.y_min : w_.y_max};
    if (rng_.coin()) {  // on an edge
      if (rng_.coin()) c.x = v<T>(cx_ + u(-1, 1) * (d(w_.x_max) - d(w_.x_min)) / 2);
      else c.y = v<T>(cy_ + u(-1, 1) * (d(w_.y_max) - d(w_.y_min)) / 2);
    }
    return c;
  }
  int face = -1;  // the edge both endpoints were put on (on_edge), else -1

  void make(int g, Vec2<T>& p0, Vec2<T>& p1) {
    face = -1;
    p0 = around();
    p1 = around();
    switch (g) {
      case 0: break;  // uniform
      case 1: {       // on an edge
        const int e = rng_.index(4);
        onto(p0, e);
        onto(p1, e);
        face = e;
        break;
      }
      case 2: {  // through a corner or an edge point
        const Vec2<T> c = corner();
        const double dx = u(-1, 1) * hx_, dy = u(-1, 1) * hy_, a = u(0, 3), b = u(0, 3);
        p0 = p2<T>(d(c.x) + a * dx, d(c.y) + a * dy);
        p1 = p2<T>(d(c.x) - b * dx, d(c.y) - b * dy);
        if (rng_.index(4) == 0) p0 = c;
        break;
      }
      case 3:  // parallel to an edge, sometimes on it
        if (rng_.coin()) {
          p1.y = p0.y;
          if (rng_.coin()) onto(p0, rng_.index(2)), p1.y = p0.y;
        } else {
          p1.x = p0.x;
          if (rng_.coin()) onto(p0, 2 + rng_.index(2)), p1.x = p0.x;
        }
        break;
      case 4:  // one endpoint on an edge
        onto(p0, rng_.index(4));
        if (rng_.coin()) std::swap(p0, p1);
        break;
      case 5:  // degenerate
        if (rng_.coin()) p0 = corner();
        p1 = p0;
        break;
      case 6: {  // huge
        const double scales[] = {1e3, 3e4, 65528, 1e30};
        const double h = scales[rng_.index(std::is_same_v<T, Float18> ? 3 : 4)];
        p0 = p2<T>(u(-h, h), u(-h, h));
        if (rng_.coin()) p1 = p2<T>(u(-h, h), u(-h, h));
        if (rng_.index(4) == 0) p1 = p2<T>(2 * cx_ - d(p0.x) + u(-1, 1) * hx_, 2 * cy_ - d(p0.y) + u(-1, 1) * hy_);
        break;
      }
      case 7: {  // tiny offsets from a corner, and tiny coordinates
        const double t = Float18::kMinNormal;
        const Vec2<T> c = corner();
        p0 = p2<T>(d(c.x) + (rng_.index(129) - 64) * t, d(c.y) + (rng_.index(129) - 64) * t);
        p1 = p2<T>(d(c.x) + (rng_.index(129) - 64) * t, d(c.y) + (rng_.index(129) - 64) * t);
        break;
      }
      default: {  // non-finite
        const double bad[] = {std::nan(""), INFINITY, -INFINITY};
        T* c[4] = {&p0.x, &p0.y, &p1.x, &p1.y};
        *c[rng_.index(4)] = v<T>(bad[rng_.index(3)]);
        break;
      }
    }
  }

 private:
  double u(double lo, double hi) { return rng_.uniform(lo, hi); }
  ClipWindow<T> w_;
  Rng rng_;
  double cx_, cy_, hx_, hy_;
};

constexpr int kGen2dCount = 9;
const char* const kGen2dNames[kGen2dCount] = {"uniform",    "on_edge", "corner", "parallel",  "end_on_edge",
                                              "degenerate", "huge",    "tiny",   "non_finite"};
constexpr double kTol2d = 8;

template <class T>
void run_2d(const ClipWindow<T>& w, const char* name, std::uint64_t seed, int per_gen) {
  using N = NumberFormat<T>;
  using P = Precision<T>;
  Gen2d<T> gen(w, seed);
  int by_status[6] = {}, in_band = 0, on_edge_required = 0, drawn_per_gen[kGen2dCount] = {}, clipped_per_gen[kGen2dCount] = {};
  double max_err = 0;
  for (int g = 0; g < kGen2dCount; ++g) {
    for (int n = 0; n < per_gen; ++n) {
      Vec2<T> p0, p1;
      gen.make(g, p0, p1);
      SCOPED_TRACE(::testing::Message() << kGen2dNames[g] << " #" << n << ": (" << d(p0.x) << ", " << d(p0.y)
                                        << ") - (" << d(p1.x) << ", " << d(p1.y) << ")");
      FloatFlags f1, f2, ff;
      const auto r = clip_line_2d(p0, p1, w, f1);
      const auto again = clip_line_2d(p0, p1, w, f2);
      ASSERT_EQ(r.status, again.status);
      ASSERT_TRUE(same_bits2(r.p0, again.p0) && same_bits2(r.p1, again.p1));
      ASSERT_EQ(f1, f2);
      ++by_status[static_cast<int>(r.status)];
      const bool drawn = is_drawn(r.status);
      drawn_per_gen[g] += drawn;
      clipped_per_gen[g] += r.status == ClipStatus::clipped;
      const bool finite = N::is_finite(p0.x) && N::is_finite(p0.y) && N::is_finite(p1.x) && N::is_finite(p1.y);
      ASSERT_EQ(r.status == ClipStatus::rejected_non_finite, !finite);
      if (!finite) continue;
      const std::uint8_t oc0 = outcode_2d(p0, w, ff), oc1 = outcode_2d(p1, w, ff);
      ASSERT_EQ(r.outcode0, oc0);
      ASSERT_EQ(r.outcode1, oc1);
      ASSERT_LE(r.planes_clipped, popcount(oc0 | oc1));
      ASSERT_EQ(r.status == ClipStatus::accepted, (oc0 | oc1) == 0);
      ASSERT_EQ(r.status == ClipStatus::rejected_outside, (oc0 & oc1) != 0);
      if (r.status == ClipStatus::accepted) {
        ASSERT_TRUE(same_bits2(r.p0, p0) && same_bits2(r.p1, p1));
      }
      const long double a[2] = {d(p0.x), d(p0.y)}, b[2] = {d(p1.x), d(p1.y)};
      const long double s = std::max({std::fabs(a[0]), std::fabs(a[1]), std::fabs(b[0]), std::fabs(b[1])});
      const long double unit = P::eps * s + P::tiny, tol = kTol2d * unit;
      if (r.status == ClipStatus::rejected_overflow) {
        ASSERT_GT(2 * s * (1 + 8 * P::eps), P::max);
        continue;
      }
      if (drawn) {
        const Vec2<T>* out[2] = {&r.p0, &r.p1};
        const Vec2<T>* in[2] = {&p0, &p1};
        const std::uint8_t oc[2] = {oc0, oc1};
        for (int e = 0; e < 2; ++e) {
          ASSERT_EQ(outcode_2d(*out[e], w, ff), 0);
          if (oc[e] == 0) {
            ASSERT_TRUE(same_bits2(*out[e], *in[e]));
            continue;
          }
          const long double x[2] = {d(out[e]->x), d(out[e]->y)};
          const long double dist = line_distance(x, a, b, 2);
          max_err = std::max(max_err, static_cast<double>(dist / unit));
          ASSERT_LE(dist, tol);
          ASSERT_LE(box_distance(x, a, b, 2), tol);
        }
      }
      const long double xn = d(w.x_min), xx = d(w.x_max), yn = d(w.y_min), yx = d(w.y_max);
      const std::vector<long double> ga = {yx - a[1], a[1] - yn, xx - a[0], a[0] - xn};
      const std::vector<long double> gb = {yx - b[1], b[1] - yn, xx - b[0], b[0] - xn};
      const long double dep = depth(ga, gb), band = 2 * tol;
      if (std::fabs(dep) <= band) {
        ++in_band;
      } else if (dep > band) {
        ASSERT_TRUE(drawn) << reason_name(r.status);
      } else {
        ASSERT_FALSE(drawn);
      }
      if (gen.face >= 0) {  // lying exactly on an edge: drawn if it crosses the edge's inside
        std::vector<long double> ha = ga, hb = gb;
        ha.erase(ha.begin() + gen.face);
        hb.erase(hb.begin() + gen.face);
        if (depth(ha, hb) > band) {
          ++on_edge_required;
          ASSERT_TRUE(drawn) << "lies along edge " << gen.face << " but " << reason_name(r.status);
        }
      }
    }
  }
  std::printf("[ %-7s %-14s] acc %5d clip %5d out %5d nonfin %4d away %4d ovf %3d | band %4d | "
              "max line err %.2f eps*S\n",
              std::string(N::name).c_str(), name, by_status[0], by_status[1], by_status[2], by_status[3],
              by_status[4], by_status[5], in_band, max_err);
  for (int g = 0; g < kGen2dCount - 1; ++g) {
    EXPECT_GT(drawn_per_gen[g], 0) << kGen2dNames[g];
    if (g != 5) {
      EXPECT_GT(clipped_per_gen[g], 0) << kGen2dNames[g];
    }
  }
  EXPECT_GT(by_status[static_cast<int>(ClipStatus::rejected_clipped_away)], 0);
  if (d(w.x_min) < d(w.x_max) && d(w.y_min) < d(w.y_max)) {
    EXPECT_GT(on_edge_required, per_gen / 20);
  }
}

template <class T>
class ClipLine2dProperty : public ::testing::Test {};
TYPED_TEST_SUITE(ClipLine2dProperty, Formats, FormatNames);

constexpr int kPerGen2d = 600;
TYPED_TEST(ClipLine2dProperty, Screen) { run_2d(window<TypeParam>(0, 0, 320, 240), "screen 320x240", 11, kPerGen2d); }
TYPED_TEST(ClipLine2dProperty, Unit) { run_2d(window<TypeParam>(-1, -1, 1, 1), "unit", 12, kPerGen2d); }
TYPED_TEST(ClipLine2dProperty, Offset) {
  run_2d(window<TypeParam>(-0.75, 0.125, 2.5, 3), "offset", 13, kPerGen2d);
}
TYPED_TEST(ClipLine2dProperty, ZeroWidth) { run_2d(window<TypeParam>(1, -1, 1, 1), "zero width", 14, kPerGen2d); }

}  // namespace
}  // namespace gfx::clipper::test
