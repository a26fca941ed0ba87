// Cpu: the firmware thread, the HAL callbacks and the bus accesses.
#include "gfx/cpu/cpu.h"

#include <iostream>

#include <fmt/format.h>

namespace gfx::cpu {
namespace {

// The C HAL's operations table calls these with the Cpu as context.
std::uint32_t hal_read32(void* context, std::uintptr_t addr) {
  return static_cast<Cpu*>(context)->read32(addr);
}
void hal_write32(void* context, std::uintptr_t addr, std::uint32_t value) {
  static_cast<Cpu*>(context)->write32(addr, value);
}
void hal_wait_for_interrupt(void* context) { static_cast<Cpu*>(context)->wait_for_interrupt(); }

}  // namespace

sc_core::sc_time Cpu::QuantumKeeper::compute_local_quantum() {
  if (quantum == sc_core::SC_ZERO_TIME) return sc_core::SC_ZERO_TIME;  // sync at every access
  const sc_core::sc_time now = sc_core::sc_time_stamp();
  return quantum - sc_core::sc_time::from_value(now.value() % quantum.value());
}

Cpu::Cpu(const sc_core::sc_module_name& name, const CpuOptions& options)
    : sc_module(name), bus("bus"), irq("irq"), options_(options) {
  if (!(options_.clock_mhz > 0.0)) {
    SC_REPORT_ERROR("gfx/cpu", "CpuOptions::clock_mhz must be positive");
  }
  access_time_ = sc_core::sc_time(options_.bus_cycles_per_access * 1000.0 / options_.clock_mhz,
                                  sc_core::SC_NS);
  qk_.quantum = options_.quantum;
  qk_.reset();
  ops_.context = this;
  ops_.read32 = &hal_read32;
  ops_.write32 = &hal_write32;
  ops_.wait_for_interrupt = &hal_wait_for_interrupt;
  SC_THREAD(run);
  // Firmware may keep a deep C stack (and the C++ it calls into).
  set_stack_size(1 << 20);
}

void Cpu::load_firmware(std::function<int()> entry) {
  if (running_) {
    SC_REPORT_ERROR("gfx/cpu", "load_firmware while a firmware is running on this CPU");
    return;
  }
  firmware_ = std::move(entry);
  exit_code_.reset();
  load_event_.notify(sc_core::SC_ZERO_TIME);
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
    if (gfx_hal_vp_bound() == &ops_) gfx_hal_vp_bind(nullptr);
    if (options_.timing == Timing::loosely_timed) qk_.sync();  // the firmware's end, in time
    running_ = false;
    exit_code_ = rc;
    done_event_.notify(sc_core::SC_ZERO_TIME);
    if (options_.stop_when_done) sc_core::sc_stop();
  }
}

void Cpu::access(tlm::tlm_command cmd, std::uint64_t addr, std::uint32_t& data) {
  tx_.set_command(cmd);
  tx_.set_address(addr);
  tx_.set_data_ptr(reinterpret_cast<unsigned char*>(&data));
  tx_.set_data_length(4);
  tx_.set_streaming_width(4);
  tx_.set_byte_enable_ptr(nullptr);
  tx_.set_byte_enable_length(0);
  tx_.set_dmi_allowed(false);
  tx_.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);

  if (options_.timing == Timing::loosely_timed) {
    sc_core::sc_time delay = qk_.get_local_time() + access_time_;
    bus->b_transport(tx_, delay);
    qk_.set(delay);
    if (qk_.need_sync()) {
      ++stats_.syncs;
      qk_.sync();
    }
  } else {
    sc_core::sc_time delay = access_time_;
    bus->b_transport(tx_, delay);
    wait(delay);
  }
  rebind();

  if (tx_.is_response_error()) {
    ++stats_.bus_errors;
    std::cerr << fmt::format("{}: {}: bus error on {} at 0x{:08x}: {}{}\n", name(),
                             qk_.get_current_time().to_string(),
                             cmd == tlm::TLM_WRITE_COMMAND ? "write" : "read", addr,
                             tx_.get_response_string(),
                             cmd == tlm::TLM_READ_COMMAND ? " (read returns 0)" : "");
    if (cmd == tlm::TLM_READ_COMMAND) data = 0;
  }
}

std::uint32_t Cpu::read32(std::uint64_t addr) {
  std::uint32_t data = 0;
  ++stats_.reads;
  access(tlm::TLM_READ_COMMAND, addr, data);
  return data;
}

void Cpu::write32(std::uint64_t addr, std::uint32_t value) {
  ++stats_.writes;
  access(tlm::TLM_WRITE_COMMAND, addr, value);
}

void Cpu::wait_for_interrupt() {
  ++stats_.irq_waits;
  // Bring the local time into SystemC time first; the wait also lets a
  // change of the interrupt line from this CPU's last access settle.
  if (options_.timing == Timing::loosely_timed) {
    ++stats_.syncs;
    qk_.sync();
  } else {
    wait(sc_core::SC_ZERO_TIME);
  }
  const sc_core::sc_time start = sc_core::sc_time_stamp();
  while (!irq.read()) wait(irq.value_changed_event());
  stats_.irq_wait_time += sc_core::sc_time_stamp() - start;
  qk_.reset();
  rebind();
}

}  // namespace gfx::cpu
