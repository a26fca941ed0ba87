// SPDX-License-Identifier: Apache-2.0
// Test bench of the register bank: a fake accelerator behind the bank, a
// scripted TLM initiator in front of it, the interrupt line, the bank's log;
// and, on the same simulation, a second, minimal peripheral on the
// Peripheral base with its own initiator (peripheral_test.cpp) and a second
// bank with an access delay (posted_write_test.cpp).
// One elaboration per process (see sc_gtest_main.cpp); bench() builds it on
// first use and each test calls bench().fresh() first.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

#include "gfx/log/log.h"
#include "gfx/register_bank/register_bank.h"
#include "script_initiator.h"

namespace gfx::register_bank::test {

inline std::uint32_t bits(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

// A fake pipeline: an input FIFO of `depth` vertices that only the test
// drains, a small ZBT, settable counters, and a record of every call.
struct FakePort : AcceleratorPort {
  struct MatrixRow {
    MatrixSel matrix;
    unsigned row;
    std::array<float, 4> values;
  };
  unsigned depth = 4;
  std::deque<HostVertex> fifo;
  std::vector<HostVertex> drained;
  std::vector<MatrixRow> rows;
  std::vector<FrameConfig> frames_started;
  unsigned frames_ended = 0;
  unsigned soft_resets = 0;
  Counters counts;
  std::vector<std::uint64_t> zbt = std::vector<std::uint64_t>(1024, 0);
  unsigned zbt_accesses = 0;
  sc_core::sc_event space;  // notified when the test drains

  void clear() {
    fifo.clear();
    drained.clear();
    rows.clear();
    frames_started.clear();
    frames_ended = 0;
    counts = Counters{};
    std::fill(zbt.begin(), zbt.end(), 0);
    zbt_accesses = 0;
  }
  void drain(std::size_t n) {
    for (; n > 0 && !fifo.empty(); --n) {
      drained.push_back(fifo.front());
      fifo.pop_front();
    }
    space.notify();
  }

  void soft_reset() override { ++soft_resets; }
  void load_matrix_row(MatrixSel m, unsigned row, const std::array<float, 4>& v) override {
    rows.push_back({m, row, v});
  }
  void frame_start(const FrameConfig& c) override { frames_started.push_back(c); }
  void push_vertex(const HostVertex& v, sc_core::sc_time&) override {
    while (fifo.size() >= depth) sc_core::wait(space);  // the bus access stalls
    fifo.push_back(v);
  }
  void frame_end(sc_core::sc_time&) override { ++frames_ended; }
  Status status() const override {
    return Status{!fifo.empty(), static_cast<unsigned>(fifo.size()), fifo.size() >= depth};
  }
  Counters counters() const override { return counts; }
  std::uint32_t zbt_words() const override { return static_cast<std::uint32_t>(zbt.size()); }
  std::uint64_t zbt_read(std::uint32_t addr, sc_core::sc_time&) override {
    ++zbt_accesses;
    return zbt.at(addr);
  }
  void zbt_write(std::uint32_t addr, std::uint64_t data, unsigned lanes, sc_core::sc_time&) override {
    ++zbt_accesses;
    for (unsigned k = 0; k < 4; ++k) {
      if (lanes & (1u << k)) {
        const std::uint64_t lane = std::uint64_t{0x1FF} << (9 * k);
        zbt.at(addr) = (zbt.at(addr) & ~lane) | (data & lane);
      }
    }
  }
};

// A peripheral other than the bank on the Peripheral base: three registers
// that add themselves, member-function callbacks, the base's default
// reports and access line (on module regs' logger) and a 5 ns access delay.
struct ScratchPeripheral : Peripheral {
  static constexpr std::uint64_t base_address = 0x40000000u;
  Register value{*this, "VALUE", 0x0, Access::rw, 0x11, 0xFF};
  Register doubled{*this, "DOUBLED", 0x4, Access::ro};
  Register kick{*this, "KICK", 0x8, Access::wo};
  PeripheralStats counts;
  unsigned kicks = 0, debug_writes = 0;

  explicit ScratchPeripheral(const sc_core::sc_module_name& n)
      : Peripheral(n, base_address, 0x100, sc_core::sc_time(5, sc_core::SC_NS), gfx::log::get("regs")) {
    doubled.on_read(&ScratchPeripheral::read_doubled);
    kick.on_write(&ScratchPeripheral::write_kick);
  }
  PeripheralStats& bus_stats() override { return counts; }
  void on_debug_write() override { ++debug_writes; }
  std::uint32_t read_doubled(sc_core::sc_time&) { return value.value * 2; }
  void write_kick(std::uint32_t v, sc_core::sc_time& delay) {
    kicks += v;
    delay += sc_core::sc_time(1, sc_core::SC_NS);
  }
};

struct Bench {
  static constexpr std::uint64_t base = 0x80000000u;
  FakePort port;
  sc_core::sc_signal<bool> irq{"irq"};
  RegisterBank bank{"bank", port, BankOptions{base, sc_core::SC_ZERO_TIME}};
  ScriptInitiator cpu{"cpu"};
  ScratchPeripheral scratch{"scratch"};
  ScriptInitiator cpu2{"cpu2"};  // scratch's
  // A second bank with an access delay (3 ns), its own fake pipeline and
  // initiator: posted_write_test.cpp.
  static constexpr std::uint64_t delayed_base = 0x90000000u;
  FakePort delayed_port;
  sc_core::sc_signal<bool> delayed_irq{"delayed_irq"};
  RegisterBank delayed_bank{"delayed_bank", delayed_port, BankOptions{delayed_base, sc_core::sc_time(3, sc_core::SC_NS)}};
  ScriptInitiator cpu3{"cpu3"};  // delayed_bank's
  std::vector<std::string> log;
  gfx::log::Capture capture{[this](const std::string& line) { log.push_back(line); }};  // module regs and the rest
  std::vector<AccessRecord> accesses;

  Bench() {
    cpu.socket.bind(bank.bus);
    cpu2.socket.bind(scratch.bus);
    cpu3.socket.bind(delayed_bank.bus);
    bank.irq(irq);
    delayed_bank.irq(delayed_irq);
    bank.set_access_observer([this](const AccessRecord& r) { accesses.push_back(r); });
  }

  // Runs script in the simulation until it returns.
  void run(std::function<void()> script, ScriptInitiator* on = nullptr) {
    ScriptInitiator& initiator = on ? *on : cpu;
    initiator.job = std::move(script);
    initiator.go.notify(sc_core::SC_ZERO_TIME);
    sc_core::sc_start();
  }

  // Soft reset through the bus, then forget what the port and log saw.
  void fresh() {
    gfx::log::apply("regs=warn");
    port.depth = 4;
    run([this] { write(GFX3D_REG_CONTROL, GFX3D_CONTROL_SOFT_RESET); });
    port.clear();
    log.clear();
    accesses.clear();
  }

  // Script helpers (call inside run()).
  tlm::tlm_response_status write_status(std::uint32_t offset, std::uint32_t v) {
    return cpu.access(tlm::TLM_WRITE_COMMAND, base + offset, reinterpret_cast<unsigned char*>(&v), 4);
  }
  void write(std::uint32_t offset, std::uint32_t v) {
    EXPECT_EQ(write_status(offset, v), tlm::TLM_OK_RESPONSE) << "write at offset " << offset;
  }
  std::uint32_t read(std::uint32_t offset) {
    std::uint32_t v = 0xDEADBEEF;
    EXPECT_EQ(cpu.access(tlm::TLM_READ_COMMAND, base + offset, reinterpret_cast<unsigned char*>(&v), 4),
              tlm::TLM_OK_RESPONSE)
        << "read at offset " << offset;
    return v;
  }
  void settle() { sc_core::wait(sc_core::SC_ZERO_TIME); }
};

inline Bench& bench() {
  static Bench* b = new Bench;  // lives until the process ends
  return *b;
}

}  // namespace gfx::register_bank::test
