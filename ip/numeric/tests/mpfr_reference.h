// SPDX-License-Identifier: Apache-2.0
// The float18 reference the tests check against: each operation computed by
// MPFR, correctly rounded to 13 significant bits (round to nearest even) with
// MPFR's unbounded exponent, then the float18 range rules applied to that
// rounded value: magnitude above 65528 -> signed infinity + overflow,
// non-zero magnitude below 2^-14 -> signed zero + underflow. The special
// cases come from MPFR's own flags (NaN flag -> invalid, divide-by-zero flag
// -> div_by_zero); NaN operands give the canonical NaN without a flag.
// Nothing here goes through double arithmetic or the code under test.
#pragma once

#include <mpfr.h>

#include <cstdint>
#include <vector>

#include "gfx/numeric/float18.h"
#include "gfx/numeric/float_flags.h"

namespace gfx::numeric::test {

struct Result18 {
  Float18 value;
  FloatFlags flags;
};

struct CompareResult {
  bool lt = false, le = false, gt = false, ge = false, eq = false;
  bool unordered = false;
};

struct IntResult {
  std::int32_t value = 0;
  FloatFlags flags;
};

enum class BinaryOp { add, sub, mul, div };
const char* op_name(BinaryOp op);

class Mpfr18 {
 public:
  Mpfr18();
  ~Mpfr18();
  Mpfr18(const Mpfr18&) = delete;
  Mpfr18& operator=(const Mpfr18&) = delete;

  Result18 binary(BinaryOp op, Float18 a, Float18 b);
  Result18 from_double(double v);
  Result18 from_float(float v);
  CompareResult compare(Float18 a, Float18 b);
  IntResult to_int_floor(Float18 a);
  IntResult to_int_floor(double v);  // for the float32 / double formats

  // The exact value of an encoding, as MPFR sees it (subnormal encodings as
  // signed zero); x must have at least 13 bits of precision.
  static void decode(Float18 a, mpfr_t x);
  // Encodes a value already rounded to 13 bits, applying the range rules.
  static Float18 encode(const mpfr_t r, FloatFlags& flags);

 private:
  IntResult floor_to_int(const mpfr_t x);
  mpfr_t r_, wide_;
  std::vector<__mpfr_struct> table_;  // every encoding decoded once
  std::vector<mp_limb_t> limbs_;      // their significands (custom interface)
};

}  // namespace gfx::numeric::test
