// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: float18 arithmetic (ip/numeric) against MPFR.
//
// Each input is a sequence of 9-byte records: an operation byte and two
// 32-bit operands (their low 18 bits as float18 encodings, or a float32
// pattern), or, for from_double and to_int_floor(double), the 64-bit pattern
// of the two operands together. Every result, and every flag raised, must
// equal the correctly rounded reference of ip/numeric/tests/mpfr_reference.h
// (MPFR at 13 significant bits, then float18's range rules), which shares no
// code with float18.cpp. The operations: add, sub, mul, div, from_double,
// from_float, the ordered compares (lt, le, gt, ge through NumberFormat) and
// equality, to_int_floor of a float18 and of a double, and neg.
#include <cstdint>
#include <cstring>

#include "fuzz_check.h"
#include "gfx/numeric/number_format.h"
#include "mpfr_reference.h"

namespace {

using gfx::numeric::Float18;
using gfx::numeric::FloatFlags;
using gfx::numeric::NumberFormat;
using gfx::numeric::test::BinaryOp;
using gfx::numeric::test::Mpfr18;
using N = NumberFormat<Float18>;

std::string flags_text(const FloatFlags& f) {
  return fmt::format("{{overflow {}, underflow {}, invalid {}, div_by_zero {}}}", f.overflow, f.underflow,
                     f.invalid, f.div_by_zero);
}

void check18(const char* what, std::uint64_t in_a, std::uint64_t in_b, Float18 got, const FloatFlags& got_f,
             Float18 want, const FloatFlags& want_f) {
  FUZZ_CHECK(got == want && got_f == want_f, "{}({:#x}, {:#x}) = {:#07x} {}, MPFR says {:#07x} {}", what, in_a,
             in_b, got.bits(), flags_text(got_f), want.bits(), flags_text(want_f));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Mpfr18* ref = new Mpfr18;  // decodes all 2^18 encodings once
  gfx::fuzz::Bytes in(data, size);
  while (!in.empty()) {
    const unsigned op = in.byte() % 13;
    const std::uint32_t ua = in.take<std::uint32_t>(), ub = in.take<std::uint32_t>();
    const Float18 a = Float18::from_bits(ua), b = Float18::from_bits(ub);
    const std::uint64_t wide = (std::uint64_t{ub} << 32) | ua;
    FloatFlags f;
    switch (op) {
      case 0:
      case 1:
      case 2:
      case 3: {
        static const BinaryOp ops[] = {BinaryOp::add, BinaryOp::sub, BinaryOp::mul, BinaryOp::div};
        const BinaryOp o = ops[op];
        const Float18 r = o == BinaryOp::add   ? N::add(a, b, f)
                          : o == BinaryOp::sub ? N::sub(a, b, f)
                          : o == BinaryOp::mul ? N::mul(a, b, f)
                                               : N::div(a, b, f);
        const auto want = ref->binary(o, a, b);
        check18(gfx::numeric::test::op_name(o), a.bits(), b.bits(), r, f, want.value, want.flags);
        break;
      }
      case 4: {
        double d;
        std::memcpy(&d, &wide, 8);
        const auto want = ref->from_double(d);
        check18("from_double", wide, 0, N::from_double(d, f), f, want.value, want.flags);
        break;
      }
      case 5: {
        float x;
        std::memcpy(&x, &ua, 4);
        const auto want = ref->from_float(x);
        check18("from_float", ua, 0, N::from_float(x, f), f, want.value, want.flags);
        break;
      }
      case 6:
      case 7:
      case 8:
      case 9: {
        const auto want = ref->compare(a, b);
        bool got = false, expect = false;
        const char* name = "";
        switch (op) {
          case 6: name = "lt", got = N::lt(a, b, f), expect = want.lt; break;
          case 7: name = "le", got = N::le(a, b, f), expect = want.le; break;
          case 8: name = "gt", got = N::gt(a, b, f), expect = want.gt; break;
          default: name = "ge", got = N::ge(a, b, f), expect = want.ge; break;
        }
        FloatFlags want_f;
        want_f.invalid = want.unordered ? 1 : 0;  // an ordered compare with a NaN operand
        FUZZ_CHECK(got == expect && f == want_f, "{}({:#07x}, {:#07x}) = {} {}, MPFR says {} {}", name, a.bits(),
                   b.bits(), got, flags_text(f), expect, flags_text(want_f));
        FUZZ_CHECK(gfx::numeric::equal(a, b) == want.eq, "equal({:#07x}, {:#07x}) = {}, MPFR says {}", a.bits(),
                   b.bits(), !want.eq, want.eq);
        break;
      }
      case 10: {
        const auto want = ref->to_int_floor(a);
        const std::int32_t got = N::to_int_floor(a, f);
        FUZZ_CHECK(got == want.value && f == want.flags, "to_int_floor({:#07x}) = {} {}, MPFR says {} {}", a.bits(),
                   got, flags_text(f), want.value, flags_text(want.flags));
        break;
      }
      case 11: {
        double d;
        std::memcpy(&d, &wide, 8);
        const auto want = ref->to_int_floor(d);
        const std::int32_t got = NumberFormat<double>::to_int_floor(d, f);
        FUZZ_CHECK(got == want.value && f == want.flags, "to_int_floor(double {:#x}) = {} {}, MPFR says {} {}",
                   wide, got, flags_text(f), want.value, flags_text(want.flags));
        break;
      }
      default: {
        const Float18 r = N::neg(a);
        FUZZ_CHECK(r.bits() == (a.bits() ^ Float18::kSignBit), "neg({:#07x}) = {:#07x}", a.bits(), r.bits());
        break;
      }
    }
  }
  return 0;
}
