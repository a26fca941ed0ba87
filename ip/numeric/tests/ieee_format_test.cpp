// SPDX-License-Identifier: Apache-2.0
// NumberFormat<float> and NumberFormat<double>: the values are native IEEE
// arithmetic bit for bit, and the four flags are what the interface defines
// -- checked case by case and, on seeded random operands, against the flags
// the FPU itself raises (overflow, invalid, divide-by-zero exactly;
// underflow up to IEEE's "only when inexact" rule).
#include <gtest/gtest.h>

#include <cfenv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <type_traits>

#include "gfx/numeric/number_format.h"
#include "mpfr_reference.h"

namespace gfx::numeric {
namespace {

template <class F>
using Bits = std::conditional_t<sizeof(F) == 4, std::uint32_t, std::uint64_t>;

template <class F>
Bits<F> bits_of(F v) {
  Bits<F> u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

template <class F>
F from_bits(Bits<F> u) {
  F v;
  std::memcpy(&v, &u, sizeof v);
  return v;
}

// Same value (bit for bit), or both NaN.
template <class F>
bool same(F a, F b) {
  return (std::isnan(a) && std::isnan(b)) || bits_of(a) == bits_of(b);
}

// Operands: one in four a special value, the rest any bit pattern (so
// subnormals, huge and tiny values meet), NaNs made quiet: a signalling NaN
// operand would raise invalid in the FPU, and the interface has no such case.
template <class F>
F random_operand(std::mt19937_64& rng) {
  using L = std::numeric_limits<F>;
  static const F specials[] = {F(0), -F(0), F(1), -F(1), L::infinity(), -L::infinity(), L::quiet_NaN(),
                               L::max(), -L::max(), L::min(), -L::min(), L::denorm_min(), F(0.5), F(3)};
  const std::uint64_t r = rng();
  if (r % 4 == 0) return specials[(r >> 8) % (sizeof specials / sizeof specials[0])];
  F v = from_bits<F>(static_cast<Bits<F>>(rng()));
  if (std::isnan(v)) v = from_bits<F>(bits_of(v) | bits_of(L::quiet_NaN()));
  return v;
}

enum class Op { add, sub, mul, div };

// The native operation, isolated between the flag reads: volatile operands
// and result keep the compiler from moving it across feclearexcept and
// fetestexcept.
template <class F>
__attribute__((noinline)) F native(Op op, F a, F b, int& raised) {
  volatile F x = a, y = b;
  std::feclearexcept(FE_ALL_EXCEPT);
  volatile F r;
  switch (op) {
    case Op::add: r = x + y; break;
    case Op::sub: r = x - y; break;
    case Op::mul: r = x * y; break;
    case Op::div: r = x / y; break;
  }
  raised = std::fetestexcept(FE_ALL_EXCEPT);
  return r;
}

template <class F>
F via_interface(Op op, F a, F b, FloatFlags& f) {
  using N = NumberFormat<F>;
  switch (op) {
    case Op::add: return N::add(a, b, f);
    case Op::sub: return N::sub(a, b, f);
    case Op::mul: return N::mul(a, b, f);
    case Op::div: break;
  }
  return N::div(a, b, f);
}

template <class F>
class IeeeFormatTest : public ::testing::Test {};
using IeeeTypes = ::testing::Types<float, double>;
TYPED_TEST_SUITE(IeeeFormatTest, IeeeTypes);

TYPED_TEST(IeeeFormatTest, ValuesAreNativeArithmeticAndFlagsAreTheFpus) {
  using F = TypeParam;
  std::mt19937_64 rng(sizeof(F) == 4 ? 0xF10A7032u : 0xD0B1E064u);
  int checked = 0, overflows = 0, underflows = 0, invalids = 0, div_by_zeros = 0;
  for (int i = 0; i < 50000; ++i) {
    const F a = random_operand<F>(rng), b = random_operand<F>(rng);
    for (Op op : {Op::add, Op::sub, Op::mul, Op::div}) {
      int raised = 0;
      const F want = native(op, a, b, raised);
      FloatFlags f;
      const F got = via_interface(op, a, b, f);
      ASSERT_TRUE(same(got, want)) << a << " op" << static_cast<int>(op) << " " << b;
      ASSERT_EQ(f.overflow != 0, (raised & FE_OVERFLOW) != 0) << a << " op" << static_cast<int>(op) << " " << b;
      ASSERT_EQ(f.invalid != 0, (raised & FE_INVALID) != 0) << a << " op" << static_cast<int>(op) << " " << b;
      ASSERT_EQ(f.div_by_zero != 0, (raised & FE_DIVBYZERO) != 0) << a << " op" << static_cast<int>(op) << " " << b;
      // The interface counts every tiny result; IEEE only inexact ones.
      if (raised & FE_UNDERFLOW) {
        ASSERT_TRUE(f.underflow != 0 || std::fabs(got) == std::numeric_limits<F>::min()) << a << " " << b;
      }
      if (f.underflow != 0 && (raised & FE_INEXACT)) {
        ASSERT_TRUE(raised & FE_UNDERFLOW) << a << " op" << static_cast<int>(op) << " " << b;
      }
      ASSERT_LE(f.total(), 1u);
      overflows += f.overflow != 0;
      underflows += f.underflow != 0;
      invalids += f.invalid != 0;
      div_by_zeros += f.div_by_zero != 0;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 200000);
  // The random operands exercised every flag.
  EXPECT_GT(overflows, 1000);
  EXPECT_GT(underflows, 1000);
  EXPECT_GT(invalids, 100);
  EXPECT_GT(div_by_zeros, 100);
}

TYPED_TEST(IeeeFormatTest, ComparisonsConversionsAndNegationAreNative) {
  using F = TypeParam;
  using N = NumberFormat<F>;
  std::mt19937_64 rng(0xC0FFEEu + sizeof(F));
  for (int i = 0; i < 50000; ++i) {
    const F a = random_operand<F>(rng), b = random_operand<F>(rng);
    FloatFlags f;
    ASSERT_EQ(N::lt(a, b, f), a < b);
    ASSERT_EQ(N::le(a, b, f), a <= b);
    ASSERT_EQ(N::gt(a, b, f), a > b);
    ASSERT_EQ(N::ge(a, b, f), a >= b);
    ASSERT_EQ(f.invalid, (std::isnan(a) || std::isnan(b)) ? 4u : 0u);
    ASSERT_EQ(f.total(), f.invalid);
    ASSERT_EQ(bits_of(N::neg(a)), bits_of(static_cast<F>(-a)));
    ASSERT_TRUE(same(static_cast<F>(N::to_double(a)), a));
    ASSERT_EQ(N::is_nan(a), std::isnan(a));
    ASSERT_EQ(N::is_finite(a), std::isfinite(a));
    const double d = from_bits<double>(rng());
    FloatFlags g;
    ASSERT_TRUE(same(N::from_double(d, g), static_cast<F>(d)));
    const float s = from_bits<float>(static_cast<std::uint32_t>(rng()));
    ASSERT_TRUE(same(N::from_float(s, g), static_cast<F>(s)));
  }
  EXPECT_EQ(N::zero(), F(0));
  EXPECT_FALSE(std::signbit(N::zero()));
  EXPECT_EQ(N::one(), F(1));
}

TYPED_TEST(IeeeFormatTest, FlagCases) {
  using F = TypeParam;
  using N = NumberFormat<F>;
  using L = std::numeric_limits<F>;
  const F max = L::max(), min = L::min(), inf = L::infinity(), nan = L::quiet_NaN();
  const auto flags_of = [](auto op) {
    FloatFlags f;
    op(f);
    return f;
  };
  // Overflow: finite operands, infinite result.
  EXPECT_EQ(flags_of([&](FloatFlags& f) { EXPECT_EQ(N::mul(max, F(2), f), inf); }).overflow, 1u);
  EXPECT_EQ(flags_of([&](FloatFlags& f) { EXPECT_EQ(N::add(max, max, f), inf); }).overflow, 1u);
  EXPECT_EQ(flags_of([&](FloatFlags& f) { EXPECT_EQ(N::sub(-max, max, f), -inf); }).overflow, 1u);
  EXPECT_EQ(flags_of([&](FloatFlags& f) { EXPECT_EQ(N::div(max, F(0.5), f), inf); }).overflow, 1u);
  EXPECT_FALSE(flags_of([&](FloatFlags& f) { EXPECT_EQ(N::add(inf, F(1), f), inf); }).any());
  EXPECT_FALSE(flags_of([&](FloatFlags& f) { EXPECT_EQ(N::mul(inf, max, f), inf); }).any());
  // Underflow: a non-zero result below the smallest normal, or a product or
  // quotient of non-zero finite operands that became zero.
  EXPECT_EQ(flags_of([&](FloatFlags& f) { EXPECT_EQ(N::div(min, F(4), f), min / F(4)); }).underflow, 1u);
  EXPECT_EQ(flags_of([&](FloatFlags& f) { EXPECT_EQ(N::mul(min, min, f), F(0)); }).underflow, 1u);
  EXPECT_EQ(flags_of([&](FloatFlags& f) { EXPECT_EQ(N::div(L::denorm_min(), F(4), f), F(0)); }).underflow, 1u);
  EXPECT_EQ(flags_of([&](FloatFlags& f) { N::sub(min * F(1.5), min, f); }).underflow, 1u);  // exact, subnormal
  EXPECT_FALSE(flags_of([&](FloatFlags& f) { EXPECT_EQ(N::mul(F(0), min, f), F(0)); }).any());
  EXPECT_FALSE(flags_of([&](FloatFlags& f) { EXPECT_EQ(N::div(F(1), inf, f), F(0)); }).any());
  EXPECT_FALSE(flags_of([&](FloatFlags& f) { EXPECT_EQ(N::sub(F(3), F(3), f), F(0)); }).any());
  EXPECT_FALSE(flags_of([&](FloatFlags& f) { EXPECT_EQ(N::mul(min, F(1), f), min); }).any());
  // Invalid: a NaN made from non-NaN operands, or an ordered compare with NaN.
  EXPECT_EQ(flags_of([&](FloatFlags& f) { EXPECT_TRUE(std::isnan(N::sub(inf, inf, f))); }).invalid, 1u);
  EXPECT_EQ(flags_of([&](FloatFlags& f) { EXPECT_TRUE(std::isnan(N::mul(F(0), -inf, f))); }).invalid, 1u);
  EXPECT_EQ(flags_of([&](FloatFlags& f) { EXPECT_TRUE(std::isnan(N::div(F(0), F(0), f))); }).invalid, 1u);
  EXPECT_EQ(flags_of([&](FloatFlags& f) { EXPECT_TRUE(std::isnan(N::div(inf, -inf, f))); }).invalid, 1u);
  EXPECT_EQ(flags_of([&](FloatFlags& f) { EXPECT_FALSE(N::lt(nan, F(1), f)); }).invalid, 1u);
  EXPECT_EQ(flags_of([&](FloatFlags& f) { EXPECT_FALSE(N::ge(F(1), nan, f)); }).invalid, 1u);
  EXPECT_FALSE(flags_of([&](FloatFlags& f) { EXPECT_TRUE(std::isnan(N::add(nan, F(1), f))); }).any());
  // Divide by zero: finite non-zero / zero.
  const FloatFlags dz = flags_of([&](FloatFlags& f) { EXPECT_EQ(N::div(F(1), F(0), f), inf); });
  EXPECT_EQ(dz.div_by_zero, 1u);
  EXPECT_EQ(dz.total(), 1u);
  EXPECT_EQ(flags_of([&](FloatFlags& f) { EXPECT_EQ(N::div(-min, F(0), f), -inf); }).div_by_zero, 1u);
  EXPECT_EQ(flags_of([&](FloatFlags& f) { EXPECT_EQ(N::div(F(1), -F(0), f), -inf); }).div_by_zero, 1u);
  EXPECT_FALSE(flags_of([&](FloatFlags& f) { EXPECT_EQ(N::div(inf, F(0), f), inf); }).any());
  // Conversions.
  EXPECT_FALSE(flags_of([&](FloatFlags& f) { EXPECT_EQ(N::from_double(0.1, f), static_cast<F>(0.1)); }).any());
  EXPECT_FALSE(flags_of([&](FloatFlags& f) { EXPECT_EQ(N::from_float(3.5f, f), F(3.5)); }).any());
  if constexpr (std::is_same_v<F, float>) {
    EXPECT_EQ(flags_of([&](FloatFlags& f) { EXPECT_EQ(N::from_double(1e300, f), inf); }).overflow, 1u);
    EXPECT_EQ(flags_of([&](FloatFlags& f) { EXPECT_EQ(N::from_double(-1e39, f), -inf); }).overflow, 1u);
    EXPECT_EQ(flags_of([&](FloatFlags& f) { N::from_double(1e-40, f); }).underflow, 1u);  // subnormal float
    EXPECT_EQ(flags_of([&](FloatFlags& f) { EXPECT_EQ(N::from_double(1e-50, f), F(0)); }).underflow, 1u);
    EXPECT_FALSE(flags_of([&](FloatFlags& f) { EXPECT_EQ(N::from_double(-0.0, f), F(0)); }).any());
    EXPECT_FALSE(flags_of([&](FloatFlags& f) { N::from_double(HUGE_VAL, f); }).any());
  }
}

TYPED_TEST(IeeeFormatTest, ConversionToIntegerMatchesMpfr) {
  using F = TypeParam;
  using N = NumberFormat<F>;
  test::Mpfr18 ref;
  std::mt19937_64 rng(0x1A7F100Fu + sizeof(F));
  std::uniform_real_distribution<double> near_range(-3e9, 3e9);
  for (int i = 0; i < 100000; ++i) {
    const F v = (i % 2 == 0) ? random_operand<F>(rng) : static_cast<F>(near_range(rng));
    FloatFlags f;
    const std::int32_t got = N::to_int_floor(v, f);
    const test::IntResult want = ref.to_int_floor(static_cast<double>(v));
    ASSERT_EQ(got, want.value) << v;
    ASSERT_EQ(f, want.flags) << v;
  }
  const auto floor_of = [](F v, std::uint64_t want_invalid) {
    FloatFlags f;
    const std::int32_t r = N::to_int_floor(v, f);
    EXPECT_EQ(f.invalid, want_invalid) << v;
    return r;
  };
  constexpr std::int32_t kMax = std::numeric_limits<std::int32_t>::max(), kMin = std::numeric_limits<std::int32_t>::min();
  EXPECT_EQ(floor_of(F(-0.5), 0), -1);
  EXPECT_EQ(floor_of(F(2147483648.0), 1), kMax);
  EXPECT_EQ(floor_of(F(-2147483648.0), 0), kMin);
  EXPECT_EQ(floor_of(std::numeric_limits<F>::infinity(), 1), kMax);
  EXPECT_EQ(floor_of(-std::numeric_limits<F>::infinity(), 1), kMin);
  EXPECT_EQ(floor_of(std::numeric_limits<F>::quiet_NaN(), 1), 0);
  EXPECT_EQ(floor_of(-std::numeric_limits<F>::denorm_min(), 0), -1);
  if constexpr (std::is_same_v<F, double>) {
    EXPECT_EQ(floor_of(2147483647.75, 0), kMax);
    EXPECT_EQ(floor_of(-2147483648.25, 1), kMin);
  }
}

}  // namespace
}  // namespace gfx::numeric
