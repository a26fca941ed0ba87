// SPDX-License-Identifier: Apache-2.0
// Rv32Iss: Unicorn's RISCV32 core on the Cpu's thread, its hooks and the
// run loop (wfi, _exit, faults, the debugger's stops).
#include "gfx/cpu/rv32_iss.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

#include "rv32_decode.h"
#include "unicorn_api.h"

namespace gfx::cpu {

namespace {

constexpr std::uint32_t kPage = 4096;
constexpr std::uint64_t kChargeBatch = 256;  // instructions between compute() calls
constexpr std::uint64_t kNever = 0xffffffffu;  // an odd address: emulate until stopped

std::uint32_t pages(std::size_t bytes) {
  const std::size_t n = (bytes + kPage - 1) / kPage * kPage;
  return static_cast<std::uint32_t>(n == 0 ? kPage : n);
}

void check(uc_err e, const char* what) {
  if (e != UC_ERR_OK) throw std::runtime_error(std::string("Unicorn: ") + what + ": " + unicorn::api().strerror(e));
}

}  // namespace

Rv32Iss::Rv32Iss(Cpu& cpu, const ElfImage& elf, const Rv32MemoryMap& map, std::vector<std::uint8_t> scene_bytes,
                 double cpi)
    : cpu_(cpu), elf_(elf), map_(map), ns_per_instruction_(cpi * 1000.0 / cpu.options().clock_mhz) {
  check(unicorn::api().open(UC_ARCH_RISCV, UC_MODE_RISCV32, &uc_), "open RISCV32");
  memory_.assign(map.memory_bytes, 0);
  block_counts_.assign(map.memory_bytes / 2, 0);
  scene_ = std::move(scene_bytes);
  scene_.resize(pages(scene_.size()), 0);
  check(unicorn::api().mem_map_ptr(uc_, map.memory_base, map.memory_bytes, UC_PROT_ALL, memory_.data()), "map local memory");
  check(unicorn::api().mem_map_ptr(uc_, map.scene_base, static_cast<std::size_t>(scene_.size()), UC_PROT_READ | UC_PROT_WRITE,
                       scene_.data()),
        "map the scene image");
  check(unicorn::api().mmio_map(uc_, map.register_base, map.register_bytes, &Rv32Iss::on_mmio_read, this, &Rv32Iss::on_mmio_write,
                    this),
        "map the register bank");
  for (const ElfSegment& s : elf.segments()) {
    std::memcpy(&memory_[s.addr - map.memory_base], s.bytes.data(), s.bytes.size());  // the factory checked the fit
  }
  uc_hook h;
  check(unicorn::api().hook_add(uc_, &h, UC_HOOK_BLOCK, reinterpret_cast<void*>(&Rv32Iss::on_block), this, 1, 0), "block hook");
  check(unicorn::api().hook_add(uc_, &h, UC_HOOK_INTR, reinterpret_cast<void*>(&Rv32Iss::on_exception), this, 1, 0), "exceptions");
  check(unicorn::api().hook_add(uc_, &h, UC_HOOK_MEM_INVALID, reinterpret_cast<void*>(&Rv32Iss::on_invalid), this, 1, 0),
        "invalid accesses");
  if (const auto exit = elf.symbol("_exit"))
    check(unicorn::api().hook_add(uc_, &h, UC_HOOK_CODE, reinterpret_cast<void*>(&Rv32Iss::on_exit), this, *exit, *exit), "_exit");
  const std::uint32_t pc = elf.entry();
  check(unicorn::api().reg_write(uc_, UC_RISCV_REG_PC, &pc), "entry");
  last_pc_ = pc;
  cpu_.set_returns_after_stop(true);
  cpu_.set_describer([this] { return "the CPU (rv32) is at " + where(); });
}

Rv32Iss::~Rv32Iss() {
  if (uc_) unicorn::api().close(uc_);
}

// Hooks ----------------------------------------------------------------------

void Rv32Iss::on_block(uc_struct* uc, std::uint64_t addr, std::uint32_t size, void* self) {
  auto& s = *static_cast<Rv32Iss*>(self);
  s.completed_ += s.block_n_;
  s.block_start_ = static_cast<std::uint32_t>(addr);
  s.block_end_ = static_cast<std::uint32_t>(addr + size);
  s.block_n_ = s.count_block(s.block_start_, size);
  s.last_pc_ = s.block_start_;
  if (s.completed_ - s.charged_ >= kChargeBatch) s.charge();
  if (s.cpu_.stopped()) unicorn::api().emu_stop(uc);
}

void Rv32Iss::on_exit(uc_struct* uc, std::uint64_t, std::uint32_t, void* self) {
  auto& s = *static_cast<Rv32Iss*>(self);
  std::uint32_t a0 = 0;
  unicorn::api().reg_read(uc, UC_RISCV_REG_A0, &a0);
  s.exit_code_ = static_cast<std::int32_t>(a0);
  s.cause_ = Cause::exit;
  unicorn::api().emu_stop(uc);
}

void Rv32Iss::on_breakpoint(uc_struct* uc, std::uint64_t addr, std::uint32_t, void* self) {
  auto& s = *static_cast<Rv32Iss*>(self);
  if (addr == s.skip_breakpoint_) {  // resuming from this breakpoint: run its instruction
    s.skip_breakpoint_ = 1;
    return;
  }
  s.cause_ = Cause::breakpoint;
  unicorn::api().emu_stop(uc);
}

void Rv32Iss::on_exception(uc_struct* uc, std::uint32_t cause, void* self) {
  auto& s = *static_cast<Rv32Iss*>(self);
  s.cause_ = Cause::exception;
  s.exception_ = cause;
  unicorn::api().emu_stop(uc);
}

bool Rv32Iss::on_invalid(uc_struct*, int type, std::uint64_t addr, int size, std::int64_t, void* self) {
  auto& s = *static_cast<Rv32Iss*>(self);
  s.fault_.valid = true;
  s.fault_.fetch = type == UC_MEM_FETCH_UNMAPPED || type == UC_MEM_FETCH_PROT;
  s.fault_.write = type == UC_MEM_WRITE_UNMAPPED || type == UC_MEM_WRITE_PROT;
  s.fault_.addr = static_cast<std::uint32_t>(addr);
  s.fault_.size = size;
  return false;
}

std::uint64_t Rv32Iss::on_mmio_read(uc_struct*, std::uint64_t offset, unsigned size, void* self) {
  auto& s = *static_cast<Rv32Iss*>(self);
  s.charge();
  return s.cpu_.read(s.map_.register_base + offset, size);
}

void Rv32Iss::on_mmio_write(uc_struct*, std::uint64_t offset, unsigned size, std::uint64_t value, void* self) {
  auto& s = *static_cast<Rv32Iss*>(self);
  s.charge();
  s.cpu_.write(s.map_.register_base + offset, static_cast<std::uint32_t>(value), size);
}

// Counting -------------------------------------------------------------------

std::uint16_t Rv32Iss::half(std::uint32_t addr) const {
  std::uint16_t h = 0;
  const std::uint64_t at = static_cast<std::uint64_t>(addr) - map_.memory_base;
  if (at + 2 <= memory_.size()) {
    std::memcpy(&h, &memory_[at], 2);
  } else {
    unicorn::api().mem_read(uc_, addr, &h, 2);
  }
  return h;
}

unsigned Rv32Iss::count(std::uint32_t from, std::uint32_t to) const {
  unsigned n = 0;
  for (std::uint32_t a = from; a < to; ++n) a += rv32::length(half(a));
  return n;
}

unsigned Rv32Iss::count_block(std::uint32_t addr, std::uint32_t size) {
  const std::uint64_t slot = (static_cast<std::uint64_t>(addr) - map_.memory_base) / 2;
  if (slot >= block_counts_.size() || size >= 0x10000) return count(addr, addr + size);
  std::uint32_t& e = block_counts_[slot];
  if ((e >> 16) != size || e == 0) e = size << 16 | count(addr, addr + size);
  return e & 0xffffu;
}

void Rv32Iss::charge() {
  if (completed_ == charged_) return;
  const sc_core::sc_time total(static_cast<double>(completed_) * ns_per_instruction_, sc_core::SC_NS);
  const sc_core::sc_time delta = total - charged_time_;
  charged_ = completed_;
  charged_time_ = total;
  cpu_.compute(delta);
}

// The emulation stopped at pc: how much of the block it was in ran.
// before_pc: it stopped in front of pc (a code hook, an exception, a
// fault), so the block ran up to pc; else (wfi, a step, a stop request) pc
// is where it goes on, and a pc outside the block means all of it ran.
void Rv32Iss::account_stop(std::uint32_t pc, bool before_pc) {
  if (before_pc || (pc > block_start_ && pc < block_end_)) {
    completed_ += (pc >= block_start_ && pc <= block_end_) ? count(block_start_, pc) : 0;
  } else {
    completed_ += block_n_;
  }
  block_n_ = 0;
  block_start_ = block_end_ = pc;
  last_pc_ = pc;
}

std::uint32_t Rv32Iss::fault_pc() const {
  for (std::uint32_t a = block_start_; a < block_end_;) {
    std::uint32_t insn = half(a);
    if (rv32::length(static_cast<std::uint16_t>(insn)) == 4) insn |= static_cast<std::uint32_t>(half(a + 2)) << 16;
    if (const auto op = rv32::memory_operand(insn)) {
      const std::uint32_t ea = reg(op->base) + static_cast<std::uint32_t>(op->offset);
      if (ea <= fault_.addr && fault_.addr - ea < 4) return a;
    }
    a += rv32::length(static_cast<std::uint16_t>(insn));
  }
  return block_start_;
}

// The run loop ---------------------------------------------------------------

int Rv32Iss::run() {
  if (debugger_ && !debug_stop(5)) return -1;
  std::uint32_t pc = reg(kPc);
  for (;;) {
    cause_ = Cause::none;
    fault_ = Fault{};
    const uc_err e = unicorn::api().emu_start(uc_, pc, kNever, 0, stepping_ ? 1 : 0);
    pc = reg(kPc);
    if (e != UC_ERR_OK && fault_.valid) {
      const std::uint32_t at = fault_.fetch ? fault_.addr : fault_pc();
      account_stop(at, true);
      const std::string fn = elf_.function_at(fault_.fetch ? block_start_ : at);
      fail(StopReason::bus_error, 11,
           fmt::format("bus error at pc 0x{:08x}{}: {} 0x{:08x}, outside every mapped region ({})", at,
                       fn.empty() ? "" : " in " + fn,
                       fault_.fetch ? "an instruction fetch from"
                                    : fmt::format("a {}-byte {} of", fault_.size, fault_.write ? "write" : "read"),
                       fault_.addr, region_list()));
      return -1;
    }
    if (e != UC_ERR_OK) {
      account_stop(pc, true);
      fail(StopReason::illegal_instruction, 4, fmt::format("the emulation failed at {}: {}", where(), unicorn::api().strerror(e)));
      return -1;
    }
    // Unicorn reports an exception with the pc 4 past the instruction that
    // raised it (as if to return from an ecall), whatever its length.
    if (cause_ == Cause::exception) set_reg(kPc, pc -= 4);
    const bool before = cause_ == Cause::exit || cause_ == Cause::breakpoint || cause_ == Cause::exception;
    account_stop(pc, before);
    if (cpu_.stopped()) return -1;
    if (cause_ == Cause::exit) {
      charge();
      if (debugger_) debugger_->ended(exit_code_, 0);
      return exit_code_;
    }
    if (cause_ == Cause::exception) {
      std::uint32_t insn = half(pc);
      if (rv32::length(static_cast<std::uint16_t>(insn)) == 4) insn |= static_cast<std::uint32_t>(half(pc + 2)) << 16;
      const bool illegal = exception_ == 2;
      const char* what = exception_ == 3 ? "an ebreak" : exception_ >= 8 && exception_ <= 11 ? "an ecall" : "an exception";
      fail(StopReason::illegal_instruction, illegal ? 4 : 5,
           illegal ? fmt::format("illegal instruction 0x{:0{}x} at {}", insn,
                                 rv32::length(static_cast<std::uint16_t>(insn)) * 2, where())
                   : fmt::format("{} (mcause {}) at {}: the platform has no trap handler", what, exception_, where()));
      return -1;
    }
    if (cause_ == Cause::breakpoint || stepping_) {
      if (!debug_stop(5)) return -1;
      continue;
    }
    std::uint32_t prev = 0;
    if (pc >= 4 && read_memory(pc - 4, reinterpret_cast<std::uint8_t*>(&prev), 4) && prev == rv32::kWfi) {
      charge();
      cpu_.wait_for_interrupt();
      if (cpu_.stopped()) return -1;
    }
  }
}

bool Rv32Iss::debug_stop(int signal) {
  charge();
  const std::uint32_t pc = reg(kPc);
  switch (debugger_->stopped(*this, signal)) {
    case Debugger::Resume::cont: stepping_ = false; break;
    case Debugger::Resume::step: stepping_ = true; break;
    case Debugger::Resume::detach: {
      stepping_ = false;
      debugger_ = nullptr;
      const auto all = breakpoints_;
      for (const auto& [addr, hook] : all) set_breakpoint(addr, false);
      break;
    }
    case Debugger::Resume::kill:
      cpu_.stop(StopReason::debugger_kill, fmt::format("the debugger killed the firmware at {}", where()));
      return false;
  }
  if (breakpoints_.count(pc)) skip_breakpoint_ = pc;
  return true;
}

void Rv32Iss::fail(StopReason reason, int signal, const std::string& message) {
  charge();
  if (debugger_) {
    debugger_->stopped(*this, signal);  // let it look; whatever it says, the run ends here
    debugger_->ended(0, signal);
  }
  cpu_.stop(reason, message);
}

std::string Rv32Iss::where() const {
  const std::string fn = elf_.function_at(last_pc_);
  // A leaf function (the HAL's) says little: its caller, by the return address.
  const std::string caller = elf_.function_at(reg(1));
  return fmt::format("pc 0x{:08x}{}{}", last_pc_, fn.empty() ? "" : " in " + fn,
                     caller.empty() || caller == fn ? "" : ", called from " + caller);
}

std::string Rv32Iss::region_list() const {
  return fmt::format("local memory [0x{:08x}, 0x{:08x}), scene image [0x{:08x}, 0x{:08x}), register bank [0x{:08x}, "
                     "0x{:08x})",
                     map_.memory_base, map_.memory_base + map_.memory_bytes, map_.scene_base,
                     map_.scene_base + static_cast<std::uint32_t>(scene_.size()), map_.register_base,
                     map_.register_base + map_.register_bytes);
}

// DebugTarget ----------------------------------------------------------------

std::uint32_t Rv32Iss::reg(unsigned n) const {
  std::uint32_t v = 0;
  if (n == 0) return 0;
  unicorn::api().reg_read(uc_, n == kPc ? UC_RISCV_REG_PC : UC_RISCV_REG_X0 + static_cast<int>(n), &v);
  return v;
}

void Rv32Iss::set_reg(unsigned n, std::uint32_t value) {
  if (n == 0 || n > kPc) return;
  unicorn::api().reg_write(uc_, n == kPc ? UC_RISCV_REG_PC : UC_RISCV_REG_X0 + static_cast<int>(n), &value);
  if (n == kPc) last_pc_ = value;
}

bool Rv32Iss::read_memory(std::uint32_t addr, std::uint8_t* out, std::size_t n) {
  if (addr >= map_.register_base && addr - map_.register_base < map_.register_bytes)
    return cpu_.debug_access(false, addr, out, static_cast<unsigned>(n)) == n;
  return unicorn::api().mem_read(uc_, addr, out, n) == UC_ERR_OK;
}

bool Rv32Iss::write_memory(std::uint32_t addr, const std::uint8_t* in, std::size_t n) {
  if (addr >= map_.register_base && addr - map_.register_base < map_.register_bytes) {
    std::vector<std::uint8_t> copy(in, in + n);
    return cpu_.debug_access(true, addr, copy.data(), static_cast<unsigned>(n)) == n;
  }
  if (unicorn::api().mem_write(uc_, addr, in, n) != UC_ERR_OK) return false;
  std::fill(block_counts_.begin(), block_counts_.end(), 0);
  unicorn::api().ctl(uc_, UC_CTL_WRITE(UC_CTL_TB_REMOVE_CACHE, 2), addr, addr + static_cast<std::uint64_t>(n));  // code may have changed
  return true;
}

void Rv32Iss::set_breakpoint(std::uint32_t addr, bool on) {
  const auto it = breakpoints_.find(addr);
  if (on && it == breakpoints_.end()) {
    uc_hook h = 0;
    if (unicorn::api().hook_add(uc_, &h, UC_HOOK_CODE, reinterpret_cast<void*>(&Rv32Iss::on_breakpoint), this, addr, addr) !=
        UC_ERR_OK)
      return;
    breakpoints_[addr] = h;
  } else if (!on && it != breakpoints_.end()) {
    unicorn::api().hook_del(uc_, it->second);
    breakpoints_.erase(it);
  } else {
    return;
  }
  unicorn::api().ctl(uc_, UC_CTL_WRITE(UC_CTL_TB_REMOVE_CACHE, 2), addr, addr + 4);  // translated code learns of the change
}

}  // namespace gfx::cpu
