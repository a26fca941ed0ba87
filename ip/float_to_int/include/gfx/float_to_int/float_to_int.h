// SPDX-License-Identifier: Apache-2.0
// Float to integer: the pipeline stage between screen translation and the
// rasterizer. It turns a screen-space vertex (x, y in the configured number
// format) into the integer pixel the rasterizer's ports take (x: 9 bits,
// y: 8 bits for 320 x 240).
//
// Convention (docs/design.md): screen origin top left, y grows downwards;
// pixel (i, j) covers [i, i+1) x [j, j+1). So
//
//   pixel = floor(coordinate), saturated to [0, width-1] x [0, height-1].
//
// Counted saturations (SaturationCounts), per axis:
//   coordinate < 0            -> 0,         x_low / y_low   (also -0.5: it is
//                                                            left of pixel 0)
//   coordinate == width       -> width - 1, NOT counted: the closed right edge
//                                           of the viewport, where a clipped
//                                           endpoint at NDC x = +1 lands
//   coordinate > width        -> width - 1, x_high / y_high
//   NaN                       -> 0,         non_finite
//   +inf / -inf               -> width-1/0, non_finite
// (the same for y with height). -0 is not below 0: it maps to 0 uncounted.
//
// Float exceptions: the floor is NumberFormat<T>::to_int_floor, the
// float-to-integer operator of the number layer, so the stage's FloatFlags
// get what that operator raises: `invalid` for NaN, +-inf and (float32,
// double only) finite values whose floor lies outside int32. Finite
// coordinates outside the viewport are otherwise saturations, not float
// exceptions.
//
// Exactness: to_int_floor floors the exact double value of v, and the one
// extra test (is v exactly width?) compares NumberFormat<T>::to_double(v)
// with an int. to_double is exact for all three formats: float18 has 13
// significant bits and exponents in [-14, 15], float32 24 bits and
// exponents in [-149, 127], both inside double's 53 bits and [-1074, 1023];
// double is the identity. std::floor of a double and comparing a double with
// an int below 2^53 are exact too, so the pixel is the true floor of the
// value the format holds, bit for bit the same on every machine.
#pragma once

#include <cstdint>

#include "gfx/numeric/float_flags.h"
#include "gfx/numeric/number_format.h"

namespace gfx::float_to_int {

using numeric::FloatFlags;
using numeric::NumberFormat;

// Screen size and the widths of the rasterizer's coordinate ports.
struct Resolution {
  int width = 320;
  int height = 240;
  int x_bits = 9;
  int y_bits = 8;
};

// True when the size is positive and every pixel coordinate (0 .. width-1,
// 0 .. height-1) fits the unsigned x_bits / y_bits ports.
inline bool fits_ports(const Resolution& r) {
  if (r.width < 1 || r.height < 1) return false;
  if (r.x_bits < 1 || r.x_bits > 30 || r.y_bits < 1 || r.y_bits > 30) return false;
  return r.width - 1 < (1 << r.x_bits) && r.height - 1 < (1 << r.y_bits);
}

struct ScreenPoint {
  int x;
  int y;
  friend bool operator==(ScreenPoint a, ScreenPoint b) { return a.x == b.x && a.y == b.y; }
  friend bool operator!=(ScreenPoint a, ScreenPoint b) { return !(a == b); }
};

// How many coordinates needed saturation, by cause (one count per axis value).
struct SaturationCounts {
  std::uint64_t x_low = 0, x_high = 0, y_low = 0, y_high = 0, non_finite = 0;

