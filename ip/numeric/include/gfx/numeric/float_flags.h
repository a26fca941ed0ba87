// SPDX-License-Identifier: Apache-2.0
// The four exception flags of the Xilinx Floating-Point Operator cores
// (underflow, overflow, invalid operation, divide by zero), as counters that
// a pipeline stage accumulates over every operation it performs.
#pragma once

#include <cstdint>

namespace gfx::numeric {

struct FloatFlags {
  std::uint64_t overflow = 0;
  std::uint64_t underflow = 0;
  std::uint64_t invalid = 0;
  std::uint64_t div_by_zero = 0;

  FloatFlags& operator+=(const FloatFlags& o) {
    overflow += o.overflow;
    underflow += o.underflow;
    invalid += o.invalid;
    div_by_zero += o.div_by_zero;
    return *this;
  }
  std::uint64_t total() const { return overflow + underflow + invalid + div_by_zero; }
  bool any() const { return total() != 0; }
  friend bool operator==(const FloatFlags& a, const FloatFlags& b) {
    return a.overflow == b.overflow && a.underflow == b.underflow &&
           a.invalid == b.invalid && a.div_by_zero == b.div_by_zero;
  }
  friend bool operator!=(const FloatFlags& a, const FloatFlags& b) { return !(a == b); }
};

}  // namespace gfx::numeric
