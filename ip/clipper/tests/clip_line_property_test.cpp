// SPDX-License-Identifier: Apache-2.0
// Seeded property tests of the 3D clipper in every number format and volume:
// thousands of random and adversarial segments each (on a plane, through a
// corner or edge, parallel to a plane, crossing the eye plane, one endpoint
// on a plane, degenerate, huge, tiny, NaN/inf).
//
// Invariants checked on every segment:
// - terminates within the bound: planes_clipped <= popcount(oc0 | oc1) <= 6;
// - the initial outcodes are reported; NaN/inf is rejected_non_finite and
//   nothing else is; rejected_outside iff the outcodes share a bit;
// - accepted iff both outcodes are 0, returned bit for bit;
// - drawn segments have outcode 0 at both ends (checked in T) and finite
//   coordinates; an endpoint that was inside is returned bit for bit; w of a
//   clipped endpoint passes through (parallel, perspective);
// - each clipped endpoint lies on the original line and within the
//   segment's box, to within tol = kTol * (eps * S + tiny), where eps is the
//   format's unit roundoff, tiny its smallest normal and S the largest
//   coordinate magnitude of the two input endpoints (checked in long double);
//   and when the other endpoint is inside, to within kTol * (eps * S_near +
//   tiny) with S_near the larger of the inside endpoint and the clipped point:
//   however far away the outside endpoint was, its rounding does not reach
//   the result (the calculator's base choice and float18's flushed-t case);
// - drawn iff a long-double reference says the segment meets the volume,
//   except within a band of 2 * tol of the boundary: the reference's depth
//   (max over the segment of the smallest constraint margin) > band must be
//   drawn, < -band must be rejected;
// - a segment lying exactly on a face (in T) that crosses the face's interior
//   by more than the band is drawn;
// - rejected_overflow only when the coordinates are within a factor 4 of the
//   format's largest value (the differences can then overflow);
// - deterministic: the same input gives the same bits and the same flags.
#include <cstdio>
#include <cstdlib>

#include "gfx/clipper/clip_line.h"
#include "test_support.h"

namespace gfx::clipper::test {
namespace {

constexpr double kTol = 8;

enum class Gen {
  uniform,
  on_plane,
  corner,
  parallel_to_plane,
  eye_crossing,
  endpoint_on_plane,
  degenerate,
  huge,
  tiny,
  non_finite
};
constexpr int kGenCount = 10;
const char* const kGenNames[kGenCount] = {"uniform",    "on_plane",   "corner", "parallel", "eye_crossing",
                                          "end_on_plane", "degenerate", "huge",   "tiny",     "non_finite"};

// Counts the final clamp's moves (the residue path), by wrapping the
// clipper's own geometry.
template <class T>
struct RecordingGeometry : detail::VolumeGeometry<T> {
  mutable int snaps = 0;
  void snap_inside(Vec4<T>& p, FloatFlags& f) const {
    const Vec4<T> before = p;
    detail::VolumeGeometry<T>::snap_inside(p, f);
    if (!same_bits(before, p)) ++snaps;
  }
};

template <class T>
class Generator {
  using N = NumberFormat<T>;

 public:
  Generator(const ClipVolume<T>& vol, std::uint64_t seed) : vol_(vol), rng_(seed) {}

  // A point around the volume (coordinates a few times its size).
  Vec4<T> around() {
    switch (vol_.kind) {
      case Volume::parallel: return pt(u(-3, 3), u(-3, 3), u(-3, 2), 1);
      case Volume::perspective: return pt(u(-3, 3), u(-3, 3), u(-3, 1), 1);
      case Volume::homogeneous: return pt(u(-4, 4), u(-4, 4), u(-4, 4), u(-0.5, 3));
    }
    return {};
  }

