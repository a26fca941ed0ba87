// SPDX-License-Identifier: Apache-2.0
// Cpu: the firmware thread, the HAL callbacks and the bus accesses.
#include "gfx/cpu/cpu.h"

#include <iostream>
#include <stdexcept>

#include <fmt/format.h>

#include "gfx/log/log.h"

namespace gfx::cpu {
namespace {

// A CPU model used against its contract: said at level error of module cpu,
// then thrown (a bug in the platform, not bad input).
[[noreturn]] void contract_broken(const std::string& what) {
  gfx::log::get("cpu").error("gfx::cpu: {}", what);
  throw std::logic_error("gfx::cpu: " + what);
}

// The C HAL's operations table calls these with the Cpu as context.
std::uint32_t hal_read32(void* context, std::uintptr_t addr) {
  return static_cast<Cpu*>(context)->read32(addr);
}
void hal_write32(void* context, std::uintptr_t addr, std::uint32_t value) {
  static_cast<Cpu*>(context)->write32(addr, value);
}
void hal_wait_for_interrupt(void* context) { static_cast<Cpu*>(context)->wait_for_interrupt(); }

}  // namespace

const char* stop_reason_name(StopReason r) {
  switch (r) {
    case StopReason::none: return "none";
    case StopReason::deadlock: return "deadlock";
    case StopReason::sim_time_limit: return "sim_time_limit";
    case StopReason::interrupted: return "interrupted";
    case StopReason::bus_error: return "bus_error";
    case StopReason::illegal_instruction: return "illegal_instruction";
    case StopReason::debugger_kill: return "debugger_kill";
  }
  return "none";
}

sc_core::sc_time Cpu::QuantumKeeper::compute_local_quantum() {
  if (quantum == sc_core::SC_ZERO_TIME) return sc_core::SC_ZERO_TIME;  // sync at every access
  const sc_core::sc_time now = sc_core::sc_time_stamp();
  return quantum - sc_core::sc_time::from_value(now.value() % quantum.value());
}

Cpu::Cpu(const sc_core::sc_module_name& name, const CpuOptions& options)
    : sc_module(name), bus("bus"), irq("irq"), options_(options) {
  if (!(options_.clock_mhz > 0.0)) {
    contract_broken("CpuOptions::clock_mhz must be positive");
  }
  access_time_ = sc_core::sc_time(options_.bus_cycles_per_access * 1000.0 / options_.clock_mhz,
                                  sc_core::SC_NS);
  qk_.quantum = options_.quantum;
  qk_.reset();
  ops_.context = this;
  ops_.read32 = &hal_read32;
  ops_.write32 = &hal_write32;
  ops_.wait_for_interrupt = &hal_wait_for_interrupt;
  ops_.scene = [](void* context) { return static_cast<Cpu*>(context)->scene_; };
  SC_THREAD(run);
  // Firmware may keep a deep C stack (and the C++ it calls into); the
  // instruction-set simulator runs its translated code on it too.
  set_stack_size(8 << 20);
}

void Cpu::load_firmware(std::function<int()> entry) {
  if (running_) {
    contract_broken("load_firmware while a firmware is running on this CPU");
  }
  firmware_ = std::move(entry);
  exit_code_.reset();
  load_event_.notify(sc_core::SC_ZERO_TIME);
}

sc_core::sc_time Cpu::local_time() const {
  if (options_.timing == Timing::loosely_timed) return qk_.get_current_time();
  return kernel_time() + pending_compute_;
}

void Cpu::run() {
  for (;;) {
    while (!firmware_) wait(load_event_);
    std::function<int()> entry = std::move(firmware_);
    firmware_ = nullptr;
    running_ = true;
    qk_.reset();
    rebind();
    const int rc = entry();
    if (bind_ != &gfx_hal_vp_bind || gfx_hal_vp_bound() == &ops_) bind_(nullptr);
    if (!stopped()) {  // the firmware's end, in time
      if (options_.timing == Timing::loosely_timed) qk_.sync();
      wait_compute();
    }
    running_ = false;
    if (!stopped()) exit_code_ = rc;  // a cut run has no exit code
    done_event_.notify(sc_core::SC_ZERO_TIME);
    if (options_.stop_when_done && !stopped()) sc_core::sc_stop();
  }
}

bool Cpu::halt_if_stopped() {
  if (!stopped()) return false;
  if (!returns_after_stop_) wait(never_);  // never returns: the simulation is over
  return true;
}

void Cpu::wait_compute() {
  if (pending_compute_ == sc_core::SC_ZERO_TIME) return;
  const sc_core::sc_time t = pending_compute_;
  pending_compute_ = sc_core::SC_ZERO_TIME;
  wait(t);
}

void Cpu::compute(sc_core::sc_time t) {
  if (stopped()) return;
  if (options_.timing == Timing::loosely_timed) {
    qk_.inc(t);
    if (qk_.need_sync()) {
      ++stats_.syncs;
      qk_.sync();
    }
    return;
  }
  pending_compute_ += t;
  if (pending_compute_ >= options_.quantum) wait_compute();
}

std::uint32_t Cpu::access(tlm::tlm_command cmd, std::uint64_t addr, std::uint32_t data, unsigned length) {
  if (halt_if_stopped()) return cmd == tlm::TLM_READ_COMMAND ? 0 : data;
  if (options_.timing == Timing::strict) wait_compute();
  tx_.set_command(cmd);
  tx_.set_address(addr);
  tx_.set_data_ptr(reinterpret_cast<unsigned char*>(&data));
  tx_.set_data_length(length);
  tx_.set_streaming_width(length);
  tx_.set_byte_enable_ptr(nullptr);
  tx_.set_byte_enable_length(0);
  tx_.set_dmi_allowed(false);
  tx_.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  last_ = LastAccess{true, cmd == tlm::TLM_WRITE_COMMAND, addr, data, local_time()};

  // The access ends at stamp + delay; without back-pressure at the issue
  // time plus its own cycles. The difference is bus wait.
  const sc_core::sc_time nominal_end = local_time() + access_time_;
  if (options_.timing == Timing::loosely_timed) {
    sc_core::sc_time delay = qk_.get_local_time() + access_time_;
    bus->b_transport(tx_, delay);
    qk_.set(delay);
    if (qk_.get_current_time() > nominal_end) stats_.bus_wait_time += qk_.get_current_time() - nominal_end;
    if (qk_.need_sync()) {
      ++stats_.syncs;
      qk_.sync();
    }
  } else {
    sc_core::sc_time delay = access_time_;
    bus->b_transport(tx_, delay);
    wait(delay);
    if (sc_core::sc_time_stamp() > nominal_end) stats_.bus_wait_time += sc_core::sc_time_stamp() - nominal_end;
  }
  rebind();

  if (tx_.is_response_error()) {
    ++stats_.bus_errors;
    std::cerr << fmt::format("{}: {}: bus error on {} at 0x{:08x}: {}{}\n", name(), local_time().to_string(),
                             cmd == tlm::TLM_WRITE_COMMAND ? "write" : "read", addr, tx_.get_response_string(),
                             cmd == tlm::TLM_READ_COMMAND ? " (read returns 0)" : "");
    if (cmd == tlm::TLM_READ_COMMAND) data = 0;
  }
  if (cmd == tlm::TLM_READ_COMMAND) last_.value = data;
  return data;
}

std::uint32_t Cpu::read(std::uint64_t addr, unsigned length) {
  ++stats_.reads;
  return access(tlm::TLM_READ_COMMAND, addr, 0, length);
}

void Cpu::write(std::uint64_t addr, std::uint32_t value, unsigned length) {
  ++stats_.writes;
  if (posted_write_ == nullptr || length != 4 || stopped()) {
    access(tlm::TLM_WRITE_COMMAND, addr, value, length);
  } else if (options_.timing == Timing::loosely_timed) {
    post_loosely_timed(addr, value);
  } else {
    post_strict(addr, value);
  }
}

void Cpu::post_loosely_timed(std::uint64_t addr, std::uint32_t value) {
  // The target returns in zero simulated time (PostedWrite), so the kernel's
  // time is the same before and after, and the thread was never suspended:
  // the HAL binding is still this CPU's (no rebind). last_ is the access's
  // before the call, as access() has it; the call leaves the CPU alone, so
  // a refused write takes its address and value back from last_ (fewer
  // values kept across the call: this is every vertex register write).
  const sc_core::sc_time local = qk_.get_local_time();
  last_ = LastAccess{true, true, addr, value, kernel_time() + local};
  sc_core::sc_time delay = local + access_time_;
  if (!posted_write_(posted_target_, addr, value, delay)) {
    access(tlm::TLM_WRITE_COMMAND, last_.addr, last_.value, 4);
    return;
  }
  qk_.set(delay);
  const sc_core::sc_time nominal = local + access_time_;
  if (delay > nominal) stats_.bus_wait_time += delay - nominal;
}

void Cpu::post_strict(std::uint64_t addr, std::uint32_t value) {
  const sc_core::sc_time issued = kernel_time() + pending_compute_;  // local_time(), strict
  sc_core::sc_time delay = pending_compute_ + access_time_;
  if (!posted_write_(posted_target_, addr, value, delay)) {
    access(tlm::TLM_WRITE_COMMAND, addr, value, 4);
    return;
  }
  last_ = LastAccess{true, true, addr, value, issued};
  pending_compute_ = delay;
  const sc_core::sc_time end = kernel_time() + pending_compute_;
  const sc_core::sc_time nominal_end = issued + access_time_;
  if (end > nominal_end) stats_.bus_wait_time += end - nominal_end;
  rebind();
}

unsigned Cpu::debug_access(bool write, std::uint64_t addr, unsigned char* data, unsigned length) {
  tlm::tlm_generic_payload tx;
  tx.set_command(write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
  tx.set_address(addr);
  tx.set_data_ptr(data);
  tx.set_data_length(length);
  tx.set_streaming_width(length);
  return bus->transport_dbg(tx);
}

void Cpu::wait_for_interrupt() {
  if (halt_if_stopped()) return;
  ++stats_.irq_waits;
  // Bring the local time into SystemC time first; the wait also lets a
  // change of the interrupt line from this CPU's last access settle.
  if (options_.timing == Timing::loosely_timed) {
    ++stats_.syncs;
    qk_.sync();
  } else {
    wait_compute();
    wait(sc_core::SC_ZERO_TIME);
  }
  if (!irq.read() && why_no_irq_) {
    bool deadlock = false;
    {  // the reason is freed before the halt: a halted host firmware's stack is never unwound
      const std::string why = why_no_irq_();
      if (!why.empty()) {
        stop(StopReason::deadlock,
             fmt::format("deadlock at {}: the CPU waits for an interrupt that nothing in the simulation can raise ({}); {}",
                         sc_core::sc_time_stamp().to_string(), why, describe_state()));
        deadlock = true;
      }
    }
    if (deadlock) {
      halt_if_stopped();
      return;
    }
  }
  const sc_core::sc_time start = sc_core::sc_time_stamp();
  in_irq_wait_ = true;
  while (!irq.read()) wait(irq.value_changed_event());
  in_irq_wait_ = false;
  stats_.irq_wait_time += sc_core::sc_time_stamp() - start;
  qk_.reset();
  rebind();
}

std::string Cpu::describe_state() const {
  std::string s = describer_ ? describer_() : std::string();
  if (in_irq_wait_) s += std::string(s.empty() ? "" : ", ") + "waiting for an interrupt";
  if (!s.empty()) s += "; ";
  if (!last_.valid) return s + "no register access yet";
  std::string reg = namer_ ? namer_(last_.addr) : std::string();
  return s + fmt::format("last register access: {} {}0x{:08x} {} 0x{:08x} at {}", last_.write ? "write" : "read",
                         reg.empty() ? "" : reg + " at ", last_.addr, last_.write ? "<-" : "->", last_.value,
                         last_.time.to_string());
}

void Cpu::stop(StopReason reason, const std::string& message) {
  if (stopped()) return;
  stop_reason_ = reason;
  stop_message_ = message;
  sc_core::sc_stop();
}

}  // namespace gfx::cpu
