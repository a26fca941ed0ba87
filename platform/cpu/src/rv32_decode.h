// SPDX-License-Identifier: Apache-2.0
// RV32IMC decoding the instruction-set simulator needs beside Unicorn: an
// instruction's length, and a load's or store's register and offset (to
// find which instruction of a block made a faulting access).
#pragma once

#include <cstdint>
#include <optional>

namespace gfx::cpu::rv32 {

constexpr std::uint32_t kWfi = 0x10500073u;

// 2 for a compressed instruction, else 4 (RV32 has no longer ones).
inline unsigned length(std::uint16_t low_half) { return (low_half & 3u) == 3u ? 4u : 2u; }

struct MemoryOperand {
  unsigned base = 0;  // x register
  std::int32_t offset = 0;
};

inline std::int32_t sign_extend(std::uint32_t v, unsigned bits) {
  const std::uint32_t m = 1u << (bits - 1);
  return static_cast<std::int32_t>((v ^ m) - m);
}

// The address operand of a load or store (RV32I LB..LW, SB..SW; C.LW,
// C.SW, C.LWSP, C.SWSP); nullopt for any other instruction.
inline std::optional<MemoryOperand> memory_operand(std::uint32_t insn) {
  if (length(static_cast<std::uint16_t>(insn)) == 4) {
    const unsigned opcode = insn & 0x7fu;
    const unsigned rs1 = (insn >> 15) & 31u;
    if (opcode == 0x03) return MemoryOperand{rs1, sign_extend(insn >> 20, 12)};
    if (opcode == 0x23) return MemoryOperand{rs1, sign_extend(((insn >> 25) << 5) | ((insn >> 7) & 31u), 12)};
    return std::nullopt;
  }
  const std::uint32_t h = insn & 0xffffu;
  const unsigned quadrant = h & 3u, funct3 = h >> 13;
  if (quadrant == 0 && (funct3 == 2 || funct3 == 6)) {  // C.LW, C.SW
    const std::uint32_t imm = (((h >> 10) & 7u) << 3) | (((h >> 6) & 1u) << 2) | (((h >> 5) & 1u) << 6);
    return MemoryOperand{8u + ((h >> 7) & 7u), static_cast<std::int32_t>(imm)};
  }
  if (quadrant == 2 && funct3 == 2) {  // C.LWSP
    const std::uint32_t imm = (((h >> 12) & 1u) << 5) | (((h >> 4) & 7u) << 2) | (((h >> 2) & 3u) << 6);
    return MemoryOperand{2u, static_cast<std::int32_t>(imm)};
  }
  if (quadrant == 2 && funct3 == 6) {  // C.SWSP
    const std::uint32_t imm = (((h >> 9) & 15u) << 2) | (((h >> 7) & 3u) << 6);
    return MemoryOperand{2u, static_cast<std::int32_t>(imm)};
  }
  return std::nullopt;
}

}  // namespace gfx::cpu::rv32