  // Moves p exactly (in T) onto plane k.
  void onto(Vec4<T>& p, Plane k) {
    const T one = N::one();
    switch (vol_.kind) {
      case Volume::parallel: {
        const T val[] = {one, N::neg(one), one, N::neg(one), N::neg(one), N::zero()};
        coord(p, k) = val[static_cast<int>(k)];
        break;
      }
      case Volume::perspective:
        switch (k) {
          case Plane::above: p.y = N::neg(p.z); break;
          case Plane::below: p.y = p.z; break;
          case Plane::right: p.x = N::neg(p.z); break;
          case Plane::left: p.x = p.z; break;
          case Plane::behind: p.z = N::neg(one); break;
          case Plane::front: p.z = vol_.z_min; break;
        }
        break;
      case Volume::homogeneous: {
        const bool plus = k == Plane::above || k == Plane::right || k == Plane::behind;
        coord(p, k) = plus ? p.w : N::neg(p.w);
        break;
      }
    }
  }

  Plane plane() { return static_cast<Plane>(rng_.index(kPlaneCount)); }

  // The face both endpoints were put on (Gen::on_plane), else -1.
  int face = -1;

  void make(Gen g, Vec4<T>& p0, Vec4<T>& p1) {
    face = -1;
    switch (g) {
      case Gen::uniform:
        p0 = around();
        p1 = around();
        break;
      case Gen::on_plane: {
        const Plane k = plane();
        p0 = around();
        p1 = around();
        onto(p0, k);
        onto(p1, k);
        face = static_cast<int>(k);
        break;
      }
      case Gen::corner: {
        const Vec4<T> c = corner_or_edge();
        const double dir[4] = {u(-1, 1), u(-1, 1), u(-1, 1), vol_.kind == Volume::homogeneous ? u(-0.5, 0.5) : 0};
        const double a = u(0, 3), b = u(0, 3);
        p0 = pt(d(c.x) + a * dir[0], d(c.y) + a * dir[1], d(c.z) + a * dir[2], d(c.w) + a * dir[3]);
        p1 = pt(d(c.x) - b * dir[0], d(c.y) - b * dir[1], d(c.z) - b * dir[2], d(c.w) - b * dir[3]);
        if (rng_.index(4) == 0) p0 = c;  // from the corner itself
        break;
      }
      case Gen::parallel_to_plane: {
        const Plane k = plane();
        p0 = around();
        if (rng_.coin()) {  // near or on the plane
          onto(p0, k);
          coord(p0, k) = N::add(coord(p0, k), v<T>(u(-0.01, 0.01) * (rng_.coin() ? 1 : 0)), scratch_);
        }
        p1 = p0;
        // Move along the plane: keep its h constant.
        const double s = u(-4, 4), r = u(-4, 4);
        shift_along(p1, k, s, r);
        break;
      }
      case Gen::eye_crossing:
        p0 = around();
        p1 = around();
        if (vol_.kind == Volume::homogeneous) {
          p0.w = v<T>(u(0, 2));
          p1.w = v<T>(u(-2, 0));
        } else {
          p0.z = v<T>(u(0, 2));
          p1.z = v<T>(u(-3, 0));
        }
        if (rng_.coin()) std::swap(p0, p1);
        break;
      case Gen::endpoint_on_plane:
        p0 = around();
        p1 = around();
        onto(p0, plane());
        if (rng_.coin()) std::swap(p0, p1);
        break;
      case Gen::degenerate:
        p0 = rng_.coin() ? around() : corner_or_edge();
        if (rng_.coin()) onto(p0, plane());
        p1 = p0;
        break;
      case Gen::huge: {
        const double scales[] = {1e3, 3e4, 65528, 1e30};
        const int n = std::is_same_v<T, Float18> ? 3 : 4;
        const double h = scales[rng_.index(n)];
        auto big = [&] {
          const double hw = vol_.kind == Volume::homogeneous ? u(-h / 4, h) : 1;
          return pt(u(-h, h), u(-h, h), u(-h, h), hw);
        };
        switch (rng_.index(4)) {
          case 0:  // one huge endpoint
            p0 = big();
            p1 = around();
            break;
          case 1:  // both huge
            p0 = big();
            p1 = big();
            break;
          case 2: {  // huge, through the middle of the volume
            p0 = big();
            p1 = pt(-d(p0.x) + u(-1, 1), -d(p0.y) + u(-1, 1), -d(p0.z) + u(-1, 1), d(p0.w));
            break;
          }
          default: {  // the extremes exactly
            const double m = std::is_same_v<T, Float18> ? 65528 : h;
            p0 = pt(rng_.sign() * m, u(-1, 1), u(-1, 0), vol_.kind == Volume::homogeneous ? m : 1);
            p1 = pt(rng_.sign() * m, u(-1, 1), u(-1, 0), 1);
            break;
          }
        }
        if (rng_.coin()) std::swap(p0, p1);
        break;
      }
      case Gen::tiny: {
        const double t = Float18::kMinNormal;
        auto small = [&] {
          return pt(rng_.index(129) - 64, rng_.index(129) - 64, rng_.index(129) - 64, rng_.index(64) + 1);
        };
        p0 = small();
        p1 = small();
        for (Vec4<T>* p : {&p0, &p1}) {
          p->x = v<T>(d(p->x) * t);
          p->y = v<T>(d(p->y) * t);
          p->z = v<T>(d(p->z) * t);
          if (vol_.kind == Volume::homogeneous) p->w = v<T>(d(p->w) * t);
          else p->w = N::one();
        }
        if (vol_.kind == Volume::perspective && rng_.coin()) p0.z = v<T>(-u(0, 2));  // reaching the volume
        break;
      }
      case Gen::non_finite: {
        p0 = around();
        p1 = around();
        const double bad[] = {std::nan(""), INFINITY, -INFINITY};
        T* c[8] = {&p0.x, &p0.y, &p0.z, &p0.w, &p1.x, &p1.y, &p1.z, &p1.w};
        *c[rng_.index(8)] = v<T>(bad[rng_.index(3)]);
        break;
      }
    }
  }

