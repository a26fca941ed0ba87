// SPDX-License-Identifier: Apache-2.0
// Peripheral: decoding, error responses, the access log, debug access.
#include "gfx/register_bank/peripheral.h"

#include <cstring>

#include <fmt/format.h>

namespace gfx::register_bank {
namespace {

const char* command_name(tlm::tlm_command cmd) { return cmd == tlm::TLM_WRITE_COMMAND ? "write" : "read"; }

const char* response_name(tlm::tlm_response_status response) {
  switch (response) {
    case tlm::TLM_ADDRESS_ERROR_RESPONSE: return "TLM_ADDRESS_ERROR_RESPONSE";
    case tlm::TLM_BURST_ERROR_RESPONSE: return "TLM_BURST_ERROR_RESPONSE";
    case tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE: return "TLM_BYTE_ENABLE_ERROR_RESPONSE";
    default: return "TLM error response";
  }
}

std::string time_ns(const sc_core::sc_time& t) { return fmt::format("{:.3f} ns", t.to_seconds() * 1e9); }

}  // namespace

Peripheral::Peripheral(const sc_core::sc_module_name& name, std::uint64_t base, std::uint32_t span,
                       const sc_core::sc_time& access_delay, spdlog::logger& logger)
    : sc_module(name), bus("bus"), base_(base), span_(span), access_delay_(access_delay), logger_(logger),
      by_word_(span / 4, nullptr) {
  bus.register_b_transport(this, &Peripheral::b_transport);
  bus.register_transport_dbg(this, &Peripheral::transport_dbg);
}

void Peripheral::add_register(Register& reg) {
  sc_assert(reg.offset() % 4 == 0 && reg.offset() < span_);
  sc_assert(by_word_[reg.offset() / 4] == nullptr);  // two registers at one offset
  by_word_[reg.offset() / 4] = &reg;
  registers_.push_back(&reg);
}

Register* Peripheral::find(std::uint32_t offset) const {
  if (offset % 4 != 0 || offset >= span_) return nullptr;
  return by_word_[offset / 4];
}

std::string Peripheral::access_line(const AccessRecord& a) const {
  return fmt::format("{:>16} {} {:<22} 0x{:08x}", time_ns(a.time), a.write ? "W" : "R", a.name, a.value);
}

void Peripheral::on_read_only_write(Register& reg, std::uint32_t value) {
  log(fmt::format("{}: {}: {} write of 0x{:08x} at 0x{:08x}: read-only register: ignored", name(),
                  time_ns(access_issued_), reg.name(), value, base_ + reg.offset()));
}

void Peripheral::on_write_only_read(Register& reg) {
  log(fmt::format("{}: {}: {} read at 0x{:08x}: write-only register: reads 0", name(), time_ns(access_issued_),
                  reg.name(), base_ + reg.offset()));
}

void Peripheral::b_transport(tlm::tlm_generic_payload& tx, sc_core::sc_time& delay) {
  const sc_core::sc_time issued = sc_core::sc_time_stamp() + delay;
  delay += access_delay_;
  const AccessScope scope(*this, issued);  // also for the error reports below
  const tlm::tlm_command cmd = tx.get_command();
  if (cmd == tlm::TLM_IGNORE_COMMAND) {
    tx.set_response_status(tlm::TLM_OK_RESPONSE);
    return;
  }
  const std::uint64_t addr = tx.get_address();
  const std::uint64_t offset = addr - base_;  // wraps when addr < base
  const unsigned len = tx.get_data_length();

  tlm::tlm_response_status response = tlm::TLM_OK_RESPONSE;
  std::string reason;
  Register* reg = nullptr;
  if (addr < base_ || offset >= span_) {
    response = tlm::TLM_ADDRESS_ERROR_RESPONSE;
    reason = fmt::format("outside the register bank [0x{:08x}, 0x{:08x})", base_, base_ + span_);
  } else if (offset % 4 != 0) {
    response = tlm::TLM_ADDRESS_ERROR_RESPONSE;
    reason = fmt::format("misaligned (offset 0x{:03x} is not a multiple of 4)", offset);
  } else if (len != 4) {
    response = tlm::TLM_BURST_ERROR_RESPONSE;
    reason = fmt::format("length {}: registers are accessed as whole 4-byte words", len);
  } else if (tx.get_streaming_width() != 4) {
    response = tlm::TLM_BURST_ERROR_RESPONSE;
    reason = fmt::format("streaming width {}: no streaming to registers", tx.get_streaming_width());
  } else if (tx.get_byte_enable_ptr() != nullptr) {
    response = tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE;
    reason = "byte enables are not supported";
  } else if ((reg = find(static_cast<std::uint32_t>(offset))) == nullptr) {
    response = tlm::TLM_ADDRESS_ERROR_RESPONSE;
    reason = fmt::format("no register at offset 0x{:03x}", offset);
  }
  PeripheralStats& stats = bus_stats();
  if (response != tlm::TLM_OK_RESPONSE) {
    ++stats.bus_errors;
    on_bus_error(fmt::format("bus error: {} at 0x{:08x}: {} ({})", command_name(cmd), addr, reason,
                             response_name(response)));
    tx.set_response_status(response);
    return;
  }

  unsigned char* data = tx.get_data_ptr();
  const bool is_write = cmd == tlm::TLM_WRITE_COMMAND;
  std::uint32_t value = 0;
  if (is_write) std::memcpy(&value, data, 4);
  value = reach(*reg, is_write, value, issued, delay);
  if (!is_write) std::memcpy(data, &value, 4);
  tx.set_response_status(tlm::TLM_OK_RESPONSE);
}

bool Peripheral::post_write(std::uint64_t addr, std::uint32_t value, sc_core::sc_time& delay) {
  const std::uint64_t offset = addr - base_;  // wraps when addr < base
  if (addr < base_ || offset >= span_ || offset % 4 != 0 || logger_.should_log(spdlog::level::debug)) return false;
  Register* reg = by_word_[offset / 4];
  if (reg == nullptr || reg->access() == Access::ro) return false;
  const sc_core::sc_time issued = simcontext()->time_stamp() + delay;  // sc_time_stamp(), inline
  delay += access_delay_;
  const AccessScope scope(*this, issued);
  reach(*reg, true, value, issued, delay);
  return true;
}

std::uint32_t Peripheral::reach(Register& reg, bool write, std::uint32_t value, const sc_core::sc_time& issued,
                                sc_core::sc_time& delay) {
  PeripheralStats& stats = bus_stats();
  if (write) {
    ++stats.writes;
    if (reg.access() == Access::ro) {
      ++stats.ro_writes;
      on_read_only_write(reg, value);
    } else {
      reg.write(value, delay);
    }
  } else {
    ++stats.reads;
    value = reg.read(delay);
    if (reg.access() == Access::wo) {
      ++stats.wo_reads;
      on_write_only_read(reg);
    }
  }
  const AccessRecord record{issued, write, reg.offset(), reg.name(), value};
  if (observer_) observer_(record);
  count_access();
  if (logger_.should_log(spdlog::level::debug)) logger_.debug(access_line(record));
  return value;
}

unsigned int Peripheral::transport_dbg(tlm::tlm_generic_payload& tx) {
  ++bus_stats().debug_accesses;
  const tlm::tlm_command cmd = tx.get_command();
  const std::uint64_t addr = tx.get_address();
  const unsigned len = tx.get_data_length();
  if (cmd == tlm::TLM_IGNORE_COMMAND || addr < base_ || (addr - base_) % 4 != 0) return 0;
  unsigned char* data = tx.get_data_ptr();
  unsigned done = 0;
  for (std::uint64_t offset = addr - base_; done + 4 <= len && offset < span_; offset += 4, done += 4) {
    Register* reg = find(static_cast<std::uint32_t>(offset));
    if (reg == nullptr) break;
    if (cmd == tlm::TLM_READ_COMMAND) {
      const std::uint32_t v = reg->peek();
      std::memcpy(data + done, &v, 4);
    } else {
      if (reg->access() != Access::rw && reg->access() != Access::w1c) break;
      std::uint32_t v;
      std::memcpy(&v, data + done, 4);
      reg->poke(v);
    }
  }
  if (cmd == tlm::TLM_WRITE_COMMAND) on_debug_write();
  return done;
}

}  // namespace gfx::register_bank
