// SPDX-License-Identifier: Apache-2.0
// Every float18 operation against the MPFR reference (mpfr_reference.h):
// value bits and flags must agree on every input. Inputs: all pairs of the
// structured set (1024 encodings -> 1,048,576 pairs), 300,000 uniform random
// pairs and 200,000 random pairs of nearby exponents, per operation; the
// conversions on every rounding edge of the float18 grid plus random inputs.
// Two mutant divisions that round twice show the harness catches a double
// rounding on these same inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "gfx/numeric/number_format.h"
#include "mpfr_reference.h"
#include "test_values.h"

namespace gfx::numeric::test {
namespace {

using N = NumberFormat<Float18>;
using BinaryFn = Float18 (*)(Float18, Float18, FloatFlags&);

struct Tally {
  std::uint64_t agree = 0;
  std::uint64_t mismatch = 0;
  std::string first;  // the first disagreement, for the failure message
};

std::string flags_text(const FloatFlags& f) {
  char buf[80];
  std::snprintf(buf, sizeof buf, "{ov %llu, un %llu, inv %llu, dz %llu}",
                static_cast<unsigned long long>(f.overflow), static_cast<unsigned long long>(f.underflow),
                static_cast<unsigned long long>(f.invalid), static_cast<unsigned long long>(f.div_by_zero));
  return buf;
}

std::string hex(std::uint64_t v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%05llx", static_cast<unsigned long long>(v));
  return buf;
}

// Counts one comparison; describe() (building the message) runs only for the
// first disagreement.
template <class Describe>
void note(Tally& t, bool ok, Describe describe) {
  if (ok) {
    ++t.agree;
    return;
  }
  if (t.mismatch++ == 0) t.first = describe();
}

// The harness: implementations of one binary operation against the
// reference, each pair's reference result computed once for all of them.
std::vector<Tally> check_binary(Mpfr18& ref, BinaryOp op, const std::vector<BinaryFn>& fns,
                                const std::vector<Pair18>& pairs) {
  std::vector<Tally> tallies(fns.size());
  for (const Pair18& pair : pairs) {
    const Float18 a = pair.first, b = pair.second;  // captured below: C++17 cannot capture a structured binding
    const Result18 want = ref.binary(op, a, b);
    for (std::size_t i = 0; i < fns.size(); ++i) {
      FloatFlags got_flags;
      const Float18 got = fns[i](a, b, got_flags);
      note(tallies[i], got == want.value && got_flags == want.flags, [&] {
        return std::string(op_name(op)) + "(" + hex(a.bits()) + ", " + hex(b.bits()) + ") = " + hex(got.bits()) +
               " " + flags_text(got_flags) + ", MPFR " + hex(want.value.bits()) + " " + flags_text(want.flags);
      });
    }
  }
  return tallies;
}

Float18 add18(Float18 a, Float18 b, FloatFlags& f) { return N::add(a, b, f); }
Float18 sub18(Float18 a, Float18 b, FloatFlags& f) { return N::sub(a, b, f); }
Float18 mul18(Float18 a, Float18 b, FloatFlags& f) { return N::mul(a, b, f); }
Float18 div18(Float18 a, Float18 b, FloatFlags& f) { return N::div(a, b, f); }

// Mutant 1: the quotient rounded to float32 first (24 bits < 2 * 13 + 1),
// then to float18.
Float18 div_through_float32(Float18 a, Float18 b, FloatFlags& f) {
  if (!a.is_finite() || !b.is_finite() || a.is_zero() || b.is_zero()) return N::div(a, b, f);
  const float q = static_cast<float>(a.to_double()) / static_cast<float>(b.to_double());
  return N::from_float(q, f);
}

// Mutant 2: the quotient rounded to 14 significant bits first.
Float18 div_through_14_bits(Float18 a, Float18 b, FloatFlags& f) {
  if (!a.is_finite() || !b.is_finite() || a.is_zero() || b.is_zero()) return N::div(a, b, f);
  int e = 0;
  const double m = std::frexp(a.to_double() / b.to_double(), &e);
  return N::from_double(std::ldexp(std::nearbyint(std::ldexp(m, 14)), e - 14), f);
}

class Float18Mpfr : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    pairs_ = new std::vector<Pair18>(all_pairs(structured_values()));
    const auto random = random_pairs(0x5EED0018u, 300000);
    const auto close = random_close_pairs(0xC105E018u, 200000);
    pairs_->insert(pairs_->end(), random.begin(), random.end());
    pairs_->insert(pairs_->end(), close.begin(), close.end());
  }
  static void TearDownTestSuite() {
    delete pairs_;
    pairs_ = nullptr;
  }
  static void expect_exact(BinaryOp op, BinaryFn fn) {
    Mpfr18 ref;
    const Tally t = check_binary(ref, op, {fn}, *pairs_).front();
    std::printf("[ MPFR     ] float18 %s: %llu agree, %llu mismatch\n", op_name(op),
                static_cast<unsigned long long>(t.agree), static_cast<unsigned long long>(t.mismatch));
    EXPECT_EQ(t.mismatch, 0u) << "first: " << t.first;
    EXPECT_EQ(t.agree, pairs_->size());
  }
  static std::vector<Pair18>* pairs_;
};