 private:
  double u(double lo, double hi) { return rng_.uniform(lo, hi); }
  Vec4<T> pt(double x, double y, double z, double w) { return vec<T>(x, y, z, w); }
  static T& coord(Vec4<T>& p, Plane k) {
    switch (k) {
      case Plane::above:
      case Plane::below: return p.y;
      case Plane::right:
      case Plane::left: return p.x;
      default: return p.z;
    }
  }

  // Move p by (s, r) along plane k, keeping its h (up to the rounding of
  // the additions).
  void shift_along(Vec4<T>& p, Plane k, double s, double r) {
    auto add = [&](T& c, double by) { c = N::add(c, v<T>(by), scratch_); };
    T& own = coord(p, k);
    const bool side = static_cast<int>(k) < 4;
    if (vol_.kind == Volume::perspective && side) {  // h = -z - c or z - c
      add(k == Plane::above || k == Plane::below ? p.x : p.y, s);
      add(p.z, r);
      add(own, k == Plane::above || k == Plane::right ? -r : r);
      return;
    }
    T* others[2];
    int n = 0;
    for (T* c : {&p.x, &p.y, &p.z})
      if (c != &own) others[n++] = c;
    add(*others[0], s);
    add(*others[1], r);
    if (vol_.kind == Volume::homogeneous) {  // h = w - c or -w - c
      const double dw = u(-1, 1);
      add(p.w, dw);
      const bool plus = k == Plane::above || k == Plane::right || k == Plane::behind;
      add(own, plus ? dw : -dw);
    }
  }

  Vec4<T> corner_or_edge() {
    const double zm = d(vol_.z_min);
    double c[4] = {rng_.sign(), rng_.sign(), 0, 1};
    switch (vol_.kind) {
      case Volume::parallel: c[2] = rng_.coin() ? -1 : 0; break;
      case Volume::perspective:
        if (rng_.coin()) {
          c[2] = -1;
        } else {
          c[0] *= -zm;
          c[1] *= -zm;
          c[2] = zm;
        }
        break;
      case Volume::homogeneous: {
        const double w = u(0.25, 2);
        c[0] *= w;
        c[1] *= w;
        c[2] = rng_.sign() * w;
        c[3] = w;
        break;
      }
    }
    Vec4<T> p = pt(c[0], c[1], c[2], c[3]);
    if (rng_.coin()) {  // a point on an edge: free one coordinate between its bounds
      const int k = rng_.index(3);
      const double f = u(-1, 1);
      T* cc[3] = {&p.x, &p.y, &p.z};
      if (vol_.kind == Volume::parallel) *cc[k] = v<T>(k == 2 ? (f - 1) / 2 : f);
      else if (vol_.kind == Volume::homogeneous) *cc[k] = v<T>(f * c[3]);
      else if (k < 2) *cc[k] = v<T>(f * -c[2]);
    }
    if (vol_.kind == Volume::perspective) {  // exactly on the side planes
      if (std::fabs(d(p.x)) == std::fabs(d(p.z))) p.x = d(p.x) > 0 ? N::neg(p.z) : p.z;
      if (std::fabs(d(p.y)) == std::fabs(d(p.z))) p.y = d(p.y) > 0 ? N::neg(p.z) : p.z;
    }
    return p;
  }

