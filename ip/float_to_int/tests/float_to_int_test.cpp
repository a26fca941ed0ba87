// SPDX-License-Identifier: Apache-2.0
// Float to integer in all three number formats: floor, negatives, the closed
// viewport edge, saturation counts, NaN/inf, and (float18) every encoding
// against an integer-only decoding of the bits.
#include "gfx/float_to_int/float_to_int.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace {

using gfx::float_to_int::fits_ports;
using gfx::float_to_int::Resolution;
using gfx::float_to_int::SaturationCounts;
using gfx::float_to_int::ScreenPoint;
using gfx::float_to_int::to_pixel;
using gfx::float_to_int::to_pixel_inside;
using gfx::numeric::Float18;
using gfx::numeric::FloatFlags;
using gfx::numeric::NumberFormat;

// to_pixel without its inside fast path: the floor and saturation checks of
// each axis, which the fast path must agree with.
template <class T>
ScreenPoint axis_by_axis(T x, T y, const Resolution& r, SaturationCounts& sat, FloatFlags& flags) {
  using gfx::float_to_int::detail::axis_to_pixel;
  return ScreenPoint{axis_to_pixel(x, r.width, sat.x_low, sat.x_high, sat.non_finite, flags),
                     axis_to_pixel(y, r.height, sat.y_low, sat.y_high, sat.non_finite, flags)};
}

template <class T>
class FloatToIntTest : public ::testing::Test {
 protected:
  using Fmt = NumberFormat<T>;
  // v must be exactly representable in T (checked).
  static T make(double v) {
    FloatFlags f;
    T t = Fmt::from_double(v, f);
    EXPECT_TRUE(std::isnan(v) || Fmt::to_double(t) == v) << v << " not exact in " << Fmt::name;
    return t;
  }
  ScreenPoint px(double x, double y) { return to_pixel(make(x), make(y), res, sat, flags); }

  Resolution res;
  SaturationCounts sat;
  FloatFlags flags;
};

using Formats = ::testing::Types<Float18, float, double>;
TYPED_TEST_SUITE(FloatToIntTest, Formats);

// Largest value of the format below 320 (one ulp under the right edge).
template <class T>
double just_below_320();
template <>
double just_below_320<Float18>() { return 320.0 - 1.0 / 16.0; }  // ulp in [256, 512) is 2^-4
template <>
double just_below_320<float>() { return std::nextafter(320.0f, 0.0f); }
template <>
double just_below_320<double>() { return std::nextafter(320.0, 0.0); }

TYPED_TEST(FloatToIntTest, FloorsInsideTheViewport) {
  EXPECT_EQ(this->px(0.0, 0.0), (ScreenPoint{0, 0}));
  EXPECT_EQ(this->px(0.25, 0.75), (ScreenPoint{0, 0}));
  EXPECT_EQ(this->px(1.0, 1.0), (ScreenPoint{1, 1}));
  EXPECT_EQ(this->px(12.75, 100.5), (ScreenPoint{12, 100}));
  EXPECT_EQ(this->px(160.0, 120.0), (ScreenPoint{160, 120}));
  EXPECT_EQ(this->px(319.5, 239.5), (ScreenPoint{319, 239}));  // float18 holds 319.5 exactly
  EXPECT_EQ(this->px(318.9375, 238.875), (ScreenPoint{318, 238}));
  EXPECT_EQ(this->sat.total(), 0u);
  EXPECT_EQ(this->flags.total(), 0u);
}

TYPED_TEST(FloatToIntTest, OneUlpBelowTheEdgeIsTheLastPixel) {
  double v = just_below_320<TypeParam>();
  ASSERT_LT(v, 320.0);
  EXPECT_EQ(this->px(v, 239.5).x, 319);
  EXPECT_EQ(this->sat.total(), 0u);
}

TYPED_TEST(FloatToIntTest, ClosedRightAndBottomEdgesAreNotCounted) {
  EXPECT_EQ(this->px(320.0, 240.0), (ScreenPoint{319, 239}));
  EXPECT_EQ(this->px(320.0, 0.0), (ScreenPoint{319, 0}));
  EXPECT_EQ(this->px(0.0, 240.0), (ScreenPoint{0, 239}));
  EXPECT_EQ(this->sat.total(), 0u);
}

TYPED_TEST(FloatToIntTest, NegativeZeroIsPixelZeroUncounted) {
  EXPECT_EQ(this->px(-0.0, -0.0), (ScreenPoint{0, 0}));
  EXPECT_EQ(this->sat.total(), 0u);
}

