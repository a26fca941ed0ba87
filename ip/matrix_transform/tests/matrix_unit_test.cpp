// SPDX-License-Identifier: Apache-2.0
// Tests of the matrix transformation unit's arithmetic (matrix_unit.h) in
// every number format, and bit-exact float18 results for its fixed order.
#include "gfx/matrix_transform/matrix_unit.h"

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <random>

#include <gtest/gtest.h>

namespace {

using gfx::matrix_transform::Mat4;
using gfx::numeric::Float18;
using gfx::numeric::FloatFlags;
using gfx::numeric::NumberFormat;
using gfx::numeric::Vec4;
namespace mt = gfx::matrix_transform;

template <class T>
struct Limits;
template <>
struct Limits<Float18> {
  static double max_finite() { return Float18::kMaxFinite; }
};
template <>
struct Limits<float> {
  static double max_finite() { return FLT_MAX; }
};
template <>
struct Limits<double> {
  static double max_finite() { return DBL_MAX; }
};

template <class T>
T num(double v) {
  FloatFlags f;
  return NumberFormat<T>::from_double(v, f);
}

template <class T>
Vec4<T> vec(double x, double y, double z, double w) {
  return {num<T>(x), num<T>(y), num<T>(z), num<T>(w)};
}

template <class T>
Mat4<T> identity() {
  Mat4<T> m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[r][c] = r == c ? NumberFormat<T>::one() : NumberFormat<T>::zero();
  return m;
}

template <class T>
Mat4<T> filled(double v) {
  Mat4<T> m;
  for (auto& row : m) row.fill(num<T>(v));
  return m;
}

template <class T>
double d(T v) {
  return NumberFormat<T>::to_double(v);
}

template <class T>
class MatrixUnitTest : public ::testing::Test {};
using NumberTypes = ::testing::Types<Float18, float, double>;
TYPED_TEST_SUITE(MatrixUnitTest, NumberTypes);

TYPED_TEST(MatrixUnitTest, IdentityReturnsTheVertexBitForBit) {
  using T = TypeParam;
  std::mt19937 rng(1234);
  std::uniform_real_distribution<double> u(-1000.0, 1000.0);
  for (int i = 0; i < 1000; ++i) {
    const Vec4<T> v = vec<T>(u(rng), u(rng), u(rng), u(rng));
    FloatFlags f;
    EXPECT_EQ(mt::multiply(identity<T>(), v, f), v);
    EXPECT_FALSE(f.any());
  }
}

TYPED_TEST(MatrixUnitTest, ThesisFigure4_3AllOnesGivesFourInEveryRow) {
  // Thesis Fig. 4.3: every matrix element and vertex component 0x0F000 = 1.0.
  using T = TypeParam;
  using N = NumberFormat<T>;
  Mat4<T> m;
  for (auto& row : m) row.fill(N::one());
  const Vec4<T> v{N::one(), N::one(), N::one(), N::one()};
  FloatFlags f;
  const Vec4<T> r = mt::multiply(m, v, f);
  EXPECT_EQ(r, vec<T>(4.0, 4.0, 4.0, 4.0));
  EXPECT_FALSE(f.any());
}

TYPED_TEST(MatrixUnitTest, RowsGiveXYZWInOrder) {
  using T = TypeParam;
  Mat4<T> m = filled<T>(0.0);
  m[0][1] = num<T>(2.0);  // x' = 2y
  m[1][2] = num<T>(3.0);  // y' = 3z
  m[2][3] = num<T>(5.0);  // z' = 5w
  m[3][0] = num<T>(7.0);  // w' = 7x
  FloatFlags f;
  EXPECT_EQ(mt::multiply(m, vec<T>(1.0, 2.0, 3.0, 4.0), f), vec<T>(4.0, 9.0, 20.0, 7.0));
}

TYPED_TEST(MatrixUnitTest, HugeEntriesOverflow) {
  using T = TypeParam;
  const double big = Limits<T>::max_finite();
  FloatFlags f;
  const Vec4<T> r = mt::multiply(filled<T>(big), vec<T>(2.0, 2.0, 2.0, 2.0), f);
  EXPECT_GE(f.overflow, 4u);  // at least one per row
  EXPECT_FALSE(NumberFormat<T>::is_finite(r.x));
  EXPECT_GT(d(r.x), 0.0);
  EXPECT_EQ(f.div_by_zero, 0u);
}

TYPED_TEST(MatrixUnitTest, DivisionByZeroWAndZeroOverZero) {
  using T = TypeParam;
  using N = NumberFormat<T>;
  FloatFlags f;
  const Vec4<T> r = mt::transform(identity<T>(), vec<T>(1.0, 0.0, -2.0, 0.0), true, f);
  EXPECT_EQ(f.div_by_zero, 2u);  // 1/0 and -2/0
  EXPECT_EQ(f.invalid, 1u);      // 0/0
  EXPECT_EQ(d(r.x), HUGE_VAL);
  EXPECT_TRUE(N::is_nan(r.y));
  EXPECT_EQ(d(r.z), -HUGE_VAL);
  EXPECT_EQ(r.w, N::one());
}

TYPED_TEST(MatrixUnitTest, NormalizeDividesXYZByWAndSetsWToExactlyOne) {
  using T = TypeParam;
  using N = NumberFormat<T>;
  const Vec4<T> v = vec<T>(2.0, -4.0, 7.0, 3.0);
  FloatFlags f, g;
  const Vec4<T> r = mt::normalize(v, f);
  EXPECT_EQ(r.x, N::div(v.x, v.w, g));
  EXPECT_EQ(r.y, N::div(v.y, v.w, g));
  EXPECT_EQ(r.z, N::div(v.z, v.w, g));
  EXPECT_EQ(r.w, N::one());
  EXPECT_NEAR(d(r.x), 2.0 / 3.0, 1e-3);
  // w := 1.0 whatever w was, as the VHDL's divw_rslt <= "00" & x"F000".
  EXPECT_EQ(mt::normalize(vec<T>(1.0, 1.0, 1.0, -0.125), f).w, N::one());
  EXPECT_EQ(mt::normalize(vec<T>(1.0, 1.0, 1.0, 0.0), f).w, N::one());
}

TYPED_TEST(MatrixUnitTest, TransformIsMultiplyThenOptionalNormalize) {
  using T = TypeParam;
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int i = 0; i < 200; ++i) {
    Mat4<T> m;
    for (auto& row : m)
      for (auto& e : row) e = num<T>(u(rng));
    const Vec4<T> v = vec<T>(u(rng), u(rng), u(rng), 1.0);
    FloatFlags f1, f2, f3;
    const Vec4<T> p = mt::multiply(m, v, f1);
    EXPECT_EQ(mt::transform(m, v, false, f2), p);
    EXPECT_EQ(f1, f2);
    const Vec4<T> n = mt::normalize(p, f1);
    EXPECT_EQ(mt::transform(m, v, true, f3), n);
    EXPECT_EQ(f1, f3);
  }
}

