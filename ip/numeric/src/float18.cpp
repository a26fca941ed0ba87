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

// The exact value of a float18 encoding (see the top of the file).
double decode(std::uint32_t bits) {
  const std::uint64_t sign = static_cast<std::uint64_t>(bits & Float18::kSignBit) << (63 - 17);
  const std::uint32_t e = (bits & Float18::kExponentMask) >> Float18::kFractionBits;
  std::uint64_t u = sign;
  if (e != 0) {
    const std::uint64_t de = e == 31 ? 0x7FFu : e - Float18::kBias + 1023u;
    u |= de << 52 | static_cast<std::uint64_t>(bits & Float18::kFractionMask) << 40;
  }
  double d;
  std::memcpy(&d, &u, sizeof d);
  return d;
}

// Rounds the magnitude bits `mag` of a finite non-zero IEEE value (fraction
// `drop + 12` bits wide, exponent bias `bias`) to float18, as explained at
// the top of the file.
Float18 round_bits(bool neg, std::uint64_t mag, int drop, int bias, FloatFlags& flags) {
  const std::uint64_t half_minus_one = (std::uint64_t{1} << (drop - 1)) - 1;
  const std::uint64_t r = mag + half_minus_one + ((mag >> drop) & 1u);
  const int fraction_width = drop + Float18::kFractionBits;
  const int exponent = static_cast<int>(r >> fraction_width) - bias;  // |v| rounded = 1.f * 2^exponent
  if (exponent > 15) {
    ++flags.overflow;
    return make(neg, 31, 0);
  }
  if (exponent < -14) {
    ++flags.underflow;
    return make(neg, 0, 0);
  }
  const std::uint32_t fraction = static_cast<std::uint32_t>(r >> drop) & Float18::kFractionMask;
  return make(neg, static_cast<std::uint32_t>(exponent + Float18::kBias), fraction);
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
  if (mag == 0) return make(neg, 0, 0);
  return round_bits(neg, mag, 52 - Float18::kFractionBits, 1023, flags);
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
  return round_bits(neg, mag, 23 - kFractionBits, 127, flags);
}

Float18 add(Float18 a, Float18 b, FloatFlags& flags) {
  if (a.is_nan() || b.is_nan()) return canonical_nan();
  if (a.is_inf() && b.is_inf() && a.sign() != b.sign()) {
    ++flags.invalid;
    return canonical_nan();
  }
  return encode(decode(a.bits()) + decode(b.bits()), flags);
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
  return encode(decode(a.bits()) * decode(b.bits()), flags);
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
  return encode(decode(a.bits()) / decode(b.bits()), flags);
}

Float18 neg(Float18 a) { return Float18::from_bits(a.bits() ^ Float18::kSignBit); }

Ordering compare(Float18 a, Float18 b) {
  if (a.is_nan() || b.is_nan()) return Ordering::unordered;
  const double x = decode(a.bits()), y = decode(b.bits());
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