TYPED_TEST(FloatToIntTest, NegativesSaturateToZeroAndCount) {
  EXPECT_EQ(this->px(-0.5, 10.0), (ScreenPoint{0, 10}));
  EXPECT_EQ(this->sat.x_low, 1u);
  EXPECT_EQ(this->px(-1.0, -0.25), (ScreenPoint{0, 0}));
  EXPECT_EQ(this->px(-300.0, -1000.0), (ScreenPoint{0, 0}));
  EXPECT_EQ(this->sat.x_low, 3u);
  EXPECT_EQ(this->sat.y_low, 2u);
  EXPECT_EQ(this->sat.x_high + this->sat.y_high + this->sat.non_finite, 0u);
  EXPECT_EQ(this->flags.total(), 0u);  // finite saturation is not a float exception
}

TYPED_TEST(FloatToIntTest, BeyondTheEdgeSaturatesAndCounts) {
  EXPECT_EQ(this->px(320.5, 240.5), (ScreenPoint{319, 239}));
  EXPECT_EQ(this->px(321.0, 10.0), (ScreenPoint{319, 10}));
  EXPECT_EQ(this->px(60000.0, 241.0), (ScreenPoint{319, 239}));
  EXPECT_EQ(this->sat.x_high, 3u);
  EXPECT_EQ(this->sat.y_high, 2u);
  EXPECT_EQ(this->sat.total(), 5u);
  EXPECT_EQ(this->flags.total(), 0u);
}

TYPED_TEST(FloatToIntTest, NanMapsToZeroAndCountsNonFinite) {
  using N = NumberFormat<TypeParam>;
  FloatFlags f;
  TypeParam nan = N::div(N::zero(), N::zero(), f);
  ASSERT_TRUE(N::is_nan(nan));
  ScreenPoint p = to_pixel(nan, this->make(5.0), this->res, this->sat, this->flags);
  EXPECT_EQ(p, (ScreenPoint{0, 5}));
  p = to_pixel(this->make(7.0), nan, this->res, this->sat, this->flags);
  EXPECT_EQ(p, (ScreenPoint{7, 0}));
  EXPECT_EQ(this->sat.non_finite, 2u);
  EXPECT_EQ(this->sat.total(), 2u);
  EXPECT_EQ(this->flags.invalid, 2u);
}

TYPED_TEST(FloatToIntTest, InfinitiesSaturateToTheirSideAndCountNonFinite) {
  using N = NumberFormat<TypeParam>;
  FloatFlags f;
  TypeParam inf = N::div(N::one(), N::zero(), f);
  ASSERT_FALSE(N::is_finite(inf));
  TypeParam ninf = N::neg(inf);
  EXPECT_EQ(to_pixel(inf, inf, this->res, this->sat, this->flags), (ScreenPoint{319, 239}));
  EXPECT_EQ(to_pixel(ninf, ninf, this->res, this->sat, this->flags), (ScreenPoint{0, 0}));
  EXPECT_EQ(this->sat.non_finite, 4u);
  EXPECT_EQ(this->sat.x_low + this->sat.x_high + this->sat.y_low + this->sat.y_high, 0u);
  EXPECT_EQ(this->flags.invalid, 4u);
}

// Beyond int32 (float32 and double only: float18 tops out at 65528) the
// float-to-integer operator itself flags `invalid`; the pixel still saturates.
TEST(FloatToIntWide, FloorOutsideInt32SaturatesAndRaisesInvalid) {
  Resolution res;
  SaturationCounts sat;
  FloatFlags flags;
  EXPECT_EQ(to_pixel(1e20f, -1e20f, res, sat, flags), (ScreenPoint{319, 0}));
  EXPECT_EQ(to_pixel(-3e9, 5e9, res, sat, flags), (ScreenPoint{0, 239}));
  EXPECT_EQ(sat.x_high, 1u);
  EXPECT_EQ(sat.y_low, 1u);
  EXPECT_EQ(sat.x_low, 1u);
  EXPECT_EQ(sat.y_high, 1u);
  EXPECT_EQ(sat.non_finite, 0u);
  EXPECT_EQ(flags.invalid, 4u);
}

TYPED_TEST(FloatToIntTest, OtherResolutionsUseTheirOwnEdges) {
  this->res = Resolution{640, 480, 10, 9};
  ASSERT_TRUE(fits_ports(this->res));
  EXPECT_EQ(this->px(639.5, 479.5), (ScreenPoint{639, 479}));
  EXPECT_EQ(this->px(640.0, 480.0), (ScreenPoint{639, 479}));
  EXPECT_EQ(this->sat.total(), 0u);
  EXPECT_EQ(this->px(641.0, 481.0), (ScreenPoint{639, 479}));
  EXPECT_EQ(this->sat.x_high, 1u);
  EXPECT_EQ(this->sat.y_high, 1u);
}

