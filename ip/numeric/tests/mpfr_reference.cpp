// SPDX-License-Identifier: Apache-2.0
#include "mpfr_reference.h"

#include <climits>
#include <cmath>
#include <cstring>

namespace gfx::numeric::test {

namespace {

constexpr mpfr_prec_t kPrecision = 13;  // 1 hidden + 12 fraction bits
static_assert(sizeof(int) == 4, "mpfr_fits_sint_p stands for the int32 range");

Float18 make(bool sign, std::uint32_t exponent, std::uint32_t fraction) {
  return Float18::from_bits((sign ? Float18::kSignBit : 0u) | (exponent << 12) | fraction);
}

// NaN payload rule of the conversions (a restatement of the spec; MPFR has
// no payloads): the top 12 fraction bits, 0x800 if those are zero.
Float18 nan_with_payload(bool sign, std::uint32_t top12) {
  return make(sign, 31, top12 != 0 ? top12 : 0x800u);
}

}  // namespace

const char* op_name(BinaryOp op) {
  switch (op) {
    case BinaryOp::add: return "add";
    case BinaryOp::sub: return "sub";
    case BinaryOp::mul: return "mul";
    case BinaryOp::div: break;
  }
  return "div";
}

Mpfr18::Mpfr18() : table_(Float18::kMask + 1), limbs_((Float18::kMask + 1) * mpfr_custom_get_size(kPrecision) / sizeof(mp_limb_t)) {
  mpfr_init2(r_, kPrecision);
  mpfr_init2(wide_, 64);
  // Decoding both operands of every operation dominated the run time, so
  // each encoding is decoded once into a table (MPFR's custom interface:
  // the mpfr_t structs and their significands in two flat arrays).
  const std::size_t limbs_per_value = limbs_.size() / table_.size();
  for (std::uint32_t bits = 0; bits <= Float18::kMask; ++bits) {
    mpfr_ptr x = &table_[bits];
    mpfr_custom_init(&limbs_[bits * limbs_per_value], kPrecision);
    mpfr_custom_init_set(x, MPFR_NAN_KIND, 0, kPrecision, &limbs_[bits * limbs_per_value]);
    decode(Float18::from_bits(bits), x);
  }
}

Mpfr18::~Mpfr18() { mpfr_clears(r_, wide_, static_cast<mpfr_ptr>(nullptr)); }

void Mpfr18::decode(Float18 a, mpfr_t x) {
  const std::uint32_t e = a.exponent_field(), f = a.fraction_field();
  const int sign = a.sign() ? -1 : 1;
  if (e == 0) {
    mpfr_set_zero(x, sign);
  } else if (e == 31) {
    if (f == 0) mpfr_set_inf(x, sign);
    else mpfr_set_nan(x);
  } else {
    mpfr_set_ui_2exp(x, 4096u + f, static_cast<mpfr_exp_t>(e) - 15 - 12, MPFR_RNDN);  // exact
    if (sign < 0) mpfr_neg(x, x, MPFR_RNDN);
  }
}

Float18 Mpfr18::encode(const mpfr_t r, FloatFlags& flags) {
  const bool neg = mpfr_signbit(r) != 0;
  if (mpfr_nan_p(r)) return Float18::from_bits(Float18::kCanonicalNaN);
  if (mpfr_inf_p(r)) return make(neg, 31, 0);
  if (mpfr_zero_p(r)) return make(neg, 0, 0);
  const long exponent = static_cast<long>(mpfr_get_exp(r)) - 1;  // |r| = 1.f * 2^exponent
  if (exponent > 15) {
    ++flags.overflow;
    return make(neg, 31, 0);
  }
  if (exponent < -14) {
    ++flags.underflow;
    return make(neg, 0, 0);
  }
  long e2 = 0;
  const double m = mpfr_get_d_2exp(&e2, r, MPFR_RNDN);  // exact: 13 bits, |m| in [0.5, 1)
  const auto sig = static_cast<std::uint32_t>(std::fabs(m) * 8192.0);  // exact scaling by 2^13
  return make(neg, static_cast<std::uint32_t>(exponent + 15), static_cast<std::uint32_t>(sig - 4096u));
}

Result18 Mpfr18::binary(BinaryOp op, Float18 a, Float18 b) {
  Result18 out;
  if (a.is_nan() || b.is_nan()) {
    out.value = Float18::from_bits(Float18::kCanonicalNaN);
    return out;
  }
  mpfr_srcptr x = &table_[a.bits()], y = &table_[b.bits()];
  mpfr_clear_flags();
  switch (op) {
    case BinaryOp::add: mpfr_add(r_, x, y, MPFR_RNDN); break;
    case BinaryOp::sub: mpfr_sub(r_, x, y, MPFR_RNDN); break;
    case BinaryOp::mul: mpfr_mul(r_, x, y, MPFR_RNDN); break;
    case BinaryOp::div: mpfr_div(r_, x, y, MPFR_RNDN); break;
  }
  if (mpfr_nanflag_p()) ++out.flags.invalid;
  if (mpfr_divby0_p()) ++out.flags.div_by_zero;
  out.value = encode(r_, out.flags);
  return out;
}

Result18 Mpfr18::from_double(double v) {
  Result18 out;
  if (v != v) {
    std::uint64_t u;
    std::memcpy(&u, &v, sizeof u);
    out.value = nan_with_payload(u >> 63, static_cast<std::uint32_t>((u >> 40) & 0xFFF));
    return out;
  }
  mpfr_set_d(r_, v, MPFR_RNDN);  // correctly rounded to 13 bits
  out.value = encode(r_, out.flags);
  return out;
}

Result18 Mpfr18::from_float(float v) {
  Result18 out;
  if (v != v) {
    std::uint32_t u;
    std::memcpy(&u, &v, sizeof u);
    out.value = nan_with_payload(u >> 31, (u >> 11) & 0xFFF);
    return out;
  }
  mpfr_set_flt(r_, v, MPFR_RNDN);
  out.value = encode(r_, out.flags);
  return out;
}

CompareResult Mpfr18::compare(Float18 a, Float18 b) {
  mpfr_srcptr x = &table_[a.bits()], y = &table_[b.bits()];
  CompareResult c;
  c.unordered = mpfr_unordered_p(x, y) != 0;
  c.lt = mpfr_less_p(x, y) != 0;
  c.le = mpfr_lessequal_p(x, y) != 0;
  c.gt = mpfr_greater_p(x, y) != 0;
  c.ge = mpfr_greaterequal_p(x, y) != 0;
  c.eq = mpfr_equal_p(x, y) != 0;
  return c;
}

IntResult Mpfr18::floor_to_int(const mpfr_t x) {
  IntResult out;
  if (mpfr_nan_p(x)) {
    ++out.flags.invalid;
    return out;
  }
  if (!mpfr_fits_sint_p(x, MPFR_RNDD)) {
    ++out.flags.invalid;
    out.value = mpfr_signbit(x) ? INT_MIN : INT_MAX;
    return out;
  }
  out.value = static_cast<std::int32_t>(mpfr_get_si(x, MPFR_RNDD));
  return out;
}

IntResult Mpfr18::to_int_floor(Float18 a) {
  return floor_to_int(&table_[a.bits()]);
}

IntResult Mpfr18::to_int_floor(double v) {
  mpfr_set_d(wide_, v, MPFR_RNDN);  // exact: 64 >= 53 bits
  return floor_to_int(wide_);
}

}  // namespace gfx::numeric::test