std::vector<Pair18>* Float18Mpfr::pairs_ = nullptr;

TEST_F(Float18Mpfr, AddIsCorrectlyRounded) { expect_exact(BinaryOp::add, add18); }
TEST_F(Float18Mpfr, SubIsCorrectlyRounded) { expect_exact(BinaryOp::sub, sub18); }
TEST_F(Float18Mpfr, MulIsCorrectlyRounded) { expect_exact(BinaryOp::mul, mul18); }
TEST_F(Float18Mpfr, DivIsCorrectlyRounded) { expect_exact(BinaryOp::div, div18); }

TEST_F(Float18Mpfr, HarnessCatchesDoubleRoundingInDivision) {
  Mpfr18 ref;
  const std::vector<Tally> t = check_binary(ref, BinaryOp::div, {div18, div_through_float32, div_through_14_bits}, *pairs_);
  const Tally &real = t[0], &via_float32 = t[1], &via_14_bits = t[2];
  std::printf("[ MPFR     ] div mismatches: real %llu, through float32 %llu, through 14 bits %llu (of %zu)\n",
              static_cast<unsigned long long>(real.mismatch), static_cast<unsigned long long>(via_float32.mismatch),
              static_cast<unsigned long long>(via_14_bits.mismatch), pairs_->size());
  EXPECT_EQ(real.mismatch, 0u) << real.first;
  EXPECT_GT(via_float32.mismatch, 0u);
  EXPECT_GT(via_14_bits.mismatch, 0u);
  if (via_float32.mismatch > 0) std::printf("[ MPFR     ] e.g. %s\n", via_float32.first.c_str());
}

TEST_F(Float18Mpfr, ComparisonsMatchMpfr) {
  Mpfr18 ref;
  Tally t;
  for (const Pair18& pair : *pairs_) {
    const Float18 a = pair.first, b = pair.second;  // captured below, as above
    const CompareResult want = ref.compare(a, b);
    FloatFlags lt_f, le_f, gt_f, ge_f;
    const bool lt = N::lt(a, b, lt_f), le = N::le(a, b, le_f), gt = N::gt(a, b, gt_f), ge = N::ge(a, b, ge_f);
    FloatFlags want_f;
    want_f.invalid = want.unordered ? 1 : 0;  // each ordered compare with a NaN
    const Ordering o = compare(a, b);
    const Ordering want_o = want.unordered ? Ordering::unordered
                            : want.lt      ? Ordering::less
                            : want.gt      ? Ordering::greater
                                           : Ordering::equal;
    const bool ok = lt == want.lt && le == want.le && gt == want.gt && ge == want.ge &&
                    equal(a, b) == want.eq && o == want_o && lt_f == want_f && le_f == want_f &&
                    gt_f == want_f && ge_f == want_f;
    note(t, ok, [&] { return "compare(" + hex(a.bits()) + ", " + hex(b.bits()) + ")"; });
  }
  std::printf("[ MPFR     ] float18 compare: %llu agree, %llu mismatch\n", static_cast<unsigned long long>(t.agree),
              static_cast<unsigned long long>(t.mismatch));
  EXPECT_EQ(t.mismatch, 0u) << t.first;
}

// Doubles on every rounding edge of the float18 grid: for each 13-bit
// significand at exponents -16 .. 16 (one beyond each end of the normal
// range), the grid value, the midpoint to the next one and the doubles
// either side of that midpoint, both signs; then specials and random doubles.
std::vector<double> conversion_doubles() {
  std::vector<double> v;
  for (int e = -16; e <= 16; ++e) {
    for (int s = 4096; s < 8192; ++s) {
      const double x = std::ldexp(s, e - 12);
      const double mid = std::ldexp(2 * s + 1, e - 13);
      for (double d : {x, mid, std::nextafter(mid, 0.0), std::nextafter(mid, INFINITY)}) {
        v.push_back(d);
        v.push_back(-d);
      }
    }
  }
  const double inf = std::numeric_limits<double>::infinity();
  for (double d : {0.0, -0.0, inf, -inf, std::numeric_limits<double>::max(), std::numeric_limits<double>::min(),
                   std::numeric_limits<double>::denorm_min(), -std::numeric_limits<double>::denorm_min()})
    v.push_back(d);
  for (std::uint64_t nan : {0x7FF8000000000000ull, 0xFFF8000000000000ull, 0x7FF0000000000001ull,
                            0x7FF0010000000000ull, 0xFFFFFFFFFFFFFFFFull, 0x7FF4560000000000ull}) {
    double d;
    std::memcpy(&d, &nan, sizeof d);
    v.push_back(d);
  }
  std::mt19937_64 rng(0xD0B1E018u);
  std::uniform_int_distribution<int> exponent(-30, 20);
  for (int i = 0; i < 300000; ++i) {
    const std::uint64_t r = rng();
    const double m = 1.0 + static_cast<double>(r >> 12) * 0x1p-52;
    v.push_back(std::ldexp((r & 1) ? -m : m, exponent(rng)));
  }
  for (int i = 0; i < 100000; ++i) {  // any bit pattern: NaN payloads, subnormals, huge
    const std::uint64_t r = rng();
    double d;
    std::memcpy(&d, &r, sizeof d);
    v.push_back(d);
  }
  return v;
}