  std::uint64_t total() const { return x_low + x_high + y_low + y_high + non_finite; }
  SaturationCounts& operator+=(const SaturationCounts& o) {
    x_low += o.x_low;
    x_high += o.x_high;
    y_low += o.y_low;
    y_high += o.y_high;
    non_finite += o.non_finite;
    return *this;
  }
};

namespace detail {

// One axis: size = width or height; low/high/non_finite are that axis's counts.
template <class T>
int axis_to_pixel(T v, int size, std::uint64_t& low, std::uint64_t& high,
                  std::uint64_t& non_finite, FloatFlags& flags) {
  using N = NumberFormat<T>;
  const std::int32_t f = N::to_int_floor(v, flags);  // NaN -> 0, +-inf -> INT32_MAX/MIN
  if (!N::is_finite(v)) {
    ++non_finite;
    return (N::is_nan(v) || f < 0) ? 0 : size - 1;
  }
  if (f < 0) {  // v < 0 (-0 floors to 0)
    ++low;
    return 0;
  }
  if (f >= size) {
    const bool closed_edge = f == size && N::to_double(v) == static_cast<double>(size);
    if (!closed_edge) ++high;
    return size - 1;
  }
  return static_cast<int>(f);
}

// One axis of to_pixel_inside: true, with the pixel, when 0 <= v < size.
template <class T>
bool axis_inside(T v, int size, int& pixel) {
  const double d = NumberFormat<T>::to_double(v);
  if (!((d >= 0.0) & (d < size))) return false;
  pixel = static_cast<int>(d);
  return true;
}

// The same for float18 from its fields (float18.h), without the double:
// exponent 31 (infinity, NaN) and negative values but signed zero (exponent
// 0) are not inside; else v = (4096 + fraction) * 2^(exponent - 27), whose
// floor is ((4096 + fraction) << 3) >> (30 - exponent) (13 + 3 bits, so 0
// for exponents below 15 and for 0), and which is below the integer size
// exactly when its floor is.
inline bool axis_inside(numeric::Float18 v, int size, int& pixel) {
  using numeric::Float18;
  // Below infinity's bits: non-negative and finite; or a signed zero.
  const std::uint32_t b = v.bits();
  if (b >= Float18::kInfinity && (b >> Float18::kFractionBits) != (Float18::kSignBit >> Float18::kFractionBits)) {
    return false;
  }
  const std::uint32_t e = v.exponent_field();
  const std::uint32_t m = v.fraction_field() | (std::uint32_t{1} << Float18::kFractionBits);
  const int floor = static_cast<int>((m << 3) >> (30 - e));
  if (floor >= size) return false;
  pixel = floor;
  return true;
}

}  // namespace detail

// to_pixel's common case: a point inside the viewport, 0 <= x < width and
// 0 <= y < height (finite, nothing to saturate), whose pixel is the
// truncation of its exact double values (floor, as they are not negative;
// -0 gives 0) and raises no flag. Returns false, leaving p alone, for any
// other point (NaN compares false), which to_pixel then takes axis by axis.
template <class T>
bool to_pixel_inside(T x, T y, const Resolution& r, ScreenPoint& p) {
  int px = 0, py = 0;
  if (!(detail::axis_inside(x, r.width, px) && detail::axis_inside(y, r.height, py))) return false;
  p = ScreenPoint{px, py};
  return true;
}

// Screen coordinates (x right, y down) to the pixel that contains them.
template <class T>
ScreenPoint to_pixel(T x, T y, const Resolution& r, SaturationCounts& sat, FloatFlags& flags) {
  // Nearly every endpoint is inside the viewport: to_pixel_inside's test of
  // each axis then gives its pixel, instead of the floor and the saturation
  // checks (written out here so that it is inlined).
  int px = 0, py = 0;
  if (detail::axis_inside(x, r.width, px) && detail::axis_inside(y, r.height, py)) return ScreenPoint{px, py};
  ScreenPoint p{};
  p.x = detail::axis_to_pixel(x, r.width, sat.x_low, sat.x_high, sat.non_finite, flags);
  p.y = detail::axis_to_pixel(y, r.height, sat.y_low, sat.y_high, sat.non_finite, flags);
  return p;
}

}  // namespace gfx::float_to_int
