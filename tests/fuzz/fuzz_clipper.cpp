// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the clipper's guarantees (ip/clipper, clip_line.h and
// clip_line_2d.h) on fuzzed segments, in every number format and volume.
//
// Input: a header byte (number format, volume or 2D window), then fields of
// a selector byte + 8 value bytes for each coordinate (raw bits of T, small
// fixed-point values near the volume, or a table of extremes: +-0, +-1,
// float18's 65528 and 2^-14, the format's max, inf, NaN).
// Invariants (clip_line.h):
// - a NaN or infinite coordinate: rejected_non_finite, inputs returned;
// - both outcodes 0: accepted, inputs returned bit for bit;
// - outcodes sharing a bit: rejected_outside;
// - drawn (accepted, clipped) segments have outcode 0 at both ends (in T)
//   and finite coordinates; an endpoint that was inside is returned bit for
//   bit; in the parallel and perspective volumes w passes through;
// - rejections return the inputs; at most popcount(oc0 | oc1) plane
//   intersections (<= 6 in 3D, 4 in 2D); the call returns (libFuzzer's
//   -timeout catches a hang);
// - clipped points stay on the segment: each coordinate within the input
//   segment's range, widened by a few rounding steps of the format.
#include <algorithm>
#include <bitset>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "fuzz_check.h"
#include "gfx/clipper/clip_line.h"
#include "gfx/clipper/clip_line_2d.h"

