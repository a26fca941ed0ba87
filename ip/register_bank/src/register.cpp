// SPDX-License-Identifier: Apache-2.0
// Register: plain storage semantics per access type, or the callbacks; a
// register of a peripheral adds itself to it.
#include "gfx/register_bank/register.h"

#include "gfx/register_bank/peripheral.h"

namespace gfx::register_bank {

const char* to_string(Access access) {
  switch (access) {
    case Access::rw: return "read/write";
    case Access::ro: return "read-only";
    case Access::wo: return "write-only";
    case Access::w1c: return "write-one-to-clear";
  }
  return "?";
}

Register::Register(Peripheral& host, const char* name, std::uint32_t offset, Access access,
                   std::uint32_t reset_value, std::uint32_t write_mask)
    : Register(name, offset, access, reset_value, write_mask) {
  host_ = &host;
  host.add_register(*this);
}

std::uint32_t Register::read(sc_core::sc_time& delay) {
  ++reads_;
  if (read_hook_) return read_hook_(delay);
  return access_ == Access::wo ? 0u : value;
}

std::uint32_t Register::peek() const {
  if (read_hook_ && !read_has_side_effects_) {
    sc_core::sc_time ignored = sc_core::SC_ZERO_TIME;
    return read_hook_(ignored);
  }
  return access_ == Access::wo ? 0u : value;
}

}  // namespace gfx::register_bank
