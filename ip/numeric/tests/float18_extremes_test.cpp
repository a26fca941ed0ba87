// SPDX-License-Identifier: Apache-2.0
// float18 at its edges, case by case: the largest finite value and rounding
// into overflow, the smallest normal and rounding into it (or flushing below
// it), ties to even, signed zeros, the invalid and divide-by-zero cases, NaN
// operands and comparisons, and the conversion to integer.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "gfx/numeric/number_format.h"

namespace gfx::numeric {
namespace {

using N = NumberFormat<Float18>;
using BinaryFn = Float18 (*)(Float18, Float18, FloatFlags&);

constexpr std::uint32_t kZero = 0x00000, kNegZero = 0x20000, kOne = 0x0F000, kNegOne = 0x2F000,
                        kHalf = 0x0E000, kTwo = 0x10000, kThree = 0x10800, kFour = 0x11000, kMax = 0x1EFFF,
                        kNegMax = 0x3EFFF, kMin = 0x01000, kNegMin = 0x21000, kInf = 0x1F000, kNegInf = 0x3F000,
                        kNaN = 0x1F800;

FloatFlags flags(int overflow, int underflow, int invalid, int div_by_zero) {
  FloatFlags f;
  f.overflow = static_cast<std::uint64_t>(overflow);
  f.underflow = static_cast<std::uint64_t>(underflow);
  f.invalid = static_cast<std::uint64_t>(invalid);
  f.div_by_zero = static_cast<std::uint64_t>(div_by_zero);
  return f;
}
const FloatFlags kNone = flags(0, 0, 0, 0), kOverflow = flags(1, 0, 0, 0), kUnderflow = flags(0, 1, 0, 0),
                 kInvalid = flags(0, 0, 1, 0), kDivByZero = flags(0, 0, 0, 1);

Float18 h(std::uint32_t bits) { return Float18::from_bits(bits); }

Float18 add18(Float18 a, Float18 b, FloatFlags& f) { return N::add(a, b, f); }
Float18 sub18(Float18 a, Float18 b, FloatFlags& f) { return N::sub(a, b, f); }
Float18 mul18(Float18 a, Float18 b, FloatFlags& f) { return N::mul(a, b, f); }
Float18 div18(Float18 a, Float18 b, FloatFlags& f) { return N::div(a, b, f); }

::testing::AssertionResult gives(BinaryFn fn, std::uint32_t a, std::uint32_t b, std::uint32_t want,
                                 const FloatFlags& want_flags) {
  FloatFlags f;
  const Float18 got = fn(h(a), h(b), f);
  if (got.bits() == want && f == want_flags) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << std::hex << "(0x" << a << ", 0x" << b << ") gave 0x" << got.bits()
                                       << " flags {" << f.overflow << f.underflow << f.invalid << f.div_by_zero
                                       << "}, want 0x" << want << " {" << want_flags.overflow << want_flags.underflow
                                       << want_flags.invalid << want_flags.div_by_zero << "}";
}

::testing::AssertionResult converts(double v, std::uint32_t want, const FloatFlags& want_flags) {
  FloatFlags f;
  const Float18 got = N::from_double(v, f);
  if (got.bits() == want && f == want_flags) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << std::hexfloat << v << std::hex << " gave 0x" << got.bits()
                                       << ", want 0x" << want;
}

::testing::AssertionResult converts_float(float v, std::uint32_t want, const FloatFlags& want_flags) {
  FloatFlags f;
  const Float18 got = N::from_float(v, f);
  if (got.bits() == want && f == want_flags) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << std::hexfloat << v << std::hex << " gave 0x" << got.bits()
                                       << ", want 0x" << want;
}

TEST(Float18Extremes, LargestFiniteAndRoundingIntoOverflow) {
  EXPECT_EQ(h(kMax).to_double(), 65528.0);
  EXPECT_TRUE(converts(65528.0, kMax, kNone));
  // 65532 is the midpoint to 2^16; 65528 has an odd significand, so the tie
  // goes up, out of range.
  EXPECT_TRUE(converts(65532.0, kInf, kOverflow));
  EXPECT_TRUE(converts(std::nextafter(65532.0, 0.0), kMax, kNone));
  EXPECT_TRUE(converts(std::nextafter(65532.0, INFINITY), kInf, kOverflow));
  EXPECT_TRUE(converts(-65532.0, kNegInf, kOverflow));
  EXPECT_TRUE(converts(-std::nextafter(65532.0, 0.0), kNegMax, kNone));
  EXPECT_TRUE(converts(1e300, kInf, kOverflow));
  EXPECT_TRUE(converts(std::numeric_limits<double>::max(), kInf, kOverflow));
  EXPECT_TRUE(converts_float(65532.0f, kInf, kOverflow));
  EXPECT_TRUE(converts_float(std::nextafter(65532.0f, 0.0f), kMax, kNone));
  EXPECT_TRUE(converts_float(-std::numeric_limits<float>::max(), kNegInf, kOverflow));

  EXPECT_TRUE(gives(add18, kMax, kTwo, kMax, kNone));     // 65530 rounds down
  EXPECT_TRUE(gives(add18, kMax, kThree, kMax, kNone));   // 65531 rounds down
  EXPECT_TRUE(gives(add18, kMax, kFour, kInf, kOverflow));  // 65532: tie, up
  EXPECT_TRUE(gives(add18, kNegMax, 0x31000, kNegInf, kOverflow));
  EXPECT_TRUE(gives(sub18, kMax, 0x31000, kInf, kOverflow));
  EXPECT_TRUE(gives(add18, kMax, kMax, kInf, kOverflow));
  EXPECT_TRUE(gives(mul18, 0x17000, 0x17000, kInf, kOverflow));  // 256 * 256
  EXPECT_TRUE(gives(mul18, kMax, kOne, kMax, kNone));
  EXPECT_TRUE(gives(mul18, kMax, 0x0F001, kInf, kOverflow));  // 65528 * (1 + 2^-12)
  EXPECT_TRUE(gives(mul18, kMax, 0x2F001, kNegInf, kOverflow));
  EXPECT_TRUE(gives(div18, kMax, kHalf, kInf, kOverflow));
  EXPECT_TRUE(gives(div18, kMax, 0x0EFFF, kInf, kOverflow));  // 65528 / (1 - 2^-13) > 65532
  EXPECT_TRUE(gives(div18, kMax, kOne, kMax, kNone));
  EXPECT_TRUE(gives(div18, kMin, 0x31000, kNegZero, kUnderflow));  // leaves at the other end
  // Arithmetic on infinities is exact: no overflow.
  EXPECT_TRUE(gives(add18, kInf, kOne, kInf, kNone));
  EXPECT_TRUE(gives(add18, kInf, kInf, kInf, kNone));
  EXPECT_TRUE(gives(sub18, kNegInf, kInf, kNegInf, kNone));
  EXPECT_TRUE(gives(mul18, kInf, kNegMin, kNegInf, kNone));
  EXPECT_TRUE(gives(div18, kNegInf, kTwo, kNegInf, kNone));
}

TEST(Float18Extremes, SmallestNormalAndRoundingIntoIt) {
  const double min = std::ldexp(1.0, -14);
  const double tie = min - std::ldexp(1.0, -28);  // midpoint of (2^-14 - 2^-27, 2^-14)
  EXPECT_EQ(h(kMin).to_double(), min);
  EXPECT_TRUE(converts(min, kMin, kNone));
  // Rounded with an unbounded exponent first: the tie goes to the even
  // significand, 2^-14, which is normal -- no underflow.
  EXPECT_TRUE(converts(tie, kMin, kNone));
  EXPECT_TRUE(converts(-tie, kNegMin, kNone));
  EXPECT_TRUE(converts(std::nextafter(tie, 1.0), kMin, kNone));
  // Just below the tie it rounds to 2^-14 - 2^-27, below the normal range.
  EXPECT_TRUE(converts(std::nextafter(tie, 0.0), kZero, kUnderflow));
  EXPECT_TRUE(converts(-std::nextafter(tie, 0.0), kNegZero, kUnderflow));
  EXPECT_TRUE(converts(min - std::ldexp(1.0, -27), kZero, kUnderflow));
  EXPECT_TRUE(converts(std::ldexp(1.0, -15), kZero, kUnderflow));
  EXPECT_TRUE(converts(1e-300, kZero, kUnderflow));
  EXPECT_TRUE(converts(std::numeric_limits<double>::denorm_min(), kZero, kUnderflow));
  EXPECT_TRUE(converts(-std::numeric_limits<double>::denorm_min(), kNegZero, kUnderflow));
  EXPECT_TRUE(converts_float(static_cast<float>(tie), kMin, kNone));
  EXPECT_TRUE(converts_float(std::nextafter(static_cast<float>(tie), 0.0f), kZero, kUnderflow));
  EXPECT_TRUE(converts_float(-std::numeric_limits<float>::denorm_min(), kNegZero, kUnderflow));

  EXPECT_TRUE(gives(add18, kMin, kMin, 0x02000, kNone));
  EXPECT_TRUE(gives(mul18, kMin, kOne, kMin, kNone));
  EXPECT_TRUE(gives(mul18, kMin, kHalf, kZero, kUnderflow));
  EXPECT_TRUE(gives(mul18, kNegMin, kHalf, kNegZero, kUnderflow));
  EXPECT_TRUE(gives(mul18, kMin, kMin, kZero, kUnderflow));
  EXPECT_TRUE(gives(mul18, kMin, 0x0EFFF, kZero, kUnderflow));  // 2^-14 - 2^-27: exact, but subnormal
  EXPECT_TRUE(gives(sub18, 0x01001, kMin, kZero, kUnderflow));  // 2^-26
  EXPECT_TRUE(gives(sub18, kMin, 0x01001, kNegZero, kUnderflow));
  EXPECT_TRUE(gives(sub18, 0x02000, 0x01001, kZero, kUnderflow));  // 2^-14 - 2^-26
  EXPECT_TRUE(gives(div18, kMin, kTwo, kZero, kUnderflow));
  EXPECT_TRUE(gives(div18, kMin, kOne, kMin, kNone));
}

// Products and quotients whose exact value lies just below 2^-14: those at
// or above the midpoint 2^-14 - 2^-28 round up to the smallest normal with
// no flag, those below it flush to zero with underflow. The pairs are found
// by search (exact tests in double: 13 x 14 bit products are exact).
// Only products can round up into 2^-14: a quotient of two 13-bit
// significands below 1 is at most 1 - 1/8191, under the midpoint 1 - 2^-14,
// and sums below 2^-14 are exact.
TEST(Float18Extremes, ProductsAndQuotientsJustBelowTheSmallestNormal) {
  const double min = std::ldexp(1.0, -14);
  const double tie = min - std::ldexp(1.0, -28);
  int mul_up = 0, mul_flush = 0, div_up = 0, div_flush = 0;
  for (std::uint32_t fa = 0; fa < 4096; ++fa) {
    // a * b near 2^-14 with a = 2^-7 * (1 + fa / 4096).
    const Float18 a = h((8u << 12) | fa);
    FloatFlags ignore;
    const Float18 guess = N::from_double(min / a.to_double(), ignore);
    for (int d = -2; d <= 2; ++d) {
      const Float18 b = h(guess.bits() + static_cast<std::uint32_t>(d));
      const double p = a.to_double() * b.to_double();  // exact
      if (p >= min || p <= 0.0) continue;
      FloatFlags f;
      const Float18 r = N::mul(a, b, f);
      if (p >= tie) {
        EXPECT_TRUE(r.bits() == kMin && f == kNone) << std::hex << a.bits() << " * " << b.bits();
        ++mul_up;
      } else {
        EXPECT_TRUE(r.bits() == kZero && f == kUnderflow) << std::hex << a.bits() << " * " << b.bits();
        ++mul_flush;
      }
    }
    // a / b near 2^-14 with a = 2^-14 * (1 + fa / 4096), b in [1, 2).
    const Float18 n = h((1u << 12) | fa);
    const Float18 g = N::from_double(n.to_double() / min, ignore);
    for (int d = -2; d <= 2; ++d) {
      const Float18 b = h(g.bits() + static_cast<std::uint32_t>(d));
      if (b.exponent_field() != 15) continue;
      const double x = n.to_double(), bt = tie * b.to_double(), bm = min * b.to_double();  // exact
      if (x >= bm) continue;  // quotient >= 2^-14
      FloatFlags f;
      const Float18 r = N::div(n, b, f);
      if (x >= bt) {
        EXPECT_TRUE(r.bits() == kMin && f == kNone) << std::hex << n.bits() << " / " << b.bits();
        ++div_up;
      } else {
        EXPECT_TRUE(r.bits() == kZero && f == kUnderflow) << std::hex << n.bits() << " / " << b.bits();
        ++div_flush;
      }
    }
  }
  EXPECT_GT(mul_up, 0);
  EXPECT_GT(mul_flush, 0);
  EXPECT_EQ(div_up, 0);
  EXPECT_GT(div_flush, 0);
}

TEST(Float18Extremes, TiesToEvenBothWays) {
  const double ulp = std::ldexp(1.0, -12);  // at [1, 2)
  EXPECT_TRUE(converts(1.0 + ulp / 2, kOne, kNone));            // 0x000 even: down
  EXPECT_TRUE(converts(1.0 + 3 * ulp / 2, 0x0F002, kNone));      // 0x001 odd: up to 0x002
  EXPECT_TRUE(converts(-(1.0 + ulp / 2), kNegOne, kNone));
  EXPECT_TRUE(converts(-(1.0 + 3 * ulp / 2), 0x2F002, kNone));
  EXPECT_TRUE(converts(std::nextafter(1.0 + ulp / 2, 2.0), 0x0F001, kNone));
  EXPECT_TRUE(converts(2.0 - ulp / 2, kTwo, kNone));             // 0xFFF odd: up, carries
  EXPECT_TRUE(converts_float(1.0f + 0x1p-13f, kOne, kNone));
  EXPECT_TRUE(converts_float(1.0f + 0x3p-13f, 0x0F002, kNone));

  EXPECT_TRUE(gives(add18, kOne, 0x02000, kOne, kNone));         // 1 + 2^-13: down
  EXPECT_TRUE(gives(add18, 0x0F001, 0x02000, 0x0F002, kNone));   // (1 + 2^-12) + 2^-13: up
  EXPECT_TRUE(gives(sub18, kNegOne, 0x02000, kNegOne, kNone));
  EXPECT_TRUE(gives(mul18, 0x0F800, 0x0F001, 0x0F802, kNone));   // fraction 0x801 + 1/2: up
  EXPECT_TRUE(gives(mul18, 0x0F800, 0x0F003, 0x0F804, kNone));   // fraction 0x804 + 1/2: down
  EXPECT_TRUE(gives(div18, 0x0F001, kTwo, 0x0E001, kNone));      // exact
}

TEST(Float18Extremes, SignedZeros) {
  EXPECT_TRUE(gives(add18, kNegZero, kNegZero, kNegZero, kNone));
  EXPECT_TRUE(gives(add18, kZero, kNegZero, kZero, kNone));
  EXPECT_TRUE(gives(add18, kNegZero, kZero, kZero, kNone));
  EXPECT_TRUE(gives(sub18, kNegZero, kZero, kNegZero, kNone));
  EXPECT_TRUE(gives(sub18, kZero, kZero, kZero, kNone));
  for (std::uint32_t x : {kOne, kNegOne, kMax, kNegMax, kMin, kNegMin, 0x0F555u, 0x2A123u}) {
    EXPECT_TRUE(gives(sub18, x, x, kZero, kNone));
    EXPECT_TRUE(gives(add18, x, x ^ 0x20000u, kZero, kNone));
  }
  EXPECT_TRUE(gives(mul18, kNegZero, kThree, kNegZero, kNone));
  EXPECT_TRUE(gives(mul18, kNegZero, 0x30800, kZero, kNone));
  EXPECT_TRUE(gives(mul18, kZero, 0x30800, kNegZero, kNone));
  EXPECT_TRUE(gives(div18, kNegZero, kTwo, kNegZero, kNone));
  EXPECT_TRUE(gives(div18, kZero, 0x30000, kNegZero, kNone));
  EXPECT_TRUE(gives(div18, kOne, kNegInf, kNegZero, kNone));
  EXPECT_TRUE(gives(div18, kNegOne, kNegInf, kZero, kNone));
  EXPECT_TRUE(gives(mul18, kNegMin, kMin, kNegZero, kUnderflow));
  // Subnormal encodings read as signed zero: no flag, sign kept.
  EXPECT_TRUE(gives(add18, 0x00001, kZero, kZero, kNone));
  EXPECT_TRUE(gives(mul18, 0x00FFF, kOne, kZero, kNone));
  EXPECT_TRUE(gives(mul18, 0x20005, kOne, kNegZero, kNone));
  EXPECT_TRUE(gives(add18, 0x20005, 0x20FFF, kNegZero, kNone));
  EXPECT_TRUE(gives(add18, 0x00FFF, kMin, kMin, kNone));
}

TEST(Float18Extremes, InvalidOperations) {
  EXPECT_TRUE(gives(add18, kInf, kNegInf, kNaN, kInvalid));
  EXPECT_TRUE(gives(add18, kNegInf, kInf, kNaN, kInvalid));
  EXPECT_TRUE(gives(sub18, kInf, kInf, kNaN, kInvalid));
  EXPECT_TRUE(gives(sub18, kNegInf, kNegInf, kNaN, kInvalid));
  EXPECT_TRUE(gives(sub18, kInf, kNegInf, kInf, kNone));
  EXPECT_TRUE(gives(mul18, kZero, kInf, kNaN, kInvalid));
  EXPECT_TRUE(gives(mul18, kNegInf, kZero, kNaN, kInvalid));
  EXPECT_TRUE(gives(mul18, kNegZero, kNegInf, kNaN, kInvalid));
  EXPECT_TRUE(gives(mul18, kInf, 0x00001, kNaN, kInvalid));  // a subnormal encoding is zero
  EXPECT_TRUE(gives(div18, kZero, kZero, kNaN, kInvalid));
  EXPECT_TRUE(gives(div18, kNegZero, 0x00ABC, kNaN, kInvalid));
  EXPECT_TRUE(gives(div18, kInf, kNegInf, kNaN, kInvalid));
  EXPECT_TRUE(gives(div18, kNegInf, kNegInf, kNaN, kInvalid));
}

TEST(Float18Extremes, DivisionByZero) {
  EXPECT_TRUE(gives(div18, kOne, kZero, kInf, kDivByZero));
  EXPECT_TRUE(gives(div18, kOne, kNegZero, kNegInf, kDivByZero));
  EXPECT_TRUE(gives(div18, kNegMax, kZero, kNegInf, kDivByZero));
  EXPECT_TRUE(gives(div18, kNegMin, kNegZero, kInf, kDivByZero));
  EXPECT_TRUE(gives(div18, kMin, 0x20001, kNegInf, kDivByZero));  // a subnormal encoding is zero
  EXPECT_TRUE(gives(div18, kInf, kZero, kInf, kNone));            // inf / 0 is exact
  EXPECT_TRUE(gives(div18, kNegInf, kZero, kNegInf, kNone));
  EXPECT_TRUE(gives(div18, kZero, kOne, kZero, kNone));
  EXPECT_TRUE(gives(div18, kZero, kInf, kZero, kNone));
}

TEST(Float18Extremes, NaNOperandsGiveTheCanonicalNaNWithoutAFlag) {
  const std::uint32_t nans[] = {kNaN, 0x1F001, 0x3FFFF, 0x1F7FF, 0x3F800};
  const std::uint32_t others[] = {kZero, kNegZero, kOne, kInf, kNegInf, kMax, kMin, 0x00001, kNaN, 0x3F123};
  for (BinaryFn fn : {add18, sub18, mul18, div18}) {
    for (std::uint32_t n : nans) {
      for (std::uint32_t o : others) {
        EXPECT_TRUE(gives(fn, n, o, kNaN, kNone));
        EXPECT_TRUE(gives(fn, o, n, kNaN, kNone));
      }
    }
  }
  EXPECT_EQ(N::neg(h(0x1F001)).bits(), 0x3F001u);  // neg is a sign flip, even for NaN
}

TEST(Float18Extremes, Comparisons) {
  const auto all = [](std::uint32_t a, std::uint32_t b) {
    FloatFlags f;
    const int r = N::lt(h(a), h(b), f) * 1 + N::le(h(a), h(b), f) * 2 + N::gt(h(a), h(b), f) * 4 +
                  N::ge(h(a), h(b), f) * 8;
    return std::make_pair(r, f);
  };
  constexpr int kLess = 1 + 2, kEqual = 2 + 8, kGreater = 4 + 8;
  EXPECT_EQ(all(kOne, kTwo).first, kLess);
  EXPECT_EQ(all(kTwo, kOne).first, kGreater);
  EXPECT_EQ(all(kZero, kNegZero).first, kEqual);
  EXPECT_EQ(all(0x00001, kNegZero).first, kEqual);  // subnormal encodings are zeros
  EXPECT_EQ(all(kNegInf, kNegMax).first, kLess);
  EXPECT_EQ(all(kMax, kInf).first, kLess);
  EXPECT_EQ(all(kInf, kInf).first, kEqual);
  EXPECT_EQ(all(kNegMin, kZero).first, kLess);
  EXPECT_FALSE(all(kOne, kTwo).second.any());
  EXPECT_TRUE(equal(h(kZero), h(kNegZero)));
  EXPECT_EQ(compare(h(kNegOne), h(kMin)), Ordering::less);

  for (std::uint32_t n : {kNaN, 0x1F001u, 0x3FFFFu}) {
    for (std::uint32_t o : {kOne, kInf, kNegInf, kZero, n}) {
      const auto [r1, f1] = all(n, o);
      const auto [r2, f2] = all(o, n);
      EXPECT_EQ(r1, 0);  // every ordered comparison is false...
      EXPECT_EQ(r2, 0);
      EXPECT_EQ(f1, flags(0, 0, 4, 0));  // ...and each of the four raises invalid
      EXPECT_EQ(f2, flags(0, 0, 4, 0));
      EXPECT_FALSE(equal(h(n), h(o)));  // equality is quiet (takes no flags)
      EXPECT_EQ(compare(h(n), h(o)), Ordering::unordered);
    }
  }
}

TEST(Float18Extremes, ConversionToInteger) {
  const auto floor_of = [](std::uint32_t bits, const FloatFlags& want_flags) {
    FloatFlags f;
    const std::int32_t r = N::to_int_floor(h(bits), f);
    EXPECT_EQ(f, want_flags) << std::hex << bits;
    return r;
  };
  EXPECT_EQ(floor_of(kMax, kNone), 65528);
  EXPECT_EQ(floor_of(kNegMax, kNone), -65528);
  EXPECT_EQ(floor_of(kHalf | 0x20000, kNone), -1);  // floor(-0.5)
  EXPECT_EQ(floor_of(0x0F800, kNone), 1);           // floor(1.5)
  EXPECT_EQ(floor_of(0x2F800, kNone), -2);          // floor(-1.5)
  EXPECT_EQ(floor_of(0x0EFFF, kNone), 0);           // just below 1
  EXPECT_EQ(floor_of(kMin, kNone), 0);
  EXPECT_EQ(floor_of(kNegMin, kNone), -1);
  EXPECT_EQ(floor_of(kNegZero, kNone), 0);
  EXPECT_EQ(floor_of(0x18001, kNone), 512);         // 512.125
  EXPECT_EQ(floor_of(0x38001, kNone), -513);        // -512.125
  EXPECT_EQ(floor_of(kNaN, kInvalid), 0);
  EXPECT_EQ(floor_of(0x3F001, kInvalid), 0);
  EXPECT_EQ(floor_of(kInf, kInvalid), std::numeric_limits<std::int32_t>::max());
  EXPECT_EQ(floor_of(kNegInf, kInvalid), std::numeric_limits<std::int32_t>::min());
}

TEST(Float18Extremes, FlagsAccumulateAcrossOperations) {
  FloatFlags stage;
  for (int i = 0; i < 3; ++i) {
    FloatFlags f;
    N::add(h(kMax), h(kMax), f);
    N::mul(h(kMin), h(kMin), f);
    N::div(h(kZero), h(kZero), f);
    N::div(h(kOne), h(kZero), f);
    stage += f;
  }
  EXPECT_EQ(stage, flags(3, 3, 3, 3));
  EXPECT_EQ(stage.total(), 12u);
}

}  // namespace
}  // namespace gfx::numeric
