// SPDX-License-Identifier: Apache-2.0
// Input sets for the float18 checks: a structured set of encodings (every
// sign and exponent with edge fractions, so all pairs of them meet every
// special case, every exponent difference and the rounding edges) and seeded
// random pairs.
#pragma once

#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "gfx/numeric/float18.h"

namespace gfx::numeric::test {

using Pair18 = std::pair<Float18, Float18>;

// 2 signs x 32 exponents (zero/subnormal encodings, normals, inf/NaN) x 16
// fractions = 1024 encodings.
inline std::vector<Float18> structured_values() {
  static constexpr std::uint32_t kFractions[] = {0x000, 0x001, 0x002, 0x003, 0x123, 0x400, 0x555, 0x7FE,
                                                 0x7FF, 0x800, 0x801, 0xAAA, 0xC00, 0xFFD, 0xFFE, 0xFFF};
  std::vector<Float18> v;
  for (std::uint32_t sign = 0; sign < 2; ++sign)
    for (std::uint32_t e = 0; e < 32; ++e)
      for (std::uint32_t f : kFractions) v.push_back(Float18::from_bits((sign << 17) | (e << 12) | f));
  return v;
}

inline std::vector<Pair18> all_pairs(const std::vector<Float18>& values) {
  std::vector<Pair18> pairs;
  pairs.reserve(values.size() * values.size());
  for (Float18 a : values)
    for (Float18 b : values) pairs.emplace_back(a, b);
  return pairs;
}

// Uniform over all 2^36 pairs of encodings.
inline std::vector<Pair18> random_pairs(std::uint64_t seed, std::size_t n) {
  std::mt19937_64 rng(seed);
  std::vector<Pair18> pairs;
  pairs.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t r = rng();
    pairs.emplace_back(Float18::from_bits(static_cast<std::uint32_t>(r)),
                       Float18::from_bits(static_cast<std::uint32_t>(r >> 32)));
  }
  return pairs;
}

// Finite normal pairs whose exponents differ by at most 13: where additions
// cancel and round, and quotients and products stay in range or just leave it.
inline std::vector<Pair18> random_close_pairs(std::uint64_t seed, std::size_t n) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> exponent(1, 30), offset(-13, 13);
  std::uniform_int_distribution<std::uint32_t> fraction(0, 0xFFF), sign(0, 1);
  std::vector<Pair18> pairs;
  pairs.reserve(n);
  while (pairs.size() < n) {
    const int ea = exponent(rng), eb = ea + offset(rng);
    if (eb < 1 || eb > 30) continue;
    const auto make = [&](int e) {
      return Float18::from_bits((sign(rng) << 17) | (static_cast<std::uint32_t>(e) << 12) | fraction(rng));
    };
    const Float18 a = make(ea);
    pairs.emplace_back(a, make(eb));
  }
  return pairs;
}

}  // namespace gfx::numeric::test