// Seeded random values over [-64, 384) x [-64, 304): the pixel matches the
// floor computed in T itself (a different path from the core's to_double).
TYPED_TEST(FloatToIntTest, RandomValuesMatchFloorAndClamp) {
  using N = NumberFormat<TypeParam>;
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> dx(-64.0, 384.0), dy(-64.0, 304.0);
  SaturationCounts expect;
  for (int i = 0; i < 20000; ++i) {
    FloatFlags f;
    TypeParam x = N::from_double(dx(rng), f), y = N::from_double(dy(rng), f);
    double xv = N::to_double(x), yv = N::to_double(y);
    auto ref = [](double v, int size, std::uint64_t& low, std::uint64_t& high) {
      if (v < 0) return ++low, 0;
      if (v > size) return ++high, size - 1;
      long long fl = static_cast<long long>(v);  // truncation == floor for v >= 0
      return static_cast<int>(fl < size ? fl : size - 1);
    };
    ScreenPoint want{ref(xv, 320, expect.x_low, expect.x_high),
                     ref(yv, 240, expect.y_low, expect.y_high)};
    ASSERT_EQ(to_pixel(x, y, this->res, this->sat, this->flags), want) << xv << ", " << yv;
  }
  EXPECT_EQ(this->sat.x_low, expect.x_low);
  EXPECT_EQ(this->sat.x_high, expect.x_high);
  EXPECT_EQ(this->sat.y_low, expect.y_low);
  EXPECT_EQ(this->sat.y_high, expect.y_high);
  EXPECT_GT(expect.x_low, 0u);  // the range really exercised every side
  EXPECT_GT(expect.x_high, 0u);
  EXPECT_GT(expect.y_low, 0u);
  EXPECT_GT(expect.y_high, 0u);
}

// Every float18 encoding as x, against a decoding of the bits that uses
// integers only (sign, exponent, 13-bit significand), not to_double.
TEST(FloatToIntFloat18, EveryEncodingMatchesIntegerDecoding) {
  Resolution res;
  SaturationCounts sat, expect;
  FloatFlags flags;
  std::uint64_t nans_and_infs = 0;
  const Float18 y = Float18::from_bits(0x0F000);  // 1.0
  for (std::uint32_t bits = 0; bits < (1u << 18); ++bits) {
    Float18 x = Float18::from_bits(bits);
    std::uint32_t e = (bits >> 12) & 0x1F, frac = bits & 0xFFF;
    bool neg = (bits >> 17) != 0;
    int want;
    if (e == 31) {
      ++nans_and_infs;
      ++expect.non_finite;
      want = (frac != 0 || neg) ? 0 : 319;
    } else if (e == 0) {
      want = 0;  // signed zero (subnormal encodings read as zero)
    } else if (neg) {
      ++expect.x_low;
      want = 0;
    } else {
      std::uint64_t mant = 4096 + frac;  // value = mant * 2^(e - 27)
      int shift = static_cast<int>(e) - 27;
      std::uint64_t ip = shift >= 0 ? mant << shift : mant >> -shift;
      bool exact = shift >= 0 || (mant & ((1ull << -shift) - 1)) == 0;
      if (ip < 320) {
        want = static_cast<int>(ip);
      } else {
        if (!(ip == 320 && exact)) ++expect.x_high;
        want = 319;
      }
    }
    ASSERT_EQ(to_pixel(x, y, res, sat, flags).x, want) << std::hex << bits;
  }
  EXPECT_EQ(sat.x_low, expect.x_low);
  EXPECT_EQ(sat.x_high, expect.x_high);
  EXPECT_EQ(sat.non_finite, expect.non_finite);
  EXPECT_EQ(sat.y_low + sat.y_high, 0u);
  EXPECT_EQ(flags.invalid, nans_and_infs);
  EXPECT_EQ(nans_and_infs, 2u * 4096u);
}

