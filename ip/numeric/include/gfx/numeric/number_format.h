// SPDX-License-Identifier: Apache-2.0
// One interface over the three number formats (float18, float32, double), so
// each algorithm core is a single template over its number type T:
//
//   using N = NumberFormat<T>;
//   T s = N::add(a, b, flags);
//
// Every operation takes the stage's FloatFlags and counts the exceptions the
// Xilinx Floating-Point Operator would raise. float32 and double keep IEEE
// behaviour (including subnormals); their flags are derived from operands and
// result: overflow = finite operands, infinite result; underflow = non-zero
// result below the smallest normal, or zero from non-zero product/quotient;
// invalid = NaN from non-NaN operands (and ordered compares with NaN);
// div_by_zero = finite non-zero / zero.
//
// to_int_floor(v, flags) is the conversion to integer (the float-to-fixed
// operator, rounding toward minus infinity as the float-to-integer stage
// needs): floor(v) as int32; NaN gives 0, and a value whose floor lies
// outside int32 (including +-inf) saturates to INT32_MAX / INT32_MIN; these
// three raise `invalid`. Every float18 finite value is in range.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <string_view>

#include "gfx/numeric/float18.h"
#include "gfx/numeric/float_flags.h"

namespace gfx::numeric {

template <class T>
struct NumberFormat;

namespace detail {
// floor(v) as int32, saturating, `invalid` on NaN or out of range (exact:
// floor of a double is exact and int32 bounds are doubles).
std::int32_t floor_to_int32(double v, FloatFlags& flags);
}  // namespace detail

template <>
struct NumberFormat<Float18> {
  using value_type = Float18;
  static constexpr std::string_view name = "float18";
  static Float18 from_float(float v, FloatFlags& f) { return Float18::from_float(v, f); }
  static Float18 from_double(double v, FloatFlags& f) { return Float18::from_double(v, f); }
  static double to_double(Float18 v) { return v.to_double(); }
  static Float18 add(Float18 a, Float18 b, FloatFlags& f) { return numeric::add(a, b, f); }
  static Float18 sub(Float18 a, Float18 b, FloatFlags& f) { return numeric::sub(a, b, f); }
  static Float18 mul(Float18 a, Float18 b, FloatFlags& f) { return numeric::mul(a, b, f); }
  static Float18 div(Float18 a, Float18 b, FloatFlags& f) { return numeric::div(a, b, f); }
  static Float18 neg(Float18 a) { return numeric::neg(a); }
  static std::int32_t to_int_floor(Float18 a, FloatFlags& f) { return detail::floor_to_int32(a.to_double(), f); }
  static bool lt(Float18 a, Float18 b, FloatFlags& f) { return less(a, b, f); }
  static bool le(Float18 a, Float18 b, FloatFlags& f) { return less_equal(a, b, f); }
  static bool gt(Float18 a, Float18 b, FloatFlags& f) { return less(b, a, f); }
  static bool ge(Float18 a, Float18 b, FloatFlags& f) { return less_equal(b, a, f); }
  static bool is_nan(Float18 a) { return a.is_nan(); }
  static bool is_finite(Float18 a) { return a.is_finite(); }
  static Float18 zero() { return Float18::from_bits(0); }
  static Float18 one() { return Float18::from_bits(Float18::kOne); }
};

namespace detail {

// IEEE binary formats (float, double) with flags derived from operands/result.
template <class F>
struct IeeeFormat {
  using value_type = F;
  static F from_float(float v, FloatFlags&) { return static_cast<F>(v); }
  static F from_double(double v, FloatFlags& f) {
    F r = static_cast<F>(v);
    if (std::isfinite(v) && std::isinf(r)) ++f.overflow;
    if (v != 0.0 && std::fabs(static_cast<double>(r)) < std::numeric_limits<F>::min()) ++f.underflow;
    return r;
  }
  static double to_double(F v) { return static_cast<double>(v); }
  // Each operation first asks whether its result is normal (finite, non-zero,
  // at least the smallest normal): then no flag can apply (NaN, infinity,
  // underflow and a division by zero all give other results), and the
  // operand checks are skipped.
  //
  // An exact zero result is the other common case (the view and projection
  // matrices are mostly zeros, so 7 of 16 products and many sums are 0), and
  // it has a short path too: note() raises nothing for r == 0 (not NaN, not
  // infinite, not a non-zero subnormal), so a zero sum raises nothing and a
  // zero product only the underflow of two non-zero finite operands. Same
  // flags as the full checks, without the isnan/isinf calls per operation.
  static F add(F a, F b, FloatFlags& f) { return check_sum(a, b, a + b, f); }
  static F sub(F a, F b, FloatFlags& f) { return check_sum(a, b, a - b, f); }
  static F mul(F a, F b, FloatFlags& f) {
    F r = a * b;
    if (is_normal_result(r)) return r;
    if (r == F(0)) {
      if (a != F(0) && b != F(0) && std::isfinite(a) && std::isfinite(b)) ++f.underflow;
      return r;
    }
    note(a, b, r, f);
    return r;
  }
  static F div(F a, F b, FloatFlags& f) {
    F r = a / b;
    if (is_normal_result(r)) return r;
    if (b == F(0) && a != F(0) && std::isfinite(a)) {
      ++f.div_by_zero;
      return r;
    }
    note(a, b, r, f);
    if (r == F(0) && a != F(0) && std::isfinite(a) && std::isfinite(b)) ++f.underflow;
    return r;
  }
  static F neg(F a) { return -a; }
  static std::int32_t to_int_floor(F a, FloatFlags& f) { return floor_to_int32(static_cast<double>(a), f); }
  static bool lt(F a, F b, FloatFlags& f) { return ordered(a, b, f) && a < b; }
  static bool le(F a, F b, FloatFlags& f) { return ordered(a, b, f) && a <= b; }
  static bool gt(F a, F b, FloatFlags& f) { return ordered(a, b, f) && a > b; }
  static bool ge(F a, F b, FloatFlags& f) { return ordered(a, b, f) && a >= b; }
  static bool is_nan(F a) { return std::isnan(a); }
  static bool is_finite(F a) { return std::isfinite(a); }
  static F zero() { return F(0); }
  static F one() { return F(1); }