TYPED_TEST(MatrixUnitTest, HostRowsConvertElementByElement) {
  using T = TypeParam;
  std::array<std::array<float, 4>, 4> rows{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) rows[r][c] = static_cast<float>(r * 4 + c) + 0.5f;
  FloatFlags f;
  const Mat4<T> m = mt::matrix_from_rows<T>(rows, f);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_EQ(d(m[r][c]), r * 4 + c + 0.5) << r << "," << c;
  EXPECT_FALSE(f.any());
  const Vec4<T> v = mt::vertex_from_float<T>(1.5f, -2.0f, 0.25f, 1.0f, f);
  EXPECT_EQ(v, vec<T>(1.5, -2.0, 0.25, 1.0));
}

// ---- float18: the fixed operation order, bit for bit ----------------------

Float18 bits(std::uint32_t b) { return Float18::from_bits(b); }

TEST(MatrixUnitFloat18, ConvertersRoundFloat32ToNearestEven) {
  FloatFlags f;
  // 1 + 2^-13 is half an ulp above 1.0: the tie goes to the even 1.0.
  const Vec4<Float18> v = mt::vertex_from_float<Float18>(1.0f + 0x1p-13f, 1.0f + 0x3p-13f,
                                                        70000.0f, 1.0f, f);
  EXPECT_EQ(v.x, bits(0x0F000));
  EXPECT_EQ(v.y, bits(0x0F002));  // 1 + 3*2^-13 ties up to 1 + 2^-11
  EXPECT_EQ(v.z, bits(Float18::kInfinity));
  EXPECT_EQ(f.overflow, 1u);
}

TEST(MatrixUnitFloat18, ThesisFigure4_3ResultIs0x11000) {
  Mat4<Float18> m;
  for (auto& row : m) row.fill(bits(0x0F000));
  const Vec4<Float18> v{bits(0x0F000), bits(0x0F000), bits(0x0F000), bits(0x0F000)};
  FloatFlags f;
  const Vec4<Float18> r = mt::multiply(m, v, f);
  for (Float18 c : {r.x, r.y, r.z, r.w}) EXPECT_EQ(c.bits(), 0x11000u);
}

