// SPDX-License-Identifier: Apache-2.0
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
//
// The conversions work on the bits (no frexp/ldexp/nearbyint, and no
// dependence on the floating-point environment's rounding mode):
// - to_double: a normal float18 (exponent field e in 1..30) is the double
//   with the same sign, biased exponent e - 15 + 1023 and the 12 fraction
//   bits as the top of its 52; exponent 0 reads as signed zero, 31 keeps the
//   fraction (infinity or the NaN payload) under double's exponent 0x7FF.
// - from_double: on the magnitude bits, rounding to nearest even at bit 40
//   is one integer addition of 2^39 - 1 plus the lowest kept bit (bit 40):
//   it carries into bit 40 exactly when the dropped 40 bits exceed one half,
//   or equal it with the kept bit odd. A carry out of the mantissa runs on
//   into the exponent field and leaves the mantissa zero: 1.111..1 rounds to
//   the next power of two, as it should. The rounded exponent is then
//   checked against float18's range (after rounding, unbounded exponent, as
//   float18.h says); double subnormals lie far below 2^-14 and underflow.
#include "gfx/numeric/float18.h"

#include <cstring>

namespace gfx::numeric {

namespace {

constexpr std::uint32_t kQuietBit = 0x800;  // top fraction bit, as in IEEE

Float18 make(bool sign, std::uint32_t exponent, std::uint32_t fraction) {
  return Float18::from_bits((sign ? Float18::kSignBit : 0u) | (exponent << Float18::kFractionBits) | fraction);
}

Float18 canonical_nan() { return Float18::from_bits(Float18::kCanonicalNaN); }

// Exponent field 1..30: a finite non-zero value (the arithmetic's fast path).
inline bool is_normal(Float18 x) { return x.exponent_field() - 1u < 30u; }

// The exact value of a normal float18 (no branch).
inline double decode_normal(std::uint32_t bits) {
  const std::uint64_t u = static_cast<std::uint64_t>(bits & Float18::kSignBit) << (63 - 17) |
                          static_cast<std::uint64_t>((bits & 0x1FFFFu) + ((1023u - Float18::kBias) << 12)) << 40;
  double d;
  std::memcpy(&d, &u, sizeof d);
  return d;
}

// The exact value of any float18 encoding (see the top of the file).
inline double decode(std::uint32_t bits) {
  if (is_normal(Float18::from_bits(bits))) return decode_normal(bits);
  std::uint64_t u = static_cast<std::uint64_t>(bits & Float18::kSignBit) << (63 - 17);  // exponent 0: +-0
  if ((bits & Float18::kExponentMask) == Float18::kExponentMask)  // infinity or NaN
    u |= 0x7FF0000000000000ull | static_cast<std::uint64_t>(bits & Float18::kFractionMask) << 40;
  double d;
  std::memcpy(&d, &u, sizeof d);
  return d;
}

// Rounds the magnitude bits `mag` of a finite non-zero IEEE value (kDrop +
// 12 fraction bits, exponent bias kIeeeBias) to float18, as explained at the
// top of the file.
template <int kDrop, int kIeeeBias>
inline Float18 round_bits(bool neg, std::uint64_t mag, FloatFlags& flags) {
  constexpr std::uint64_t kHalfMinusOne = (std::uint64_t{1} << (kDrop - 1)) - 1;
  const std::uint64_t r = mag + kHalfMinusOne + ((mag >> kDrop) & 1u);
  // The rounded value is 1.f * 2^(biased - kIeeeBias); float18's range is
  // exponents -14..15, biased 1..30.
  const int biased = static_cast<int>(r >> (kDrop + Float18::kFractionBits)) - kIeeeBias + Float18::kBias;
  if (biased > 30) {
    ++flags.overflow;
    return make(neg, 31, 0);
  }
  if (biased < 1) {
    ++flags.underflow;
    return make(neg, 0, 0);
  }
  const std::uint32_t fraction = static_cast<std::uint32_t>(r >> kDrop) & Float18::kFractionMask;
  return make(neg, static_cast<std::uint32_t>(biased), fraction);
}

// A finite double rounded to float18 (zero stays a signed zero).
inline Float18 encode_finite(double v, FloatFlags& flags) {
  std::uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  const bool neg = (u >> 63) != 0;
  const std::uint64_t mag = u & 0x7FFFFFFFFFFFFFFFull;
  if (mag == 0) return make(neg, 0, 0);
  return round_bits<52 - Float18::kFractionBits, 1023>(neg, mag, flags);
}

// A double rounded to float18 (see the top of the file).
Float18 encode(double v, FloatFlags& flags) {
  std::uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  const bool neg = (u >> 63) != 0;
  const std::uint64_t mag = u & 0x7FFFFFFFFFFFFFFFull;
  if (mag >= 0x7FF0000000000000ull) {
    if (mag == 0x7FF0000000000000ull) return make(neg, 31, 0);  // infinity
    // NaN: the payload is the top 12 bits of the double's fraction (the
    // inverse of to_double), so every float18 NaN survives the round trip.
    // Only when those bits are all zero (they would spell infinity) does the
    // result fall back to the quiet bit.
    std::uint32_t payload = static_cast<std::uint32_t>((mag >> 40) & Float18::kFractionMask);
    if (payload == 0) payload = kQuietBit;
    return make(neg, 31, payload);
  }
  return encode_finite(v, flags);
}

}  // namespace

double Float18::to_double() const { return decode(bits_); }

Float18 Float18::from_double(double v, FloatFlags& flags) { return encode(v, flags); }

Float18 Float18::from_float(float v, FloatFlags& flags) {
  // From the float's own bits: the same rounding at bit 11 of its 23
  // fraction bits (float -> double is exact, so this is the rounding
  // from_double would do); a NaN keeps its payload as is (float -> double
  // would set the quiet bit of a signalling NaN and change it).
  std::uint32_t u;
  std::memcpy(&u, &v, sizeof u);
  const bool neg = (u >> 31) != 0;
  const std::uint32_t mag = u & 0x7FFFFFFFu;
  if (mag >= 0x7F800000u) {
    if (mag == 0x7F800000u) return make(neg, 31, 0);
    std::uint32_t payload = (mag >> 11) & kFractionMask;  // top 12 of 23 fraction bits
    if (payload == 0) payload = kQuietBit;
    return make(neg, 31, payload);
  }
  if (mag == 0) return make(neg, 0, 0);
  return round_bits<23 - kFractionBits, 127>(neg, mag, flags);
}

// The arithmetic: the fast path takes two normal operands, whose exact sum,
// product or quotient is a finite double (a sum may be zero). Next come
// finite operands of which one is zero (exponent 0, subnormal encodings
// included), common in matrices: their results are what the general path
// would compute in double (x + 0 = x exactly; a product or quotient of zero
// is a zero with the XOR of the signs; +0 + -0 = +0 and -0 + -0 = -0 under
// round to nearest), without a flag. Infinities and NaN take the general
// path.
Float18 add(Float18 a, Float18 b, FloatFlags& flags) {
  if (is_normal(a) && is_normal(b)) return encode_finite(decode_normal(a.bits()) + decode_normal(b.bits()), flags);
  if (a.is_finite() && b.is_finite()) {
    if (!a.is_zero()) return a;
    if (!b.is_zero()) return b;
    return make(a.sign() && b.sign(), 0, 0);
  }
  if (a.is_nan() || b.is_nan()) return canonical_nan();
  if (a.is_inf() && b.is_inf() && a.sign() != b.sign()) {
    ++flags.invalid;
    return canonical_nan();
  }
  return encode(decode(a.bits()) + decode(b.bits()), flags);
}

Float18 sub(Float18 a, Float18 b, FloatFlags& flags) {
  if (is_normal(a) && is_normal(b)) return encode_finite(decode_normal(a.bits()) - decode_normal(b.bits()), flags);
  if (a.is_finite() && b.is_finite()) {
    if (!a.is_zero()) return a;
    if (!b.is_zero()) return neg(b);
    return make(a.sign() && !b.sign(), 0, 0);
  }
  if (a.is_nan() || b.is_nan()) return canonical_nan();
  return add(a, neg(b), flags);
}

Float18 mul(Float18 a, Float18 b, FloatFlags& flags) {
  if (is_normal(a) && is_normal(b)) return encode_finite(decode_normal(a.bits()) * decode_normal(b.bits()), flags);
  if (a.is_finite() && b.is_finite()) return make(a.sign() != b.sign(), 0, 0);
  if (a.is_nan() || b.is_nan()) return canonical_nan();
  if ((a.is_inf() && b.is_zero()) || (a.is_zero() && b.is_inf())) {
    ++flags.invalid;
    return canonical_nan();
  }
  return encode(decode(a.bits()) * decode(b.bits()), flags);
}

Float18 div(Float18 a, Float18 b, FloatFlags& flags) {
  if (is_normal(a) && is_normal(b)) return encode_finite(decode_normal(a.bits()) / decode_normal(b.bits()), flags);
  if (a.is_zero() && is_normal(b)) return make(a.sign() != b.sign(), 0, 0);
  if (a.is_nan() || b.is_nan()) return canonical_nan();
  if ((a.is_zero() && b.is_zero()) || (a.is_inf() && b.is_inf())) {
    ++flags.invalid;
    return canonical_nan();
  }
  if (b.is_zero()) {
    if (!a.is_inf()) ++flags.div_by_zero;
    return make(a.sign() != b.sign(), 31, 0);
  }
  return encode(decode(a.bits()) / decode(b.bits()), flags);
}

}  // namespace gfx::numeric