namespace {

using gfx::clipper::ClipStatus;
using gfx::numeric::Float18;
using gfx::numeric::FloatFlags;
using gfx::numeric::NumberFormat;
using gfx::numeric::Vec4;

template <class T>
std::uint64_t bits(T v) {
  if constexpr (std::is_same_v<T, Float18>) {
    return v.bits();
  } else {
    std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t> u;
    std::memcpy(&u, &v, sizeof v);
    return u;
  }
}

template <class T>
T from_bits(std::uint64_t u) {
  if constexpr (std::is_same_v<T, Float18>) {
    return Float18::from_bits(static_cast<std::uint32_t>(u));
  } else {
    T v;
    std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t> w =
        static_cast<decltype(w)>(u);
    std::memcpy(&v, &w, sizeof v);
    return v;
  }
}

template <class T>
T value(gfx::fuzz::Bytes& in) {
  using N = NumberFormat<T>;
  const unsigned sel = in.byte() % 4;
  const std::uint64_t raw = in.take<std::uint64_t>();
  FloatFlags ignored;
  switch (sel) {
    case 0: return from_bits<T>(raw);
    case 1: return N::from_double(static_cast<std::int16_t>(raw) / 4096.0, ignored);  // [-8, 8)
    case 2: return N::from_double(static_cast<std::int8_t>(raw) / 64.0, ignored);     // [-2, 2)
    default: break;
  }
  static const double table[] = {0.0,
                                 -0.0,
                                 1.0,
                                 -1.0,
                                 65528.0,
                                 -65528.0,
                                 1.0 / 16384.0,
                                 -1.0 / 16384.0,
                                 static_cast<double>(std::numeric_limits<float>::max()),
                                 std::numeric_limits<double>::max(),
                                 std::numeric_limits<double>::infinity(),
                                 -std::numeric_limits<double>::infinity(),
                                 std::numeric_limits<double>::quiet_NaN(),
                                 0.5,
                                 -0.5,
                                 1e-30};
  return N::from_double(table[raw % (sizeof table / sizeof table[0])], ignored);
}

template <class T>
double d(T v) {
  return NumberFormat<T>::to_double(v);
}

// Widening of the segment's range allowed for rounding.
template <class T>
double slack(double magnitude) {
  if constexpr (std::is_same_v<T, Float18>) {
    return 16 * std::ldexp(1.0, -12) * magnitude + 16 * Float18::kMinNormal;
  } else {
    return 16 * static_cast<double>(std::numeric_limits<T>::epsilon()) * magnitude +
           16 * static_cast<double>(std::numeric_limits<T>::min());
  }
}

template <class T>
void within(const char* what, double c, double a, double b, double magnitude) {
  const double s = slack<T>(magnitude);
  FUZZ_CHECK(c >= std::min(a, b) - s && c <= std::max(a, b) + s, "{}: {} outside the segment's [{}, {}] ({})",
             what, c, std::min(a, b), std::max(a, b), NumberFormat<T>::name);
}

template <class T>
bool same(const Vec4<T>& a, const Vec4<T>& b) {
  return bits(a.x) == bits(b.x) && bits(a.y) == bits(b.y) && bits(a.z) == bits(b.z) && bits(a.w) == bits(b.w);
}

template <class T>
void fuzz_3d(gfx::fuzz::Bytes& in, unsigned volume) {
  using N = NumberFormat<T>;
  namespace c = gfx::clipper;
  Vec4<T> p[2];
  for (auto& q : p) q = {value<T>(in), value<T>(in), value<T>(in), value<T>(in)};
  c::ClipVolume<T> vol = volume == 0   ? c::parallel_volume<T>()
                         : volume == 1 ? c::perspective_volume<T>(value<T>(in))
                                       : c::homogeneous_volume<T>();
  FloatFlags f;
  if (!c::is_valid(vol)) vol.z_min = N::from_double(-0.1, f);

  const auto r = c::clip_line(p[0], p[1], vol, f);
  auto finite = [](const Vec4<T>& q) {
    return N::is_finite(q.x) && N::is_finite(q.y) && N::is_finite(q.z) && N::is_finite(q.w);
  };
  const bool all_finite = finite(p[0]) && finite(p[1]);
  FUZZ_CHECK((r.status == ClipStatus::rejected_non_finite) == !all_finite, "status {} for finite = {}",
             c::reason_name(r.status), all_finite);
  if (!all_finite) {
    FUZZ_CHECK(same(r.p0, p[0]) && same(r.p1, p[1]) && r.planes_clipped == 0, "non-finite input changed");
    return;
  }
  const std::uint8_t oc0 = c::outcode(p[0], vol, f), oc1 = c::outcode(p[1], vol, f);
  FUZZ_CHECK(r.outcode0 == oc0 && r.outcode1 == oc1, "initial outcodes {:#x} {:#x}, recomputed {:#x} {:#x}",
             r.outcode0, r.outcode1, oc0, oc1);
  FUZZ_CHECK((r.status == ClipStatus::accepted) == ((oc0 | oc1) == 0), "status {} with outcodes {:#x} {:#x}",
             c::reason_name(r.status), oc0, oc1);
  FUZZ_CHECK((r.status == ClipStatus::rejected_outside) == ((oc0 & oc1) != 0),
             "status {} with outcodes {:#x} {:#x}", c::reason_name(r.status), oc0, oc1);
  FUZZ_CHECK(r.planes_clipped >= 0 && static_cast<std::size_t>(r.planes_clipped) <= std::bitset<8>(oc0 | oc1).count(),
             "{} intersections for outcodes {:#x} {:#x}", r.planes_clipped, oc0, oc1);
  if (!c::is_drawn(r.status)) {
    FUZZ_CHECK(same(r.p0, p[0]) && same(r.p1, p[1]), "a rejection ({}) changed the points", c::reason_name(r.status));
    return;
  }
  const Vec4<T> out[2] = {r.p0, r.p1};
  const std::uint8_t ic[2] = {oc0, oc1};
  double magnitude = 0;
  for (const auto& q : p)
    for (T v : {q.x, q.y, q.z, q.w}) magnitude = std::max(magnitude, std::fabs(d(v)));
  for (int i = 0; i < 2; ++i) {
    FUZZ_CHECK(finite(out[i]), "drawn endpoint {} not finite", i);
    FUZZ_CHECK(c::outcode(out[i], vol, f) == 0, "drawn endpoint {} ({}, {}, {}, {}) has outcode {:#x} ({})", i,
               d(out[i].x), d(out[i].y), d(out[i].z), d(out[i].w), c::outcode(out[i], vol, f), N::name);
    if (ic[i] == 0) FUZZ_CHECK(same(out[i], p[i]), "endpoint {} was inside but moved", i);
    if (vol.kind != c::Volume::homogeneous)
      FUZZ_CHECK(bits(out[i].w) == bits(p[i].w), "endpoint {}: w changed outside homogeneous clipping", i);
    within<T>("x", d(out[i].x), d(p[0].x), d(p[1].x), magnitude);
    within<T>("y", d(out[i].y), d(p[0].y), d(p[1].y), magnitude);
    within<T>("z", d(out[i].z), d(p[0].z), d(p[1].z), magnitude);
    if (vol.kind == c::Volume::homogeneous) within<T>("w", d(out[i].w), d(p[0].w), d(p[1].w), magnitude);
  }
}

template <class T>
void fuzz_2d(gfx::fuzz::Bytes& in) {
  using N = NumberFormat<T>;
  namespace c = gfx::clipper;
  c::Vec2<T> p[2];
  for (auto& q : p) q = {value<T>(in), value<T>(in)};
  T wx[2] = {value<T>(in), value<T>(in)}, wy[2] = {value<T>(in), value<T>(in)};
  FloatFlags f;
  for (T* w : {wx, wy}) {
    if (!N::is_finite(w[0]) || !N::is_finite(w[1])) return;  // the window must be finite
    if (N::gt(w[0], w[1], f)) std::swap(w[0], w[1]);
  }
  const c::ClipWindow<T> win{wx[0], wy[0], wx[1], wy[1]};
  const auto r = c::clip_line_2d(p[0], p[1], win, f);
  auto finite = [](const c::Vec2<T>& q) { return N::is_finite(q.x) && N::is_finite(q.y); };
  auto same2 = [](const c::Vec2<T>& a, const c::Vec2<T>& b) { return bits(a.x) == bits(b.x) && bits(a.y) == bits(b.y); };
  const bool all_finite = finite(p[0]) && finite(p[1]);
  FUZZ_CHECK((r.status == ClipStatus::rejected_non_finite) == !all_finite, "2D status {} for finite = {}",
             c::reason_name(r.status), all_finite);
  if (!all_finite) return;
  const std::uint8_t oc0 = c::outcode_2d(p[0], win, f), oc1 = c::outcode_2d(p[1], win, f);
  FUZZ_CHECK((r.status == ClipStatus::accepted) == ((oc0 | oc1) == 0), "2D status {} with outcodes {:#x} {:#x}",
             c::reason_name(r.status), oc0, oc1);
  FUZZ_CHECK(r.planes_clipped <= 4, "2D: {} intersections", r.planes_clipped);
  if (!c::is_drawn(r.status)) {
    FUZZ_CHECK(same2(r.p0, p[0]) && same2(r.p1, p[1]), "a 2D rejection changed the points");
    return;
  }
  double magnitude = 0;
  for (const auto& q : p) magnitude = std::max({magnitude, std::fabs(d(q.x)), std::fabs(d(q.y))});
  const c::Vec2<T> out[2] = {r.p0, r.p1};
  const std::uint8_t ic[2] = {oc0, oc1};
  for (int i = 0; i < 2; ++i) {
    FUZZ_CHECK(c::outcode_2d(out[i], win, f) == 0, "2D drawn endpoint {} ({}, {}) outside the window ({})", i,
               d(out[i].x), d(out[i].y), N::name);
    if (ic[i] == 0) FUZZ_CHECK(same2(out[i], p[i]), "2D endpoint {} was inside but moved", i);
    within<T>("2D x", d(out[i].x), d(p[0].x), d(p[1].x), magnitude);
    within<T>("2D y", d(out[i].y), d(p[0].y), d(p[1].y), magnitude);
  }
}

template <class T>
void fuzz_format(gfx::fuzz::Bytes& in, unsigned shape) {
  if (shape < 3) fuzz_3d<T>(in, shape);
  else fuzz_2d<T>(in);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gfx::fuzz::Bytes in(data, size);
  const unsigned header = in.byte();
  const unsigned shape = header % 4;  // parallel, perspective, homogeneous, 2D window
  switch ((header / 4) % 3) {
    case 0: fuzz_format<Float18>(in, shape); break;
    case 1: fuzz_format<float>(in, shape); break;
    default: fuzz_format<double>(in, shape); break;
  }
  return 0;
}
