// SPDX-License-Identifier: Apache-2.0
// One 32-bit register of a peripheral (in the style of VCML's reg<u32>):
// name, offset, access type, reset value and write mask, its stored value,
// and optional read/write callbacks that give it behaviour. Counts its
// accesses. A register constructed with its peripheral adds itself to it
// (in declaration order); the peripheral decodes the bus access and
// enforces the access type.
#pragma once

#include <cstdint>
#include <functional>
#include <utility>

#include <systemc>

namespace gfx::register_bank {

enum class Access {
  rw,   // read/write storage
  ro,   // read-only (a write is refused by the peripheral)
  wo,   // write-only command; reads return 0
  w1c,  // write one to clear
};

const char* to_string(Access access);

class Peripheral;

class Register {
 public:
  // A read callback returns the value to read; a write callback gets the
  // value as written and stores what it keeps (write_mask() says which bits
  // are storage). Both may wait() or add to delay.
  using ReadHook = std::function<std::uint32_t(sc_core::sc_time& delay)>;
  using WriteHook = std::function<void(std::uint32_t value, sc_core::sc_time& delay)>;

  // A register of `host`: it adds itself to the host's register map.
  Register(Peripheral& host, const char* name, std::uint32_t offset, Access access, std::uint32_t reset_value = 0,
           std::uint32_t write_mask = 0xFFFFFFFFu);
  // A free-standing register (no bus, no host).
  Register(const char* name, std::uint32_t offset, Access access, std::uint32_t reset_value = 0,
           std::uint32_t write_mask = 0xFFFFFFFFu)
      : name_(name), offset_(offset), access_(access), reset_value_(reset_value),
        write_mask_(write_mask), value(reset_value) {}

  Register(const Register&) = delete;
  Register& operator=(const Register&) = delete;

  const char* name() const { return name_; }
  std::uint32_t offset() const { return offset_; }
  Access access() const { return access_; }
  std::uint32_t reset_value() const { return reset_value_; }
  std::uint32_t write_mask() const { return write_mask_; }

  // The read callback replaces the plain read of `value`. side_effects: the
  // read changes state (e.g. a ZBT access), so a debug read (peek) returns
  // `value`, the last value read, instead of calling it.
  void on_read(ReadHook hook, bool side_effects = false) {
    read_hook_ = std::move(hook);
    read_has_side_effects_ = side_effects;
  }
  // The write callback replaces the plain store into `value`.
  void on_write(WriteHook hook) { write_hook_ = std::move(hook); }

  // Callbacks that are member functions of the register's peripheral
  // (VCML's reg::on_read/on_write): control.on_write(&RegisterBank::write_control).
  template <class Host>
  void on_read(std::uint32_t (Host::*fn)(sc_core::sc_time&), bool side_effects = false) {
    Host* host = host_as<Host>();
    on_read([host, fn](sc_core::sc_time& delay) { return (host->*fn)(delay); }, side_effects);
  }
  template <class Host>
  void on_write(void (Host::*fn)(std::uint32_t, sc_core::sc_time&)) {
    Host* host = host_as<Host>();
    on_write([host, fn](std::uint32_t v, sc_core::sc_time& delay) { (host->*fn)(v, delay); });
  }

  // A bus read / write (counted).
  std::uint32_t read(sc_core::sc_time& delay);
  void write(std::uint32_t data, sc_core::sc_time& delay) {  // inline: every vertex register write
    ++writes_;
    const std::uint32_t masked = data & write_mask_;
    if (write_hook_) {
      write_hook_(data, delay);
    } else if (access_ == Access::w1c) {
      value &= ~masked;
    } else if (access_ != Access::ro) {
      value = masked;
    }
  }

  // A counted write of the storage through the write mask, without the
  // callback: for a peripheral's own write path to a read/write register
  // whose behaviour it carries out itself (Peripheral::watched()).
  void store(std::uint32_t data) {
    ++writes_;
    value = data & write_mask_;
  }

  // Debug access: no callbacks, no side effects, not counted. poke stores
  // the masked value as is (also into w1c registers).
  std::uint32_t peek() const;
  void poke(std::uint32_t data) { value = data & write_mask_; }

  void reset() { value = reset_value_; }

  std::uint64_t reads() const { return reads_; }
  std::uint64_t writes() const { return writes_; }

 private:
  template <class Host>
  Host* host_as() const {
    Host* host = dynamic_cast<Host*>(host_);
    sc_assert(host != nullptr);  // a member-function callback needs the register's peripheral
    return host;
  }

  Peripheral* host_ = nullptr;
  const char* name_;
  std::uint32_t offset_;
  Access access_;
  std::uint32_t reset_value_;
  std::uint32_t write_mask_;
  ReadHook read_hook_;
  WriteHook write_hook_;
  bool read_has_side_effects_ = false;
  std::uint64_t reads_ = 0;
  std::uint64_t writes_ = 0;

 public:
  std::uint32_t value;  // the stored value
};

}  // namespace gfx::register_bank
