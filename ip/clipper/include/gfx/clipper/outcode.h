// SPDX-License-Identifier: Apache-2.0
// Outcodes of the clipping unit (thesis section 3.2, Tables 3.1 and 3.2):
// six bits that say on which side of each plane of the clip volume a vertex
// lies. A vertex exactly on a plane is inside it (the tables test strict
// inequalities).
//
// Bit numbers follow the tables' "First Bit" .. "Sixth Bit" as bit 0 .. bit 5:
//
//   bit  name     parallel (Table 3.1)  perspective (Table 3.2)  homogeneous
//   0    above    y > 1                 y > -z                   y > w
//   1    below    y < -1                y < z                    y < -w
//   2    right    x > 1                 x > -z                   x > w
//   3    left     x < -1                x < z                    x < -w
//   4    behind   z < -1                z < -1                   z > w   (far)
//   5    front    z > 0                 z > z_min                z < -w  (near)
//
// The parallel and perspective volumes are Foley and van Dam's canonical view
// volumes (camera looking down -z, far plane at z = -1). Homogeneous clip
// space follows OpenGL (after the projection matrix, before the divide by w):
// z = -w is the near plane and z = +w the far plane, so "behind" (beyond the
// far plane) is z > w and "in front" (nearer than the near plane) is z < -w.
//
// The thesis's RTL (Fig. 4.7) numbers the bits the other way round, as in its
// 2D text ("bit 1 for left"): its outcode[5:0] = 000001 for x below x_min is
// our bit 3, kLeft = 0b001000.
//
// Every comparison is evaluated (as the parallel compare cores do) through
// NumberFormat<T>, so the flags count the same events in every run. A NaN
// coordinate sets no bit (every ordered comparison with NaN is false, and
// raises `invalid`); clip_line rejects non-finite vertices before this.
// w is not looked at for the parallel and perspective volumes. In float18
// the six comparisons are made on order keys (see outcode_float18 below):
// the same bits and flags, at a fraction of the cost.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <type_traits>

#include "gfx/clipper/outcode_lanes.h"
#include "gfx/numeric/number_format.h"
#include "gfx/numeric/vec4.h"

