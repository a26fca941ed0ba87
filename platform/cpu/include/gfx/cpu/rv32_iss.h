// SPDX-License-Identifier: Apache-2.0
// The RV32 instruction-set simulator: Unicorn (QEMU's TCG, RISCV32 mode)
// runs an ELF firmware (rv32imc) on the Cpu's SC_THREAD, in the platform's
// memory map: local memory (code, data, stack; the ELF's segments), the
// scene image region, and the register bank's window, mapped as MMIO: each
// access there is a TLM-2.0 b_transport through the Cpu, whose timing
// (quantum keeper at lt, synchronised at at and cycle, back-pressure
// stalls) applies as for host firmware.
//
// Time: instructions x CPI at the CPU clock, plus the bus accesses' cycles.
// Instructions are counted per translated block (a block hook adds the
// block's instructions, decoded from their lengths, when it is entered; a
// block cut short by wfi, a breakpoint or a fault is counted up to where
// it stopped): the count does not depend on the host, so two runs agree.
// A register access is timed after the blocks before it (at most one
// block's instructions early).
//
// wfi returns from the emulation; the Cpu waits for its irq (or finds a
// deadlock), then the emulation resumes after it. The firmware ends at
// `_exit` (crt0.S), whose a0 is the exit code. A load, store or fetch
// outside every mapped region, an illegal instruction or another exception
// ends the run (StopReason bus_error / illegal_instruction) with one line:
// the PC, its function (ELF symbols) and the address.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gfx/cpu/cpu.h"
#include "gfx/cpu/debugger.h"
#include "gfx/cpu/elf_image.h"

struct uc_struct;

namespace gfx::cpu {

struct Rv32MemoryMap {
  std::uint32_t memory_base = 0x00000000u;  // local memory (platform.cpu.memory_base)
  std::uint32_t memory_bytes = 64 * 1024;   // platform.cpu.memory_bytes (4 KiB pages)
  std::uint32_t scene_base = 0x10000000u;   // platform.cpu.scene_base
  std::uint32_t register_base = 0x80000000u;
  std::uint32_t register_bytes = 0x1000;
};

class Rv32Iss : public DebugTarget {
 public:
  // The scene region holds scene_bytes (rounded up to 4 KiB pages). Throws
  // std::runtime_error if Unicorn refuses the map (the caller checks it).
  Rv32Iss(Cpu& cpu, const ElfImage& elf, const Rv32MemoryMap& map, std::vector<std::uint8_t> scene_bytes,
          double cpi);
  ~Rv32Iss() override;
  Rv32Iss(const Rv32Iss&) = delete;
  Rv32Iss& operator=(const Rv32Iss&) = delete;

  // On the Cpu's thread: from the entry point to _exit (its exit code), or
  // until the run is stopped (then -1; the Cpu has the reason).
  int run();
  void attach(Debugger* debugger) { debugger_ = debugger; }

  std::uint64_t instructions() const { return completed_; }
  // "pc 0x... in FUNCTION" of the block running now (or where it stopped).
  std::string where() const;

  // DebugTarget
  std::uint32_t reg(unsigned n) const override;
  void set_reg(unsigned n, std::uint32_t value) override;
  bool read_memory(std::uint32_t addr, std::uint8_t* out, std::size_t n) override;
  bool write_memory(std::uint32_t addr, const std::uint8_t* in, std::size_t n) override;
  void set_breakpoint(std::uint32_t addr, bool on) override;

 private:
  enum class Cause { none, exit, breakpoint, exception };
  struct Fault {
    bool valid = false;
    bool fetch = false, write = false;
    std::uint32_t addr = 0;
    int size = 0;
  };

  static void on_block(uc_struct* uc, std::uint64_t addr, std::uint32_t size, void* self);
  static void on_exit(uc_struct* uc, std::uint64_t addr, std::uint32_t size, void* self);
  static void on_breakpoint(uc_struct* uc, std::uint64_t addr, std::uint32_t size, void* self);
  static void on_exception(uc_struct* uc, std::uint32_t cause, void* self);
  static bool on_invalid(uc_struct* uc, int type, std::uint64_t addr, int size, std::int64_t value, void* self);
  static std::uint64_t on_mmio_read(uc_struct* uc, std::uint64_t offset, unsigned size, void* self);
  static void on_mmio_write(uc_struct* uc, std::uint64_t offset, unsigned size, std::uint64_t value, void* self);

  std::uint16_t half(std::uint32_t addr) const;
  unsigned count(std::uint32_t from, std::uint32_t to) const;  // instructions in [from, to)
  unsigned count_block(std::uint32_t addr, std::uint32_t size);  // count(), remembered per block
  void charge();  // completed instructions to the Cpu as compute time
  void account_stop(std::uint32_t pc, bool before_pc);
  std::uint32_t fault_pc() const;  // the load/store of the block that hit fault_.addr
  std::string region_list() const;
  // A fault or exception: the debugger sees it, then the run stops.
  void fail(StopReason reason, int signal, const std::string& message);
  // Serves the debugger at a stop; false if it killed the run.
  bool debug_stop(int signal);

  Cpu& cpu_;
  const ElfImage& elf_;
  Rv32MemoryMap map_;
  uc_struct* uc_ = nullptr;
  std::vector<std::uint8_t> memory_, scene_;
  // Blocks in local memory by (start - memory_base) / 2: size << 16 | count
  // (0: not seen). Cleared when a debugger writes memory.
  std::vector<std::uint32_t> block_counts_;
  double ns_per_instruction_ = 10.0;
  std::uint64_t completed_ = 0;  // instructions of the blocks that ran
  std::uint64_t charged_ = 0;    // of which passed to the Cpu as time
  sc_core::sc_time charged_time_ = sc_core::SC_ZERO_TIME;
  std::uint32_t block_start_ = 0, block_end_ = 0;
  unsigned block_n_ = 0;  // the current block's instructions (not yet in completed_)
  std::uint32_t last_pc_ = 0;
  Cause cause_ = Cause::none;
  std::uint32_t exception_ = 0;
  Fault fault_;
  int exit_code_ = 0;
  Debugger* debugger_ = nullptr;
  bool stepping_ = false;
  std::uint32_t skip_breakpoint_ = 1;  // an odd address: none
  std::map<std::uint32_t, std::size_t> breakpoints_;  // address -> Unicorn hook
};

}  // namespace gfx::cpu
