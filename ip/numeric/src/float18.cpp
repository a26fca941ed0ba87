// float18 conversions and arithmetic.
//
// Why computing in double and rounding once gives the correctly rounded
// float18 result:
// - add/sub: both operands have 13-bit significands and exponents in
//   [-14, 15]; their exact sum needs at most 13 + 29 + 1 = 43 bits, which a
//   53-bit double holds exactly. The only rounding is the final one.
// - mul: the exact product of two 13-bit significands has 26 bits: exact.
// - div: the quotient is rounded twice, first to 53 bits, then to 13. For
//   +, -, *, / double rounding is innocuous when the wider precision is at
//   least 2p + 1 bits (Figueroa, "When is double rounding innocuous?", 1995);
//   53 >= 2 * 13 + 1. float18 quotients also lie far inside double's normal
//   range (|q| in [2^-29, 2^30]), so double's subnormals never interfere.
// The tests check every result against MPFR as well.
#include "gfx/numeric/float18.h"

#include <cmath>
#include <cstring>

namespace gfx::numeric {

namespace {

constexpr std::uint32_t kQuietBit = 0x800;  // top fraction bit, as in IEEE

Float18 make(bool sign, std::uint32_t exponent, std::uint32_t fraction) {
  return Float18::from_bits((sign ? Float18::kSignBit : 0u) | (exponent << Float18::kFractionBits) | fraction);
}

Float18 canonical_nan() { return Float18::from_bits(Float18::kCanonicalNaN); }

}  // namespace

double Float18::to_double() const {
  const std::uint32_t e = exponent_field();
  const std::uint32_t f = fraction_field();
  const double s = sign() ? -1.0 : 1.0;
  if (e == 0) return s * 0.0;
  if (e == 31) {
    if (f == 0) return s * INFINITY;
    std::uint64_t u = 0x7FF0000000000000ull | (static_cast<std::uint64_t>(f) << 40);
    if (sign()) u |= 0x8000000000000000ull;
    double d;
    std::memcpy(&d, &u, sizeof d);
    return d;
  }
  return s * std::ldexp(static_cast<double>(4096u + f), static_cast<int>(e) - kBias - kFractionBits);
}

Float18 Float18::from_double(double v, FloatFlags& flags) {
  const bool neg = std::signbit(v);
  if (std::isnan(v)) {
    // The payload is the top 12 bits of the double's fraction (the inverse
    // of to_double), so every float18 NaN survives the round trip. Only when
    // those bits are all zero (they would spell infinity) does the result
    // fall back to the quiet bit.
    std::uint64_t u;
    std::memcpy(&u, &v, sizeof u);
    std::uint32_t payload = static_cast<std::uint32_t>((u >> 40) & kFractionMask);
    if (payload == 0) payload = kQuietBit;
    return make(neg, 31, payload);
  }
  if (std::isinf(v)) return make(neg, 31, 0);
  if (v == 0.0) return make(neg, 0, 0);

  int e2 = 0;
  const double m = std::frexp(std::fabs(v), &e2);  // |v| = m * 2^e2, m in [0.5, 1)
  // Significand with 12 fraction bits, rounded to nearest even (the default
  // rounding mode); m * 2^13 is exact.
  double sig = std::nearbyint(std::ldexp(m, 13));  // in [4096, 8192]
  int exponent = e2 - 1;                           // |v| = 1.f * 2^exponent
  if (sig >= 8192.0) {
    sig = 4096.0;
    ++exponent;
  }
  if (exponent > 15) {
    ++flags.overflow;
    return make(neg, 31, 0);
  }
  if (exponent < -14) {
    ++flags.underflow;
    return make(neg, 0, 0);
  }
  return make(neg, static_cast<std::uint32_t>(exponent + kBias), static_cast<std::uint32_t>(sig) - 4096u);
}

Float18 Float18::from_float(float v, FloatFlags& flags) {
  if (std::isnan(v)) {
    // Read the payload from the bits: float -> double would set the quiet
    // bit of a signalling NaN and change the payload.
    std::uint32_t u;
    std::memcpy(&u, &v, sizeof u);
    std::uint32_t payload = (u >> 11) & kFractionMask;  // top 12 of 23 fraction bits
    if (payload == 0) payload = kQuietBit;
    return make(std::signbit(v), 31, payload);
  }
  return from_double(static_cast<double>(v), flags);  // float -> double is exact
}

Float18 add(Float18 a, Float18 b, FloatFlags& flags) {
  if (a.is_nan() || b.is_nan()) return canonical_nan();
  if (a.is_inf() && b.is_inf() && a.sign() != b.sign()) {
    ++flags.invalid;
    return canonical_nan();
  }
  return Float18::from_double(a.to_double() + b.to_double(), flags);
}

Float18 sub(Float18 a, Float18 b, FloatFlags& flags) {
  if (a.is_nan() || b.is_nan()) return canonical_nan();
  return add(a, neg(b), flags);
}

Float18 mul(Float18 a, Float18 b, FloatFlags& flags) {
  if (a.is_nan() || b.is_nan()) return canonical_nan();
  if ((a.is_inf() && b.is_zero()) || (a.is_zero() && b.is_inf())) {
    ++flags.invalid;
    return canonical_nan();
  }
  return Float18::from_double(a.to_double() * b.to_double(), flags);
}

Float18 div(Float18 a, Float18 b, FloatFlags& flags) {
  if (a.is_nan() || b.is_nan()) return canonical_nan();
  if ((a.is_zero() && b.is_zero()) || (a.is_inf() && b.is_inf())) {
    ++flags.invalid;
    return canonical_nan();
  }
  if (b.is_zero()) {
    if (!a.is_inf()) ++flags.div_by_zero;
    return make(a.sign() != b.sign(), 31, 0);
  }
  return Float18::from_double(a.to_double() / b.to_double(), flags);
}

Float18 neg(Float18 a) { return Float18::from_bits(a.bits() ^ Float18::kSignBit); }

Ordering compare(Float18 a, Float18 b) {
  if (a.is_nan() || b.is_nan()) return Ordering::unordered;
  const double x = a.to_double(), y = b.to_double();
  if (x < y) return Ordering::less;
  if (x > y) return Ordering::greater;
  return Ordering::equal;
}

bool less(Float18 a, Float18 b, FloatFlags& flags) {
  const Ordering o = compare(a, b);
  if (o == Ordering::unordered) ++flags.invalid;
  return o == Ordering::less;
}

bool less_equal(Float18 a, Float18 b, FloatFlags& flags) {
  const Ordering o = compare(a, b);
  if (o == Ordering::unordered) ++flags.invalid;
  return o == Ordering::less || o == Ordering::equal;
}

bool equal(Float18 a, Float18 b) { return compare(a, b) == Ordering::equal; }

}  // namespace gfx::numeric