TEST(MatrixUnitFloat18, OperationOrderMatters) {
  // Row (1, 1, 1, 1) against (4096, 0.5, 0.5, 0.5); the exact sum is 4097.5.
  // ulp(4096) = 1, so 4096 + 0.5 ties back to 4096.
  using N = NumberFormat<Float18>;
  FloatFlags f;
  const Mat4<Float18> m = mt::matrix_from_rows<Float18>(
      {{{1.0f, 1.0f, 1.0f, 1.0f}, {0.0f, 0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f, 1.0f}}},
      f);
  const Vec4<Float18> v = vec<Float18>(4096.0, 0.5, 0.5, 0.5);
  // Ours, the adder tree: (4096 + 0.5) + (0.5 + 0.5) = 4096 + 1 = 4097.
  const Vec4<Float18> r = mt::multiply(m, v, f);
  EXPECT_EQ(r.x.bits(), 0x1B001u);
  EXPECT_EQ(d(r.x), 4097.0);
  // A left-to-right chain gives 4096, a right-to-left chain 4098 (the
  // correctly rounded 4097.5): neither is what the hardware computes.
  const Float18 a = num<Float18>(4096.0), h = num<Float18>(0.5);
  const Float18 left = N::add(N::add(N::add(a, h, f), h, f), h, f);
  const Float18 right = N::add(N::add(N::add(h, h, f), h, f), a, f);
  EXPECT_EQ(left.bits(), 0x1B000u);
  EXPECT_EQ(right.bits(), 0x1B002u);
  EXPECT_NE(left, r.x);
  EXPECT_NE(right, r.x);
}

// Golden bits from an independent exact-rational float18 emulation
// (float32 literal -> float18, then the adder tree, each step rounded to
// nearest even).
TEST(MatrixUnitFloat18, KnownResultsRotationWithTranslation) {
  FloatFlags f;
  const Mat4<Float18> m = mt::matrix_from_rows<Float18>(
      {{{0.8660254f, -0.5f, 0.0f, 1.5f},
        {0.5f, 0.8660254f, 0.0f, -2.25f},
        {0.0f, 0.0f, 1.0f, 3.0f},
        {0.0f, 0.0f, 0.0f, 1.0f}}},
      f);
  const Vec4<Float18> v = mt::vertex_from_float<Float18>(1.2345f, -6.789f, 0.1f, 1.0f, f);
  const Vec4<Float18> r = mt::multiply(m, v, f);
  EXPECT_EQ(r.x.bits(), 0x117DBu);  // 5.9638671875
  EXPECT_EQ(r.y.bits(), 0x31E0Cu);  // -7.51171875
  EXPECT_EQ(r.z.bits(), 0x108CDu);  // 3.10009765625
  EXPECT_EQ(r.w.bits(), 0x0F000u);
  EXPECT_FALSE(f.any());
}

TEST(MatrixUnitFloat18, KnownResultsProjectionWithDivide) {
  FloatFlags f;
  const Mat4<Float18> m = mt::matrix_from_rows<Float18>(
      {{{1.7320508f, 0.0f, 0.0f, 0.0f},
        {0.0f, 2.309401f, 0.0f, 0.0f},
        {0.0f, 0.0f, 1.0010010f, -0.1001001f},
        {0.0f, 0.0f, -1.0f, 0.0f}}},
      f);
  const Vec4<Float18> v = mt::vertex_from_float<Float18>(0.3f, -0.7f, -5.5f, 1.0f, f);
  const Vec4<Float18> p = mt::multiply(m, v, f);
  EXPECT_EQ(p.x.bits(), 0x0E0A0u);  // 0.51953125
  EXPECT_EQ(p.y.bits(), 0x2F9DEu);  // -1.61669921875
  EXPECT_EQ(p.z.bits(), 0x3166Cu);  // -5.60546875
  EXPECT_EQ(p.w.bits(), 0x11600u);  // 5.5
  const Vec4<Float18> r = mt::transform(m, v, true, f);
  EXPECT_EQ(r.x.bits(), 0x0B82Fu);  // 0.0944671630859375
  EXPECT_EQ(r.y.bits(), 0x2D2D0u);  // -0.2939453125
  EXPECT_EQ(r.z.bits(), 0x2F04Fu);  // -1.019287109375
  EXPECT_EQ(r.w.bits(), 0x0F000u);
  EXPECT_FALSE(f.any());
}

// Each float18 product of two 13-bit significands and each sum of two
// float18 values (exponents 2^-14 .. 2^15) is exact in double, so rounding
// the double result once with from_double is the correctly rounded float18
// operation: an independent model of the adder tree.
TEST(MatrixUnitFloat18, RandomVerticesMatchTheDocumentedTreeBitForBit) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(-100.0, 100.0);
  auto r18 = [](double v) { return num<Float18>(v); };
  for (int i = 0; i < 5000; ++i) {
    Mat4<Float18> m;
    for (auto& row : m)
      for (auto& e : row) e = r18(u(rng));
    const Vec4<Float18> v = vec<Float18>(u(rng), u(rng), u(rng), u(rng));
    FloatFlags f;
    const Vec4<Float18> r = mt::multiply(m, v, f);
    const Float18 got[4] = {r.x, r.y, r.z, r.w};
    const double in[4] = {d(v.x), d(v.y), d(v.z), d(v.w)};
    for (int row = 0; row < 4; ++row) {
      double p[4];
      for (int c = 0; c < 4; ++c) p[c] = d(r18(d(m[row][c]) * in[c]));
      const double want = d(r18(d(r18(p[0] + p[1])) + d(r18(p[2] + p[3]))));
      ASSERT_EQ(d(got[row]), want) << "vertex " << i << " row " << row;
    }
  }
}

}  // namespace
