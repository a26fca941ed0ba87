// SPDX-License-Identifier: Apache-2.0
// The float32 batch outcodes four vertices at a time, in GCC/Clang vector
// extensions (SSE2 on every x86-64, NEON on AArch64, scalar code elsewhere;
// no CPU dispatch). The same comparisons as outcode.h's scalar loop, on the
// floats themselves: a float compares with a float exactly as their doubles
// do, and -z, -w are exact, so every bit is the same (outcode_test checks
// both against outcode()). kNonFiniteCode is outcode.h's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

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
#endif

}  // namespace gfx::clipper::detail
