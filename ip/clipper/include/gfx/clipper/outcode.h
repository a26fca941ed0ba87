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
// w is not looked at for the parallel and perspective volumes.
#pragma once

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

template <class T>
std::uint8_t outcode(const Vec4<T>& p, const ClipVolume<T>& v, FloatFlags& f) {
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

// Batch form: the outcodes of n vertices given as columns, into code[0 .. n).
// A vertex with a NaN or infinite x, y, z or w gets kNonFiniteCode (bit 7,
// beside the plane bits) instead: clip_line rejects such a line before it
// compares anything. For the others, every comparison is done on the exact
// double values (float18, float32 and double values are all doubles exactly,
// -0 == +0, neg is exact), so the bits are outcode()'s; and as no NaN is
// compared, outcode() would raise no flag for them either.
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
  switch (v.kind) {
    case Volume::parallel: detail::outcodes_of<Volume::parallel>(x, y, z, w, n, z_min, code); break;
    case Volume::perspective: detail::outcodes_of<Volume::perspective>(x, y, z, w, n, z_min, code); break;
    case Volume::homogeneous: detail::outcodes_of<Volume::homogeneous>(x, y, z, w, n, z_min, code); break;
  }
}

}  // namespace gfx::clipper
