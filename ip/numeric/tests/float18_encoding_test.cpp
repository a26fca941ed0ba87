// SPDX-License-Identifier: Apache-2.0
// All 2^18 float18 encodings: decode (to_double) gives the exact value MPFR
// reads from the bits, and re-encoding (from_double, from_float) gives the
// encoding back without a flag -- except the subnormal encodings, which read
// as signed zero and so come back as signed zero. NaN payloads survive. The
// order keys compare() decides by sort as the values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

#include "gfx/numeric/number_format.h"
#include "mpfr_reference.h"

namespace gfx::numeric::test {
namespace {

using N = NumberFormat<Float18>;

// The float whose bits mirror a float18 NaN: same sign, the float18 fraction
// as the top 12 of the 23 fraction bits.
float float_nan_like(Float18 x) {
  const std::uint32_t u = (x.sign() ? 0x80000000u : 0u) | 0x7F800000u | (x.fraction_field() << 11);
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

TEST(Float18Encoding, EveryEncodingDecodesAndReencodesToItself) {
  std::uint32_t round_trips = 0, subnormals = 0, nans = 0;
  for (std::uint32_t bits = 0; bits <= Float18::kMask; ++bits) {
    const Float18 x = Float18::from_bits(bits);
    const double d = N::to_double(x);
    FloatFlags f;
    const Float18 back = N::from_double(d, f);
    ASSERT_FALSE(f.any()) << std::hex << bits;
    if (x.is_subnormal_encoding()) {
      ASSERT_EQ(d, 0.0) << std::hex << bits;
      ASSERT_EQ(std::signbit(d), x.sign()) << std::hex << bits;
      ASSERT_EQ(back.bits(), bits & Float18::kSignBit) << std::hex << bits;  // signed zero
      ++subnormals;
      continue;
    }
    ASSERT_EQ(back.bits(), bits) << std::hex << bits;
    ++round_trips;
    if (x.is_nan()) {
      ASSERT_TRUE(std::isnan(d)) << std::hex << bits;
      ASSERT_EQ(std::signbit(d), x.sign()) << std::hex << bits;
      ++nans;
    }
  }
  EXPECT_EQ(subnormals, 2u * 4095u);
  EXPECT_EQ(nans, 2u * 4095u);
  EXPECT_EQ(round_trips, (1u << 18) - 2u * 4095u);
}

TEST(Float18Encoding, EveryEncodingRoundTripsThroughFloat32) {
  for (std::uint32_t bits = 0; bits <= Float18::kMask; ++bits) {
    const Float18 x = Float18::from_bits(bits);
    // Every float18 value is a float; a NaN is rebuilt from its bits because
    // double -> float would quiet a signalling payload.
    const float v = x.is_nan() ? float_nan_like(x) : static_cast<float>(x.to_double());
    FloatFlags f;
    const Float18 back = N::from_float(v, f);
    ASSERT_FALSE(f.any()) << std::hex << bits;
    const std::uint32_t want = x.is_subnormal_encoding() ? (bits & Float18::kSignBit) : bits;
    ASSERT_EQ(back.bits(), want) << std::hex << bits;
  }
}

TEST(Float18Encoding, DecodedValueIsExactlyTheEncodedValue) {
  mpfr_t ref, got;
  mpfr_inits2(64, ref, got, static_cast<mpfr_ptr>(nullptr));
  for (std::uint32_t bits = 0; bits <= Float18::kMask; ++bits) {
    const Float18 x = Float18::from_bits(bits);
    Mpfr18::decode(x, ref);
    mpfr_set_d(got, x.to_double(), MPFR_RNDN);  // exact
    if (x.is_nan()) {
      ASSERT_TRUE(mpfr_nan_p(got)) << std::hex << bits;
      continue;
    }
    ASSERT_TRUE(mpfr_equal_p(ref, got)) << std::hex << bits;
    ASSERT_EQ(mpfr_signbit(ref) != 0, mpfr_signbit(got) != 0) << std::hex << bits;
  }
  mpfr_clears(ref, got, static_cast<mpfr_ptr>(nullptr));
}

// detail::order_key, which compare() and the clipper's float18 outcodes
// compare instead of the values: sorted by value, the 2^18 - 2 * 4095
// non-NaN encodings have non-decreasing keys that step up exactly where the
// value does, so a < b, a == b and a > b are the keys' relations for every
// pair. The key of neg(a) is minus a's (the clipper's -z, -w), and a NaN is
// exactly an encoding whose magnitude bits are above infinity's.
TEST(Float18Encoding, OrderKeysSortAsTheValues) {
  std::vector<std::pair<double, int>> keyed;
  for (std::uint32_t bits = 0; bits <= Float18::kMask; ++bits) {
    const Float18 x = Float18::from_bits(bits);
    ASSERT_EQ(x.is_nan(), (bits & ~Float18::kSignBit) > Float18::kInfinity) << std::hex << bits;
    if (x.is_nan()) continue;
    ASSERT_EQ(detail::order_key(neg(x)), -detail::order_key(x)) << std::hex << bits;
    keyed.emplace_back(x.to_double(), detail::order_key(x));
  }
  ASSERT_EQ(keyed.size(), (1u << 18) - 2u * 4095u);
  std::sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (std::size_t i = 1; i < keyed.size(); ++i) {
    const bool value_up = keyed[i - 1].first < keyed[i].first, key_up = keyed[i - 1].second < keyed[i].second;
    ASSERT_EQ(value_up, key_up) << keyed[i - 1].first << " then " << keyed[i].first;
    ASSERT_LE(keyed[i - 1].second, keyed[i].second) << keyed[i].first;
  }
}

TEST(Float18Encoding, NamedConstants) {
  EXPECT_EQ(Float18::from_bits(Float18::kOne).to_double(), 1.0);
  EXPECT_EQ(N::one().bits(), 0x0F000u);
  EXPECT_EQ(N::zero().bits(), 0u);
  EXPECT_EQ(Float18::from_bits(0x1EFFF).to_double(), Float18::kMaxFinite);
  EXPECT_EQ(Float18::from_bits(0x01000).to_double(), Float18::kMinNormal);
  EXPECT_TRUE(std::isinf(Float18::from_bits(Float18::kInfinity).to_double()));
  EXPECT_TRUE(Float18::from_bits(Float18::kCanonicalNaN).is_nan());
  EXPECT_EQ(Float18::from_bits(0xFFFFFFFFu).bits(), Float18::kMask);  // extra bits dropped
  EXPECT_EQ(N::neg(N::one()).bits(), 0x2F000u);
  EXPECT_EQ(N::neg(N::zero()).bits(), Float18::kSignBit);
}

}  // namespace
}  // namespace gfx::numeric::test