std::vector<float> conversion_floats() {
  std::vector<float> v;
  for (int e = -16; e <= 16; ++e) {
    for (int s = 4096; s < 8192; ++s) {
      const float x = std::ldexp(static_cast<float>(s), e - 12);
      const float mid = std::ldexp(static_cast<float>(2 * s + 1), e - 13);  // 14 bits: exact in float
      for (float d : {x, mid, std::nextafter(mid, 0.0f), std::nextafter(mid, INFINITY)}) {
        v.push_back(d);
        v.push_back(-d);
      }
    }
  }
  std::mt19937_64 rng(0xF1047018u);
  for (int i = 0; i < 300000; ++i) {  // any bit pattern, half of them near the float18 range
    std::uint32_t r = static_cast<std::uint32_t>(rng());
    if (i % 2 == 0) r = (r & 0x807FFFFFu) | (static_cast<std::uint32_t>(127 - 30 + rng() % 51) << 23);
    float f;
    std::memcpy(&f, &r, sizeof f);
    v.push_back(f);
  }
  return v;
}

TEST(Float18MpfrConversion, FromDoubleIsCorrectlyRounded) {
  Mpfr18 ref;
  Tally t;
  for (double d : conversion_doubles()) {
    FloatFlags f;
    const Float18 got = N::from_double(d, f);
    const Result18 want = ref.from_double(d);
    note(t, got == want.value && f == want.flags, [&] {
      return std::to_string(d) + " -> " + hex(got.bits()) + flags_text(f) + ", MPFR " + hex(want.value.bits()) +
             flags_text(want.flags);
    });
  }
  std::printf("[ MPFR     ] float18 from_double: %llu agree, %llu mismatch\n",
              static_cast<unsigned long long>(t.agree), static_cast<unsigned long long>(t.mismatch));
  EXPECT_EQ(t.mismatch, 0u) << t.first;
  EXPECT_GT(t.agree, 1000000u);
}

TEST(Float18MpfrConversion, FromFloatIsCorrectlyRounded) {
  Mpfr18 ref;
  Tally t;
  for (float d : conversion_floats()) {
    FloatFlags f;
    const Float18 got = N::from_float(d, f);
    const Result18 want = ref.from_float(d);
    note(t, got == want.value && f == want.flags, [&] {
      return std::to_string(d) + " -> " + hex(got.bits()) + flags_text(f) + ", MPFR " + hex(want.value.bits()) +
             flags_text(want.flags);
    });
  }
  std::printf("[ MPFR     ] float18 from_float: %llu agree, %llu mismatch\n",
              static_cast<unsigned long long>(t.agree), static_cast<unsigned long long>(t.mismatch));
  EXPECT_EQ(t.mismatch, 0u) << t.first;
  EXPECT_GT(t.agree, 1000000u);
}

TEST(Float18MpfrConversion, ToIntFloorOnEveryEncoding) {
  Mpfr18 ref;
  Tally t;
  for (std::uint32_t bits = 0; bits <= Float18::kMask; ++bits) {
    const Float18 x = Float18::from_bits(bits);
    FloatFlags f;
    const std::int32_t got = N::to_int_floor(x, f);
    const IntResult want = ref.to_int_floor(x);
    note(t, got == want.value && f == want.flags,
         [&] { return "to_int_floor(" + hex(bits) + ") = " + std::to_string(got); });
  }
  std::printf("[ MPFR     ] float18 to_int_floor: %llu agree, %llu mismatch\n",
              static_cast<unsigned long long>(t.agree), static_cast<unsigned long long>(t.mismatch));
  EXPECT_EQ(t.mismatch, 0u) << t.first;
  EXPECT_EQ(t.agree, 1u << 18);
}

}  // namespace
}  // namespace gfx::numeric::test