// The fast path (which to_pixel takes first) against the axis-by-axis path:
// where it answers, the same pixel, and that path raises no flag and counts
// nothing; it answers for every point inside the viewport (random values
// across and on the edges, specials).
TYPED_TEST(FloatToIntTest, InsideFastPathIsToPixelWhereItAnswers) {
  using N = NumberFormat<TypeParam>;
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> dx(-8.0, 328.0), dy(-8.0, 248.0);
  const double specials[] = {0.0, -0.0, 320.0, 240.0, 319.5, 239.5, -1e-30, std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  int answered = 0;
  for (int i = 0; i < 20000; ++i) {
    FloatFlags ignored;
    const double a = (i % 7 == 0) ? specials[rng() % 10] : dx(rng), b = (i % 5 == 0) ? specials[rng() % 10] : dy(rng);
    const TypeParam x = N::from_double(a, ignored), y = N::from_double(b, ignored);
    SaturationCounts sat;
    FloatFlags f;
    const ScreenPoint want = axis_by_axis(x, y, this->res, sat, f);
    ScreenPoint got{-7, -7};
    const double xv = N::to_double(x), yv = N::to_double(y);
    const bool inside = xv >= 0 && xv < 320 && yv >= 0 && yv < 240;
    ASSERT_EQ(to_pixel_inside(x, y, this->res, got), inside) << xv << ", " << yv;
    if (!inside) {
      EXPECT_EQ(got, (ScreenPoint{-7, -7}));
      continue;
    }
    ++answered;
    ASSERT_EQ(got, want) << xv << ", " << yv;
    EXPECT_EQ(sat.total(), 0u);
    EXPECT_FALSE(f.any());
  }
  EXPECT_GT(answered, 10000);
}

TEST(FloatToIntFloat18, InsideFastPathOnEveryEncoding) {
  const Resolution res;
  const Float18 y = Float18::from_bits(0x0F000);  // 1.0
  for (std::uint32_t bits = 0; bits < (1u << 18); ++bits) {
    const Float18 x = Float18::from_bits(bits);
    SaturationCounts sat;
    FloatFlags f;
    const ScreenPoint want = axis_by_axis(x, y, res, sat, f);
    ScreenPoint got{};
    if (to_pixel_inside(x, y, res, got)) {
      ASSERT_EQ(got, want) << std::hex << bits;
      ASSERT_TRUE(sat.total() == 0 && !f.any()) << std::hex << bits;
    } else {
      ASSERT_TRUE(x.to_double() < 0 || x.to_double() >= 320 || std::isnan(x.to_double())) << std::hex << bits;
    }
  }
}

// float18's inside test from the fields against the one on the exact double,
// on every encoding and sizes around the format's powers of two and range.
TEST(FloatToIntFloat18, InsideFromTheFieldsIsInsideOnTheDouble) {
  using gfx::float_to_int::detail::axis_inside;
  for (const int size : {-3, 0, 1, 2, 3, 240, 320, 4095, 4096, 4097, 8191, 8193, 65528, 65529, 1 << 20}) {
    for (std::uint32_t bits = 0; bits < (1u << 18); ++bits) {
      const Float18 v = Float18::from_bits(bits);
      const double d = v.to_double();
      const bool want = d >= 0.0 && d < size;
      int got = -7;
      ASSERT_EQ(axis_inside(v, size, got), want) << std::hex << bits << std::dec << " size " << size;
      ASSERT_EQ(got, want ? static_cast<int>(d) : -7) << std::hex << bits << std::dec << " size " << size;
    }
  }
}

TEST(FloatToIntPorts, FitsPortsChecksEveryCoordinateFitsItsWidth) {
  EXPECT_TRUE(fits_ports(Resolution{}));
  EXPECT_TRUE(fits_ports(Resolution{512, 256, 9, 8}));
  EXPECT_FALSE(fits_ports(Resolution{513, 240, 9, 8}));
  EXPECT_FALSE(fits_ports(Resolution{320, 257, 9, 8}));
  EXPECT_TRUE(fits_ports(Resolution{640, 480, 10, 9}));
  EXPECT_FALSE(fits_ports(Resolution{0, 240, 9, 8}));
  EXPECT_FALSE(fits_ports(Resolution{320, -1, 9, 8}));
}

TEST(FloatToIntCounts, AccumulateAndTotal) {
  SaturationCounts a, b;
  a.x_low = 1;
  a.y_high = 2;
  b.x_high = 3;
  b.y_low = 4;
  b.non_finite = 5;
  a += b;
  EXPECT_EQ(a.x_low, 1u);
  EXPECT_EQ(a.x_high, 3u);
  EXPECT_EQ(a.y_low, 4u);
  EXPECT_EQ(a.y_high, 2u);
  EXPECT_EQ(a.non_finite, 5u);
  EXPECT_EQ(a.total(), 15u);
}

}  // namespace