namespace gfx::clipper {

using numeric::FloatFlags;
using numeric::NumberFormat;
using numeric::Vec4;

enum class Plane : std::uint8_t { above = 0, below = 1, right = 2, left = 3, behind = 4, front = 5 };
inline constexpr int kPlaneCount = 6;

inline constexpr std::uint8_t kAbove = 1u << 0;
inline constexpr std::uint8_t kBelow = 1u << 1;
inline constexpr std::uint8_t kRight = 1u << 2;
inline constexpr std::uint8_t kLeft = 1u << 3;
inline constexpr std::uint8_t kBehind = 1u << 4;
inline constexpr std::uint8_t kFront = 1u << 5;

constexpr std::uint8_t plane_bit(Plane p) { return static_cast<std::uint8_t>(1u << static_cast<unsigned>(p)); }

constexpr std::string_view plane_name(Plane p) {
  switch (p) {
    case Plane::above: return "above";
    case Plane::below: return "below";
    case Plane::right: return "right";
    case Plane::left: return "left";
    case Plane::behind: return "behind";
    case Plane::front: return "front";
  }
  return "?";
}

enum class Volume { parallel, perspective, homogeneous };

// z_min is the perspective volume's near plane, in (-1, 0]; the other two
// volumes ignore it.
template <class T>
struct ClipVolume {
  Volume kind;
  T z_min;
};

template <class T>
ClipVolume<T> parallel_volume() {
  return {Volume::parallel, NumberFormat<T>::zero()};
}
template <class T>
ClipVolume<T> perspective_volume(T z_min) {
  return {Volume::perspective, z_min};
}
template <class T>
ClipVolume<T> homogeneous_volume() {
  return {Volume::homogeneous, NumberFormat<T>::zero()};
}

// The perspective volume needs -1 < z_min <= 0 (a front plane in front of the
// back plane, not behind the eye); the others are always valid.
template <class T>
bool is_valid(const ClipVolume<T>& v) {
  using N = NumberFormat<T>;
  if (v.kind != Volume::perspective) return true;
  FloatFlags ignored;
  return N::gt(v.z_min, N::neg(N::one()), ignored) && N::le(v.z_min, N::zero(), ignored);
}

namespace detail {

// The outcode as the tables write it, one NumberFormat<T> comparison a bit:
// outcode() in float32 and double, and the reference its float18 form is
// tested against.
template <class T>
std::uint8_t outcode_by_compares(const Vec4<T>& p, const ClipVolume<T>& v, FloatFlags& f) {
  using N = NumberFormat<T>;
  const T one = N::one();
  const T minus_one = N::neg(one);
  bool above = false, below = false, right = false, left = false, behind = false, front = false;
  switch (v.kind) {
    case Volume::parallel:
      above = N::gt(p.y, one, f);
      below = N::lt(p.y, minus_one, f);
      right = N::gt(p.x, one, f);
      left = N::lt(p.x, minus_one, f);
      behind = N::lt(p.z, minus_one, f);
      front = N::gt(p.z, N::zero(), f);
      break;
    case Volume::perspective: {
      const T minus_z = N::neg(p.z);
      above = N::gt(p.y, minus_z, f);
      below = N::lt(p.y, p.z, f);
      right = N::gt(p.x, minus_z, f);
      left = N::lt(p.x, p.z, f);
      behind = N::lt(p.z, minus_one, f);
      front = N::gt(p.z, v.z_min, f);
      break;
    }
    case Volume::homogeneous: {
      const T minus_w = N::neg(p.w);
      above = N::gt(p.y, p.w, f);
      below = N::lt(p.y, minus_w, f);
      right = N::gt(p.x, p.w, f);
      left = N::lt(p.x, minus_w, f);
      behind = N::gt(p.z, p.w, f);
      front = N::lt(p.z, minus_w, f);
      break;
    }
  }
  return static_cast<std::uint8_t>((above ? kAbove : 0) | (below ? kBelow : 0) | (right ? kRight : 0) |
                                   (left ? kLeft : 0) | (behind ? kBehind : 0) | (front ? kFront : 0));
}

// The six comparisons of one volume on float18 order keys (numeric::detail::
// order_key: integers in the order of the values, +0 and -0 and every
// exponent-0 encoding 0), without a branch. The key of neg(a) is minus the
// key of a, so -z and -w need no encoding; 1 is kOne's key.
template <Volume K>
std::uint8_t outcode_of_keys(int x, int y, int z, int w, int z_min) {
  constexpr int one = static_cast<int>(numeric::Float18::kOne);
  int top = one, bottom = -one;
  if constexpr (K == Volume::perspective) top = -z, bottom = z;
  if constexpr (K == Volume::homogeneous) top = w, bottom = -w;
  unsigned c = (y > top ? kAbove : 0u) | (y < bottom ? kBelow : 0u) | (x > top ? kRight : 0u) |
               (x < bottom ? kLeft : 0u);
  if constexpr (K == Volume::homogeneous) c |= (z > w ? kBehind : 0u) | (z < -w ? kFront : 0u);
  else c |= (z < -one ? kBehind : 0u) | (z > (K == Volume::parallel ? 0 : z_min) ? kFront : 0u);
  return static_cast<std::uint8_t>(c);
}

// float18 outcode(): with no NaN among x, y, z, w and z_min, each of the six
// comparisons is a comparison of order keys (numeric::compare) and none
// raises a flag, so the keys give outcode_by_compares' bits and flags; four
// lanes at once where there are vector extensions (outcode_lanes.h). A
// vertex with a NaN (rare: clip_line rejects it before any outcode) takes
// outcode_by_compares itself, which counts one `invalid` per comparison
// with a NaN operand.
inline std::uint8_t outcode_float18(const Vec4<numeric::Float18>& p, const ClipVolume<numeric::Float18>& v,
                                    FloatFlags& f) {
  using numeric::detail::order_key;
  if (!v.z_min.is_nan()) {
#ifdef GFX_CLIPPER_HAS_LANES
    unsigned c = 0;
    switch (v.kind) {
      case Volume::parallel: c = outcode_float18_lanes<0>(p, 0); break;
      case Volume::perspective: c = outcode_float18_lanes<1>(p, order_key(v.z_min)); break;
      case Volume::homogeneous: c = outcode_float18_lanes<2>(p, 0); break;
    }
    if (c < 0x80) return static_cast<std::uint8_t>(c);
#else
    if (!p.x.is_nan() && !p.y.is_nan() && !p.z.is_nan() && !p.w.is_nan()) {
      const int x = order_key(p.x), y = order_key(p.y), z = order_key(p.z), w = order_key(p.w);
      switch (v.kind) {
        case Volume::parallel: return outcode_of_keys<Volume::parallel>(x, y, z, w, 0);
        case Volume::perspective: return outcode_of_keys<Volume::perspective>(x, y, z, w, order_key(v.z_min));
        case Volume::homogeneous: return outcode_of_keys<Volume::homogeneous>(x, y, z, w, 0);
      }
    }
#endif
  }
  return outcode_by_compares(p, v, f);
}

}  // namespace detail

template <class T>
std::uint8_t outcode(const Vec4<T>& p, const ClipVolume<T>& v, FloatFlags& f) {
  if constexpr (std::is_same_v<T, numeric::Float18>) return detail::outcode_float18(p, v, f);
  else return detail::outcode_by_compares(p, v, f);
}

// clip_line's first step on a line's endpoints: false when a coordinate of
// either is NaN or infinite (nothing compared, no flag), else true with
// their outcode()s in oc. float18: both at once on order keys
// (outcode_lanes.h), which for finite vertices give outcode()'s bits and,
// as outcode() raises no flag for them, no flag.
template <class T>
bool outcodes_if_finite(const Vec4<T>& p0, const Vec4<T>& p1, const ClipVolume<T>& v, std::uint8_t oc[2],
                        FloatFlags& f) {
  using N = NumberFormat<T>;
#ifdef GFX_CLIPPER_HAS_LANES
  if constexpr (std::is_same_v<T, numeric::Float18>) {
    if (!v.z_min.is_nan()) {
      unsigned c = 0;
      switch (v.kind) {
        case Volume::parallel: c = detail::outcodes_float18_lanes<0>(p0, p1, 0); break;
        case Volume::perspective:
          c = detail::outcodes_float18_lanes<1>(p0, p1, numeric::detail::order_key(v.z_min));
          break;
        case Volume::homogeneous: c = detail::outcodes_float18_lanes<2>(p0, p1, 0); break;
      }
      if (c & 0x8080u) return false;
      oc[0] = static_cast<std::uint8_t>(c);
      oc[1] = static_cast<std::uint8_t>(c >> 8);
      return true;
    }
  }
#endif
  const auto finite = [](const Vec4<T>& p) {
    return N::is_finite(p.x) && N::is_finite(p.y) && N::is_finite(p.z) && N::is_finite(p.w);
  };
  if (!finite(p0) || !finite(p1)) return false;
  oc[0] = outcode(p0, v, f);
  oc[1] = outcode(p1, v, f);
  return true;
}

// Batch form: the outcodes of n vertices given as columns, into code[0 .. n).
// A vertex with a NaN or infinite x, y, z or w gets kNonFiniteCode (bit 7,
// beside the plane bits) instead: clip_line rejects such a line before it
// compares anything. For the others, every comparison is done on the exact
// double values (float18, float32 and double values are all doubles exactly,
// -0 == +0, neg is exact), or in float18 on the order keys outcode() itself
// compares, so the bits are outcode()'s; and as no NaN is compared, outcode()
// would raise no flag for them either.
inline constexpr std::uint8_t kNonFiniteCode = 0x80;
static_assert(kAbove == 1 && kBelow == 2 && kRight == 4 && kLeft == 8 && kBehind == 16 && kFront == 32 &&
                  kNonFiniteCode == 0x80,
              "outcode_lanes.h writes these bits as numbers");

namespace detail {

// outcodes() for one kind of volume, without branches in the loop: every
// comparison is evaluated (one that involves a NaN is false), and a
// non-finite vertex's bits are then replaced by kNonFiniteCode.
template <Volume K, class T>
void outcodes_of(const T* x, const T* y, const T* z, const T* w, std::size_t n, double z_min, std::uint8_t* code) {
  using N = NumberFormat<T>;
  constexpr double kMax = 1.7976931348623157e308;  // |v| <= kMax: finite (false for NaN)
  for (std::size_t i = 0; i < n; ++i) {
    const double px = N::to_double(x[i]), py = N::to_double(y[i]), pz = N::to_double(z[i]), pw = N::to_double(w[i]);
    const bool finite = (std::fabs(px) <= kMax) & (std::fabs(py) <= kMax) & (std::fabs(pz) <= kMax) &
                        (std::fabs(pw) <= kMax);
    double top = 1, bottom = -1;  // parallel: x, y in [-1, 1], z in [-1, 0]
    if constexpr (K == Volume::perspective) top = -pz, bottom = pz;  // |x|, |y| <= -z, -1 <= z <= z_min
    if constexpr (K == Volume::homogeneous) top = pw, bottom = -pw;  // |x|, |y|, |z| <= w
    unsigned c = (py > top ? kAbove : 0u) | (py < bottom ? kBelow : 0u) | (px > top ? kRight : 0u) |
                 (px < bottom ? kLeft : 0u);
    if constexpr (K == Volume::homogeneous) c |= (pz > pw ? kBehind : 0u) | (pz < -pw ? kFront : 0u);
    else c |= (pz < -1.0 ? kBehind : 0u) | (pz > (K == Volume::parallel ? 0.0 : z_min) ? kFront : 0u);
    code[i] = static_cast<std::uint8_t>(finite ? c : kNonFiniteCode);
  }
}

// outcodes() in float18 on order keys (outcode_of_keys), z_min not a NaN:
// an exponent of 31 (infinity or NaN) in x, y, z or w gives kNonFiniteCode.
template <Volume K>
void outcodes_of_float18(const numeric::Float18* x, const numeric::Float18* y, const numeric::Float18* z,
                         const numeric::Float18* w, std::size_t n, int z_min, std::uint8_t* code) {
  using numeric::detail::order_key;
  constexpr std::uint32_t kE = numeric::Float18::kExponentMask;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t e = std::max({x[i].bits() & kE, y[i].bits() & kE, z[i].bits() & kE, w[i].bits() & kE});
    const std::uint8_t c =
        outcode_of_keys<K>(order_key(x[i]), order_key(y[i]), order_key(z[i]), order_key(w[i]), z_min);
    code[i] = e != kE ? c : kNonFiniteCode;
  }
}

}  // namespace detail

