// SPDX-License-Identifier: Apache-2.0
// float18: the accelerator's 18-bit floating-point format.
//
//   bit 17      sign
//   bits 16..12 exponent, bias 15
//   bits 11..0  fraction (hidden leading one)
//
// 1.0 = 0x0F000; largest finite = (2 - 2^-12) * 2^15 = 65528; smallest
// normal = 2^-14. Exponent 0 is zero: subnormal encodings read as signed zero
// and subnormal results are flushed to signed zero (underflow flag). Exponent
// 31 is infinity (fraction 0) or NaN. Rounding is to nearest, ties to even.
//
// Arithmetic follows the Xilinx Floating-Point Operator: NaN operands give
// the canonical quiet NaN without a flag; inf - inf, 0 * inf, 0 / 0 and
// inf / inf give the canonical NaN and raise `invalid`; finite / 0 gives
// signed infinity and raises `div_by_zero`; a finite result that rounds past
// 65528 gives signed infinity and raises `overflow`; a non-zero result whose
// rounded magnitude is below 2^-14 is flushed to signed zero and raises
// `underflow`. Underflow is detected after rounding (on the value rounded to
// 13 significant bits with an unbounded exponent).
#pragma once

#include <cstdint>

#include "gfx/numeric/float_flags.h"

namespace gfx::numeric {

class Float18 {
 public:
  static constexpr int kExponentBits = 5;
  static constexpr int kFractionBits = 12;
  static constexpr int kBias = 15;
  static constexpr std::uint32_t kMask = 0x3FFFF;
  static constexpr std::uint32_t kSignBit = 0x20000;
  static constexpr std::uint32_t kExponentMask = 0x1F000;
  static constexpr std::uint32_t kFractionMask = 0x00FFF;
  static constexpr std::uint32_t kOne = 0x0F000;
  static constexpr std::uint32_t kInfinity = 0x1F000;
  static constexpr std::uint32_t kCanonicalNaN = 0x1F800;
  static constexpr double kMaxFinite = 65528.0;
  static constexpr double kMinNormal = 1.0 / 16384.0;  // 2^-14

  constexpr Float18() = default;  // +0
  static constexpr Float18 from_bits(std::uint32_t bits) { return Float18(bits & kMask); }
  constexpr std::uint32_t bits() const { return bits_; }

  constexpr bool sign() const { return (bits_ & kSignBit) != 0; }
  constexpr std::uint32_t exponent_field() const { return (bits_ & kExponentMask) >> kFractionBits; }
  constexpr std::uint32_t fraction_field() const { return bits_ & kFractionMask; }
  constexpr bool is_nan() const { return exponent_field() == 31 && fraction_field() != 0; }
  constexpr bool is_inf() const { return exponent_field() == 31 && fraction_field() == 0; }
  constexpr bool is_finite() const { return exponent_field() != 31; }
  constexpr bool is_zero() const { return exponent_field() == 0; }  // includes subnormal encodings
  constexpr bool is_subnormal_encoding() const { return exponent_field() == 0 && fraction_field() != 0; }

  // Exact value (subnormal encodings read as signed zero; NaN keeps its
  // fraction as the top bits of the double's payload).
  double to_double() const;

  // Correctly rounded conversions (round to nearest even) with flags. A NaN
  // stays a NaN of the same sign without a flag, its payload the top 12
  // fraction bits of the input (0x800 if those are all zero), so
  // from_double(x.to_double()) == x for every NaN encoding x.
  static Float18 from_double(double v, FloatFlags& flags);
  static Float18 from_float(float v, FloatFlags& flags);

  // Bit equality (not IEEE equality: +0 != -0, NaN == same NaN).
  friend constexpr bool operator==(Float18 a, Float18 b) { return a.bits_ == b.bits_; }
  friend constexpr bool operator!=(Float18 a, Float18 b) { return a.bits_ != b.bits_; }

 private:
  constexpr explicit Float18(std::uint32_t bits) : bits_(bits) {}
  std::uint32_t bits_ = 0;
};

// Correctly rounded arithmetic, each raising flags as described above.
Float18 add(Float18 a, Float18 b, FloatFlags& flags);
Float18 sub(Float18 a, Float18 b, FloatFlags& flags);
Float18 mul(Float18 a, Float18 b, FloatFlags& flags);
Float18 div(Float18 a, Float18 b, FloatFlags& flags);
// Sign flip, exact, no flags. Inline: the clipper negates z or w for every
// vertex's outcode and every plane it computes a distance to.
constexpr Float18 neg(Float18 a) { return Float18::from_bits(a.bits() ^ Float18::kSignBit); }

// IEEE comparison: false when unordered; an ordered comparison (<, <=, >, >=)
// with a NaN operand raises `invalid`, equality does not. +0 == -0.
// Inline: the clipper's outcodes compare every vertex against the volume.
enum class Ordering { less, equal, greater, unordered };
namespace detail {
// The order of non-NaN encodings as an integer: the magnitude bits (0 for
// every exponent-0 encoding, which reads as zero, so +0 == -0) with the sign
// applied. Magnitude bits grow with the value, infinity above every finite.
constexpr int order_key(Float18 x) {
  const int mag = x.is_zero() ? 0 : static_cast<int>(x.bits() & (Float18::kExponentMask | Float18::kFractionMask));
  return x.sign() ? -mag : mag;
}
}  // namespace detail
inline Ordering compare(Float18 a, Float18 b) {
  if (a.is_nan() || b.is_nan()) return Ordering::unordered;
  const int x = detail::order_key(a), y = detail::order_key(b);
  if (x < y) return Ordering::less;
  if (x > y) return Ordering::greater;
  return Ordering::equal;
}
inline bool less(Float18 a, Float18 b, FloatFlags& flags) {
  const Ordering o = compare(a, b);
  if (o == Ordering::unordered) ++flags.invalid;
  return o == Ordering::less;
}
inline bool less_equal(Float18 a, Float18 b, FloatFlags& flags) {
  const Ordering o = compare(a, b);
  if (o == Ordering::unordered) ++flags.invalid;
  return o == Ordering::less || o == Ordering::equal;
}
inline bool equal(Float18 a, Float18 b) { return compare(a, b) == Ordering::equal; }

}  // namespace gfx::numeric