  ClipVolume<T> vol_;
  Rng rng_;
  FloatFlags scratch_;
};

// Constraint margins g_k >= 0 of the volume at p (long double, exact inputs).
void margins(const ClipVolume<double>& vol, const long double p[4], std::vector<long double>& g) {
  const long double x = p[0], y = p[1], z = p[2], w = p[3], zm = vol.z_min;
  switch (vol.kind) {
    case Volume::parallel: g = {1 - y, 1 + y, 1 - x, 1 + x, z + 1, -z}; break;
    case Volume::perspective: g = {-z - y, y - z, -z - x, x - z, z + 1, zm - z}; break;
    case Volume::homogeneous: g = {w - y, w + y, w - x, w + x, w - z, w + z}; break;
  }
}

template <class T>
struct Summary {
  int by_status[6] = {};
  int in_band = 0;
  int snaps = 0;
  double max_line_err = 0;  // distance / (eps * S + tiny)
  double max_near_err = 0;  // distance / (eps * S_near + tiny), one endpoint inside
  int per_gen_band[kGenCount] = {};
  int on_face_drawn_required = 0;
  int per_gen_drawn[kGenCount] = {};
  int per_gen_clipped[kGenCount] = {};
};

template <class T>
void check_segment(const ClipVolume<T>& vol, const Vec4<T>& p0, const Vec4<T>& p1, Gen gen, int face,
                   Summary<T>& sum) {
  using N = NumberFormat<T>;
  using P = Precision<T>;
  FloatFlags f1, f2;
  const ClipResult<T> r = clip_line(p0, p1, vol, f1);
  const ClipResult<T> again = clip_line(p0, p1, vol, f2);
  ASSERT_EQ(again.status, r.status);
  ASSERT_TRUE(same_bits(again.p0, r.p0) && same_bits(again.p1, r.p1));
  ASSERT_EQ(again.planes_clipped, r.planes_clipped);
  ASSERT_EQ(f1, f2) << "flags are deterministic";

  RecordingGeometry<T> rec{{vol}};
  FloatFlags f3;
  const auto o = detail::cohen_sutherland(rec, p0, p1, f3);
  ASSERT_EQ(o.status, r.status);
  sum.snaps += rec.snaps;

  ++sum.by_status[static_cast<int>(r.status)];
  const int g = static_cast<int>(gen);
  const bool drawn = is_drawn(r.status);
  if (drawn) ++sum.per_gen_drawn[g];
  if (r.status == ClipStatus::clipped) ++sum.per_gen_clipped[g];

  const T c0[4] = {p0.x, p0.y, p0.z, p0.w}, c1[4] = {p1.x, p1.y, p1.z, p1.w};
  bool finite = true;
  for (int i = 0; i < 4; ++i) finite = finite && N::is_finite(c0[i]) && N::is_finite(c1[i]);
  if (!finite) {
    ASSERT_EQ(r.status, ClipStatus::rejected_non_finite);
    return;
  }
  ASSERT_NE(r.status, ClipStatus::rejected_non_finite);

  FloatFlags ff;
  const std::uint8_t oc0 = outcode(p0, vol, ff), oc1 = outcode(p1, vol, ff);
  ASSERT_EQ(r.outcode0, oc0);
  ASSERT_EQ(r.outcode1, oc1);
  ASSERT_LE(r.planes_clipped, popcount(oc0 | oc1));
  ASSERT_LE(r.planes_clipped, kPlaneCount);
  ASSERT_EQ(r.status == ClipStatus::rejected_outside, (oc0 & oc1) != 0);
  ASSERT_EQ(r.status == ClipStatus::accepted, (oc0 | oc1) == 0);
  if (r.status == ClipStatus::accepted) {
    ASSERT_TRUE(same_bits(r.p0, p0) && same_bits(r.p1, p1));
    ASSERT_EQ(r.planes_clipped, 0);
  }

  // Long-double view of the inputs.
  long double a[4], b[4];
  long double s = 0;
  for (int i = 0; i < 4; ++i) {
    a[i] = d(c0[i]);
    b[i] = d(c1[i]);
    s = std::max({s, std::fabs(a[i]), std::fabs(b[i])});
  }
  const bool homogeneous = vol.kind == Volume::homogeneous;
  if (!homogeneous) s = std::max({std::fabs(a[0]), std::fabs(a[1]), std::fabs(a[2]), std::fabs(b[0]),
                                  std::fabs(b[1]), std::fabs(b[2])});
  const long double unit = P::eps * s + P::tiny;
  const long double tol = kTol * unit;

  if (r.status == ClipStatus::rejected_overflow) {
    ASSERT_GT(4 * s * (1 + 8 * P::eps), P::max) << "overflow only near the format's range";
    return;
  }

  if (drawn) {
    ASSERT_EQ(outcode(r.p0, vol, ff), 0);
    ASSERT_EQ(outcode(r.p1, vol, ff), 0);
    const Vec4<T>* out[2] = {&r.p0, &r.p1};
    const Vec4<T>* in[2] = {&p0, &p1};
    const std::uint8_t oc[2] = {oc0, oc1};
    const int n = homogeneous ? 4 : 3;
    for (int e = 0; e < 2; ++e) {
      const Vec4<T>& q = *out[e];
      ASSERT_TRUE(N::is_finite(q.x) && N::is_finite(q.y) && N::is_finite(q.z) && N::is_finite(q.w));
      if (oc[e] == 0) {
        ASSERT_TRUE(same_bits(q, *in[e])) << "an inside endpoint is kept";
        continue;
      }
      if (!homogeneous) {
        ASSERT_EQ(bits_of(q.w), bits_of(in[e]->w)) << "w passes through";
      }
      const long double x[4] = {d(q.x), d(q.y), d(q.z), d(q.w)};
      const long double dist = line_distance(x, a, b, n);
      const long double box = box_distance(x, a, b, n);
      sum.max_line_err = std::max(sum.max_line_err, static_cast<double>(dist / unit));
      ASSERT_LE(dist, tol) << "clipped endpoint " << e << " off the line";
      if (oc[1 - e] == 0) {
        // From an inside endpoint the error scales with the inside end and
        // the clipped point, not with how far away the outside end was.
        long double near = 0;
        for (int i = 0; i < n; ++i) near = std::max({near, std::fabs(x[i]), std::fabs(e == 0 ? b[i] : a[i])});
        const long double near_unit = P::eps * near + P::tiny;
        sum.max_near_err = std::max(sum.max_near_err, static_cast<double>(dist / near_unit));
        ASSERT_LE(dist, kTol * near_unit) << "clipped endpoint " << e << " off the line (near scale)";
      }
      ASSERT_LE(box, tol) << "clipped endpoint " << e << " beyond the segment";
    }
  }

  // Reference: does the segment meet the volume?
  const ClipVolume<double> vd{vol.kind, d(vol.z_min)};
  std::vector<long double> ga, gb;
  margins(vd, a, ga);
  margins(vd, b, gb);
  const long double depth_ = depth(ga, gb);
  const long double band = 2 * tol;
  if (std::fabs(depth_) <= band) {
    ++sum.in_band;
    ++sum.per_gen_band[g];
  } else if (depth_ > band) {
    ASSERT_TRUE(drawn) << "meets the volume by " << static_cast<double>(depth_) << " but "
                       << reason_name(r.status);
  } else {
    ASSERT_FALSE(drawn) << "misses the volume by " << static_cast<double>(-depth_) << " but drawn";
  }
  if (face >= 0) {
    // Lying exactly on a face: drawn if it crosses the face's interior.
    ga.erase(ga.begin() + face);
    gb.erase(gb.begin() + face);
    if (depth(ga, gb) > band) {
      ++sum.on_face_drawn_required;
      ASSERT_TRUE(drawn) << "lies across face " << plane_name(static_cast<Plane>(face)) << " but "
                         << reason_name(r.status);
    }
  }
}

template <class T>
void run_property(const ClipVolume<T>& vol, const char* name, std::uint64_t seed, int per_gen) {
  Generator<T> gen(vol, seed);
  Summary<T> sum;
  for (int g = 0; g < kGenCount; ++g) {
    for (int n = 0; n < per_gen; ++n) {
      Vec4<T> p0, p1;
      gen.make(static_cast<Gen>(g), p0, p1);
      SCOPED_TRACE(::testing::Message() << kGenNames[g] << " #" << n << ": (" << d(p0.x) << ", " << d(p0.y)
                                        << ", " << d(p0.z) << ", " << d(p0.w) << ") - (" << d(p1.x) << ", "
                                        << d(p1.y) << ", " << d(p1.z) << ", " << d(p1.w) << ")");
      check_segment(vol, p0, p1, static_cast<Gen>(g), gen.face, sum);
      if (::testing::Test::HasFatalFailure()) return;
    }
  }
  std::printf("[ %-7s %-12s] acc %5d clip %5d out %5d nonfin %4d away %4d ovf %3d | band %4d snaps %3d | "
              "max line err %.2f eps*S\n",
              std::string(NumberFormat<T>::name).c_str(), name, sum.by_status[0], sum.by_status[1], sum.by_status[2],
              sum.by_status[3], sum.by_status[4], sum.by_status[5], sum.in_band, sum.snaps, sum.max_line_err);
  if (std::getenv("GFX_CLIPPER_VERBOSE")) {
    for (int g = 0; g < kGenCount; ++g) std::printf("  %-12s band %d\n", kGenNames[g], sum.per_gen_band[g]);
    std::printf("  max near err %.2f, across a face %d\n", sum.max_near_err, sum.on_face_drawn_required);
  }
  // Every family yields drawn segments, and the clipping families clipped ones.
  for (int g = 0; g < kGenCount; ++g) {
    const auto gg = static_cast<Gen>(g);
    if (gg == Gen::non_finite) continue;
    if (gg == Gen::tiny && vol.kind == Volume::perspective) continue;  // mostly in front of z_min
    EXPECT_GT(sum.per_gen_drawn[g], 0) << kGenNames[g];
    if (gg != Gen::degenerate && gg != Gen::tiny) {
      EXPECT_GT(sum.per_gen_clipped[g], 0) << kGenNames[g];
    }
  }
  EXPECT_GT(sum.by_status[static_cast<int>(ClipStatus::rejected_clipped_away)], 0);
  EXPECT_GT(sum.on_face_drawn_required, per_gen / 20) << "segments across a face";
  EXPECT_EQ(sum.by_status[static_cast<int>(ClipStatus::rejected_non_finite)], per_gen);
}

constexpr int kPerGen = 800;

template <class T>
class ClipLineProperty : public ::testing::Test {};
TYPED_TEST_SUITE(ClipLineProperty, Formats, FormatNames);

TYPED_TEST(ClipLineProperty, Parallel) { run_property(parallel_volume<TypeParam>(), "parallel", 101, kPerGen); }
TYPED_TEST(ClipLineProperty, Perspective) {
  run_property(perspective_volume<TypeParam>(v<TypeParam>(-0.125)), "persp -1/8", 202, kPerGen);
}
TYPED_TEST(ClipLineProperty, PerspectiveInexactNear) {
  run_property(perspective_volume<TypeParam>(v<TypeParam>(-0.01)), "persp -0.01", 303, kPerGen);
}
TYPED_TEST(ClipLineProperty, PerspectiveApex) {
  run_property(perspective_volume<TypeParam>(v<TypeParam>(0)), "persp 0", 404, kPerGen);
}
TYPED_TEST(ClipLineProperty, Homogeneous) {
  run_property(homogeneous_volume<TypeParam>(), "homogeneous", 505, kPerGen);
}

}  // namespace
}  // namespace gfx::clipper::test