 private:
  static bool ordered(F a, F b, FloatFlags& f) {
    if (std::isnan(a) || std::isnan(b)) {
      ++f.invalid;
      return false;
    }
    return true;
  }
  static void note(F a, F b, F r, FloatFlags& f) {
    if (std::isnan(r) && !std::isnan(a) && !std::isnan(b)) ++f.invalid;
    if (std::isinf(r) && std::isfinite(a) && std::isfinite(b)) ++f.overflow;
    if (r != F(0) && std::isfinite(r) && std::fabs(r) < std::numeric_limits<F>::min()) ++f.underflow;
  }
  static F check_sum(F a, F b, F r, FloatFlags& f) {
    if (!is_normal_result(r) && r != F(0)) note(a, b, r, f);  // a zero sum raises nothing
    return r;
  }
  static bool is_normal_result(F r) {
    const F m = std::fabs(r);
    return m >= std::numeric_limits<F>::min() && m <= std::numeric_limits<F>::max();
  }
};

}  // namespace detail

template <>
struct NumberFormat<float> : detail::IeeeFormat<float> {
  static constexpr std::string_view name = "float32";
};

template <>
struct NumberFormat<double> : detail::IeeeFormat<double> {
  static constexpr std::string_view name = "double";
};

// The configured format, for code that dispatches at run time.
enum class Format { float18, float32, float64 };
std::string_view format_name(Format f);          // "float18", "float32", "double"
bool parse_format(std::string_view s, Format& out);

template <class T>
struct FormatTag {
  using type = T;
};

// Calls fn(FormatTag<T>{}) with T the C++ type of the format, so a generic
// lambda can pick the template instance:
//   dispatch_format(f, [&](auto tag) { using T = typename decltype(tag)::type; ... });
template <class Fn>
decltype(auto) dispatch_format(Format f, Fn&& fn) {
  switch (f) {
    case Format::float18: return fn(FormatTag<Float18>{});
    case Format::float32: return fn(FormatTag<float>{});
    case Format::float64: break;
  }
  return fn(FormatTag<double>{});
}

}  // namespace gfx::numeric
