// SPDX-License-Identifier: Apache-2.0
// Peripheral: the TLM-2.0 target plumbing of a memory-mapped register
// block, for any model to derive from (as VCML's vcml::peripheral): the
// target socket `bus`, the register map that its Register members fill by
// adding themselves, address decoding, b_transport and transport_dbg, the
// error responses, the access log (its logger: reports at warn, every
// access at debug) and the access observer.
//
// Bus rules: the peripheral decodes absolute addresses [base, base + span)
// (give base 0 behind a router that strips it). Data is a host-endian
// uint32. Only 4-byte, 4-byte-aligned accesses without byte enables or
// streaming reach a register; everything else gets an error response
// (TLM_ADDRESS_ERROR_RESPONSE: outside the peripheral, misaligned, no
// register at the offset; TLM_BURST_ERROR_RESPONSE: length or streaming
// width not 4; TLM_BYTE_ENABLE_ERROR_RESPONSE: byte enables) and a call of
// on_bus_error with one line naming the access, the address and the
// reason. A write to a read-only register is answered TLM_OK_RESPONSE and
// ignored, as a hardware block would (on_read_only_write says more); a read
// of a write-only register reads what the register gives (0 without a
// callback) and calls on_write_only_read.
//
// transport_dbg reads any run of whole registers without side effects (a
// register whose read has side effects shows its last value) and writes
// read/write and write-one-to-clear registers' storage without callbacks;
// it stops at the first unmapped, read-only or write-only register and
// returns the bytes transferred; after a debug write, on_debug_write.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <spdlog/logger.h>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include "gfx/register_bank/register.h"

namespace gfx::register_bank {

// One register access, as seen by the access observer and the log.
struct AccessRecord {
  sc_core::sc_time time;  // when the initiator issued it (its local time)
  bool write = false;
  std::uint32_t offset = 0;
  const char* name = "";
  std::uint32_t value = 0;  // written or read
};

// What the bus plumbing counts (a peripheral's statistics extend it).
struct PeripheralStats {
  std::uint64_t reads = 0;           // bus reads that reached a register
  std::uint64_t writes = 0;          // bus writes that reached a register (RO included)
  std::uint64_t bus_errors = 0;      // accesses answered with an error response
  std::uint64_t ro_writes = 0;       // writes to read-only registers
  std::uint64_t wo_reads = 0;        // reads of write-only registers
  std::uint64_t debug_accesses = 0;  // transport_dbg calls
};

class Peripheral : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<Peripheral> bus;

  // Called for every register access that reached a register.
  void set_access_observer(std::function<void(const AccessRecord&)> observer) {
    observer_ = std::move(observer);
  }
  // Called after every `every`-th access that reached a register (the
  // accesses the observer sees), for what only counts them (a progress
  // line): cheaper than an observer at every access. 0 or null: none.
  void set_access_counter(std::uint64_t every, std::function<void()> counter) {
    counter_ = std::move(counter);
    counter_every_ = counter_ ? every : 0;
    counter_left_ = counter_every_;
  }

  // A posted write: a 4-byte write of the register at `addr` with the
  // effects of a bus write through b_transport (the peripheral's delay, the
  // count, the register's callback, the observer's record), without
  // decoding a generic payload. False, and nothing done, for anything but a
  // write of a writable register, and while accesses are logged at debug:
  // those go through b_transport.
  bool post_write(std::uint64_t addr, std::uint32_t value, sc_core::sc_time& delay);

  const std::vector<Register*>& registers() const { return registers_; }  // declared order
  Register* find(std::uint32_t offset) const;
  std::uint64_t base() const { return base_; }
  std::uint32_t span() const { return span_; }

 protected:
  // `access_delay` is added to the delay of every bus access (the
  // peripheral's own response time); `logger` takes the reports (warn) and,
  // at debug, one line per access that reached a register.
  Peripheral(const sc_core::sc_module_name& name, std::uint64_t base, std::uint32_t span,
             const sc_core::sc_time& access_delay, spdlog::logger& logger);

  // Where the bus counts go: the derived peripheral's statistics.
  virtual PeripheralStats& bus_stats() = 0;
  // An access answered with an error response (already counted): `what` is
  // "bus error: <read|write> at 0x<address>: <reason> (<response>)".
  virtual void on_bus_error(const std::string& what) { log(what); }
  // A write to a read-only register (counted, ignored, answered OK).
  virtual void on_read_only_write(Register& reg, std::uint32_t value);
  // A bus read of a write-only register (counted; it read what reg gave).
  virtual void on_write_only_read(Register& reg);
  // After a transport_dbg write (no callback ran).
  virtual void on_debug_write() {}
  // The debug line of an access: "<time in ns> W|R <register> 0x<value>".
  virtual std::string access_line(const AccessRecord& access) const;

  void log(const std::string& line) const { logger_.warn(line); }
  // Inside b_transport, and the initiator's time of that access (its local
  // time: a loosely-timed initiator runs ahead of SystemC time).
  bool in_access() const { return in_access_; }
  const sc_core::sc_time& access_issued() const { return access_issued_; }

  // For a derived peripheral that decodes a few registers itself for a
  // posted write (RegisterBank's vertex registers) and does what b_transport
  // would: adds access_delay(), counts the write in bus_stats() and in the
  // register (Register::store), carries out the register's behaviour (in an
  // AccessScope if that can report a misuse or wait) and calls
  // count_access(). Only while not watched(): while an observer takes a
  // record of every access or the log a line, post_write does it all.
  bool watched() const { return observer_ || logger_.should_log(spdlog::level::debug); }
  const sc_core::sc_time& access_delay() const { return access_delay_; }
  // in_access() and access_issued() for the scope's lifetime.
  class AccessScope {
   public:
    AccessScope(Peripheral& p, const sc_core::sc_time& issued) : p_(p) {
      p_.in_access_ = true;
      p_.access_issued_ = issued;
    }
    ~AccessScope() { p_.in_access_ = false; }
    AccessScope(const AccessScope&) = delete;
    AccessScope& operator=(const AccessScope&) = delete;

   private:
    Peripheral& p_;
  };
  // The access counter's countdown (set_access_counter), once an access.
  void count_access() {
    if (counter_left_ != 0 && --counter_left_ == 0) {
      counter_left_ = counter_every_;
      counter_();
    }
  }

 private:
  friend class Register;  // a register adds itself at its construction
  void add_register(Register& reg);

  void b_transport(tlm::tlm_generic_payload& tx, sc_core::sc_time& delay);
  // What b_transport and post_write do once a bus access has reached `reg`
  // (inside its AccessScope): the count, the register's read or write (or
  // the read-only / write-only report), the observer's record, the access
  // counter, the debug line. Returns the value read (or written).
  std::uint32_t reach(Register& reg, bool write, std::uint32_t value, const sc_core::sc_time& issued,
                      sc_core::sc_time& delay);
  unsigned int transport_dbg(tlm::tlm_generic_payload& tx);

  std::uint64_t base_;
  std::uint32_t span_;
  sc_core::sc_time access_delay_;
  spdlog::logger& logger_;
  std::vector<Register*> registers_;
  std::vector<Register*> by_word_;  // offset / 4 -> register or nullptr
  std::function<void(const AccessRecord&)> observer_;
  std::function<void()> counter_;
  std::uint64_t counter_every_ = 0, counter_left_ = 0;
  bool in_access_ = false;
  sc_core::sc_time access_issued_;
};

}  // namespace gfx::register_bank
