// SPDX-License-Identifier: Apache-2.0
// Bit-for-bit comparison of values in the number formats, for the stage
// test benches (double's == treats -0 and +0 alike and NaN unlike itself).
#pragma once

#include <cstdint>
#include <cstring>

#include "gfx/numeric/float18.h"
#include "gfx/numeric/vec4.h"

namespace gfx::pipeline::testing {

inline std::uint64_t bits_of(numeric::Float18 v) { return v.bits(); }
inline std::uint64_t bits_of(float v) {
  std::uint32_t u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}
inline std::uint64_t bits_of(double v) {
  std::uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

template <class T>
bool same_bits(const numeric::Vec4<T>& a, const numeric::Vec4<T>& b) {
  return bits_of(a.x) == bits_of(b.x) && bits_of(a.y) == bits_of(b.y) && bits_of(a.z) == bits_of(b.z) &&
         bits_of(a.w) == bits_of(b.w);
}

}  // namespace gfx::pipeline::testing
