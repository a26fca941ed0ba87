// SPDX-License-Identifier: Apache-2.0
// The register access log's lines (module `regs`, level debug).
#include <cstring>

#include <fmt/format.h>

#include "gfx/register_bank/register_bank.h"

namespace gfx::register_bank {

std::string ns(const sc_core::sc_time& t) { return fmt::format("{:.3f} ns", t.to_seconds() * 1e9); }

bool holds_float(std::uint32_t offset) {
  return (offset >= GFX3D_REG_MATRIX_DATA0 && offset <= GFX3D_REG_MATRIX_DATA3) || offset == GFX3D_REG_CLIP_ZMIN ||
         (offset >= GFX3D_REG_VERTEX_X && offset <= GFX3D_REG_VERTEX_W);
}

std::string access_line(const AccessRecord& a) {
  std::string line = fmt::format("{:>16} {} {:<22} 0x{:08x}", ns(a.time), a.write ? "W" : "R", a.name, a.value);
  if (holds_float(a.offset)) {
    float f;
    std::memcpy(&f, &a.value, sizeof f);
    // The shortest decimal that reads back as the same float32.
    line += fmt::format(" ({})", f);
  }
  return line;
}

}  // namespace gfx::register_bank
