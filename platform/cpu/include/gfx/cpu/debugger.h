// SPDX-License-Identifier: Apache-2.0
// Between the RV32 instruction-set simulator and a debugger (the GDB stub):
// what the debugger may do to the stopped core, and how the core tells it
// that it stopped, ended or goes on. Simulated time stands still while the
// debugger holds the core: it runs on the CPU's thread and never waits in
// SystemC.
#pragma once

#include <cstddef>
#include <cstdint>

namespace gfx::cpu {

// The stopped core as a debugger sees it.
class DebugTarget {
 public:
  virtual ~DebugTarget() = default;
  static constexpr unsigned kPc = 32;  // registers 0-31 are x0-x31
  virtual std::uint32_t reg(unsigned n) const = 0;
  virtual void set_reg(unsigned n, std::uint32_t value) = 0;
  // Memory as the core sees it; the register bank without side effects
  // (debug transport). False if an address is in no mapped region.
  virtual bool read_memory(std::uint32_t addr, std::uint8_t* out, std::size_t n) = 0;
  virtual bool write_memory(std::uint32_t addr, const std::uint8_t* in, std::size_t n) = 0;
  virtual void set_breakpoint(std::uint32_t addr, bool on) = 0;
};

class Debugger {
 public:
  virtual ~Debugger() = default;
  enum class Resume { cont, step, detach, kill };
  // The core stopped with a POSIX signal number (5 trap: start, breakpoint,
  // step; 4 illegal instruction; 11 bus error). Serves the debugger until
  // it resumes the core.
  virtual Resume stopped(DebugTarget& target, int signal) = 0;
  // The firmware returned exit_code, or the run was cut (signal != 0).
  virtual void ended(int exit_code, int signal) = 0;
};

}  // namespace gfx::cpu