template <class T>
void outcodes(const T* x, const T* y, const T* z, const T* w, std::size_t n, const ClipVolume<T>& v,
              std::uint8_t* code) {
  const double z_min = NumberFormat<T>::to_double(v.z_min);
#ifdef GFX_CLIPPER_HAS_LANES
  if constexpr (std::is_same_v<T, float>) {  // four at a time (outcode_lanes.h), the rest below
    std::size_t done = 0;
    switch (v.kind) {
      case Volume::parallel: done = detail::outcodes_float4<0>(x, y, z, w, n, v.z_min, code); break;
      case Volume::perspective: done = detail::outcodes_float4<1>(x, y, z, w, n, v.z_min, code); break;
      case Volume::homogeneous: done = detail::outcodes_float4<2>(x, y, z, w, n, v.z_min, code); break;
    }
    x += done, y += done, z += done, w += done, code += done, n -= done;
  }
#endif
  if constexpr (std::is_same_v<T, numeric::Float18>) {
    if (!v.z_min.is_nan()) {  // (a NaN z_min compares false: the double loop below)
      const int z_key = numeric::detail::order_key(v.z_min);
      using detail::outcodes_of_float18;
      switch (v.kind) {
        case Volume::parallel: outcodes_of_float18<Volume::parallel>(x, y, z, w, n, z_key, code); break;
        case Volume::perspective: outcodes_of_float18<Volume::perspective>(x, y, z, w, n, z_key, code); break;
        case Volume::homogeneous: outcodes_of_float18<Volume::homogeneous>(x, y, z, w, n, z_key, code); break;
      }
      return;
    }
  }
  switch (v.kind) {
    case Volume::parallel: detail::outcodes_of<Volume::parallel>(x, y, z, w, n, z_min, code); break;
    case Volume::perspective: detail::outcodes_of<Volume::perspective>(x, y, z, w, n, z_min, code); break;
    case Volume::homogeneous: detail::outcodes_of<Volume::homogeneous>(x, y, z, w, n, z_min, code); break;
  }
}

}  // namespace gfx::clipper
