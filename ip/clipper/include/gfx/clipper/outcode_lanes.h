// SPDX-License-Identifier: Apache-2.0
// The float32 batch outcodes four vertices at a time, and the float18
// outcode of one vertex on its four coordinates at once, in GCC/Clang vector
// extensions (SSE2 on every x86-64, NEON on AArch64, scalar code elsewhere;
// no CPU dispatch). The same comparisons as outcode.h's scalar loop, on the
// floats themselves: a float compares with a float exactly as their doubles
// do, and -z, -w are exact, so every bit is the same (outcode_test checks
// both against outcode()). kNonFiniteCode is outcode.h's. float18: the
// order keys of outcode.h's outcode_of_keys (outcode_float18_test checks it
// against the comparisons of the tables).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "gfx/numeric/float18.h"
#include "gfx/numeric/vec4.h"

namespace gfx::clipper::detail {

#if defined(__GNUC__)
#define GFX_CLIPPER_HAS_LANES 1

using F4 = float __attribute__((vector_size(16)));
using I4 = std::int32_t __attribute__((vector_size(16)));

inline F4 load4(const float* p) {
  F4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// Outcodes of vertices 0 .. 4 * (n / 4); returns how many were done. Bits
// as outcode.h's kAbove .. kFront (1, 2, 4, 8, 16, 32), kNonFiniteCode
// 0x80 for a vertex with a NaN or infinite coordinate. K: 0 parallel,
// 1 perspective, 2 homogeneous.
template <int K>
std::size_t outcodes_float4(const float* x, const float* y, const float* z, const float* w, std::size_t n,
                            float z_min, std::uint8_t* code) {
  const I4 abs_mask = {0x7FFFFFFF, 0x7FFFFFFF, 0x7FFFFFFF, 0x7FFFFFFF};
  const F4 max_finite = {3.40282347e38f, 3.40282347e38f, 3.40282347e38f, 3.40282347e38f};
  const F4 one = {1, 1, 1, 1};
  const F4 front_plane = K == 1 ? F4{z_min, z_min, z_min, z_min} : F4{0, 0, 0, 0};
  auto bit = [](I4 m, std::int32_t b) { return m & b; };  // a comparison's lanes are -1 or 0
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    const F4 px = load4(x + i), py = load4(y + i), pz = load4(z + i), pw = load4(w + i);
    auto finite = [&](F4 v) { return reinterpret_cast<F4>(reinterpret_cast<I4>(v) & abs_mask) <= max_finite; };
    const I4 fin = finite(px) & finite(py) & finite(pz) & finite(pw);
    F4 top = one, bottom = -one;
    if constexpr (K == 1) top = -pz, bottom = pz;
    if constexpr (K == 2) top = pw, bottom = -pw;
    I4 c = bit(py > top, 1) | bit(py < bottom, 2) | bit(px > top, 4) | bit(px < bottom, 8);
    if constexpr (K == 2) c |= bit(pz > pw, 16) | bit(pz < -pw, 32);
    else c |= bit(pz < -one, 16) | bit(pz > front_plane, 32);
    c = (c & fin) | (~fin & 0x80);
    for (int j = 0; j < 4; ++j) code[i + j] = static_cast<std::uint8_t>(c[j]);
  }
  return i;
}

#if defined(__clang__)
#define GFX_CLIPPER_SHUFFLE(a, b, ...) __builtin_shufflevector(a, b, __VA_ARGS__)
#else
#define GFX_CLIPPER_SHUFFLE(a, b, ...) __builtin_shuffle(a, b, I4{__VA_ARGS__})
#endif

// The float18 outcode of p (K as above), the six comparisons in two vector
// comparisons of order keys (numeric::detail::order_key: the magnitude bits,
// 0 for exponent 0, negated for a negative sign; -a has key -key(a)):
//   lanes        y       x       z
//   lhs > top    above   right   front (z > z_min or 0) | behind (z > w)
//   lhs < bottom below   left    behind (z < -1)       | front (z < -w)
// as bits spread over the lanes, with 0x80 in the lane of a coordinate whose
// magnitude bits are above `marked` (kInfinity: a NaN, whose comparisons the
// keys do not give; kInfinity - 1: NaN or infinite). z_min_key: the
// perspective volume's z_min's key (not a NaN).
// (Inline always: GCC otherwise calls it twice for a line's endpoints.)
template <int K>
__attribute__((always_inline)) inline I4 outcode_float18_spread(const numeric::Vec4<numeric::Float18>& p, int z_min_key, std::int32_t marked) {
  using U4 = std::uint32_t __attribute__((vector_size(16)));
  static_assert(sizeof p == sizeof(U4) && std::is_trivially_copyable_v<numeric::Vec4<numeric::Float18>>);
  constexpr std::int32_t one = numeric::Float18::kOne;  // the key of 1
  U4 b;
  std::memcpy(&b, &p, sizeof b);
  const I4 mag = reinterpret_cast<I4>(b & 0x1FFFFu);
  const I4 sign = reinterpret_cast<I4>(b << 14) >> 31;  // bit 17 spread: 0 or -1
  const I4 m = mag & reinterpret_cast<I4>((b & numeric::Float18::kExponentMask) != 0u);
  const I4 key = (m ^ sign) - sign;  // x, y, z, w
  const I4 lhs = GFX_CLIPPER_SHUFFLE(key, key, 1, 0, 2, 2);
  I4 top, bottom, bits_top, bits_bottom;
  if constexpr (K == 0) {
    top = I4{one, one, 0, 0}, bottom = I4{-one, -one, -one, 0};
  } else if constexpr (K == 1) {
    const I4 front = {z_min_key, z_min_key, z_min_key, z_min_key}, behind = {-one, -one, -one, -one};
    top = GFX_CLIPPER_SHUFFLE(-key, front, 2, 2, 4, 4);
    bottom = GFX_CLIPPER_SHUFFLE(key, behind, 2, 2, 4, 4);
  } else {
    top = GFX_CLIPPER_SHUFFLE(key, key, 3, 3, 3, 3);
    bottom = -top;
  }
  if constexpr (K == 2) bits_top = I4{1, 4, 16, 0}, bits_bottom = I4{2, 8, 32, 0};
  else bits_top = I4{1, 4, 32, 0}, bits_bottom = I4{2, 8, 16, 0};
  return ((lhs > top) & bits_top) | ((lhs < bottom) & bits_bottom) | ((mag > marked) & 0x80);
}

inline unsigned or_of_lanes(I4 c) {
  c |= GFX_CLIPPER_SHUFFLE(c, c, 2, 3, 0, 1);
  c |= GFX_CLIPPER_SHUFFLE(c, c, 1, 0, 3, 2);
  return static_cast<unsigned>(c[0]);
}

// p's outcode, or bit 0x80 set when x, y, z or w is a NaN (the caller then
// compares one by one).
template <int K>
unsigned outcode_float18_lanes(const numeric::Vec4<numeric::Float18>& p, int z_min_key) {
  return or_of_lanes(outcode_float18_spread<K>(p, z_min_key, numeric::Float18::kInfinity));
}

// The outcodes of a line's two endpoints in bits 0..5 and 8..13, or bit 0x80
// or 0x8000 set when a coordinate of p0 or p1 is NaN or infinite.
template <int K>
unsigned outcodes_float18_lanes(const numeric::Vec4<numeric::Float18>& p0, const numeric::Vec4<numeric::Float18>& p1,
                                int z_min_key) {
  constexpr std::int32_t finite_max = numeric::Float18::kInfinity - 1;
  return or_of_lanes(outcode_float18_spread<K>(p0, z_min_key, finite_max) |
                     (outcode_float18_spread<K>(p1, z_min_key, finite_max) << 8));
}

#undef GFX_CLIPPER_SHUFFLE
#endif

}  // namespace gfx::clipper::detail
