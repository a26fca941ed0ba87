// SPDX-License-Identifier: Apache-2.0
// The Peripheral base on its own, as a model other than the register bank
// uses it (bank_bench.h's ScratchPeripheral): registers that add themselves
// in declaration order, member-function callbacks, decoding and error
// responses, the default reports, the access delay, debug access.
#include "bank_bench.h"
#include "gfx/log/log.h"

namespace gfx::register_bank::test {
namespace {

using sc_core::SC_NS;
using sc_core::sc_time;

TEST(Peripheral, RegistersAddThemselvesInDeclarationOrder) {
  ScratchPeripheral& p = bench().scratch;
  ASSERT_EQ(p.registers().size(), 3u);
  EXPECT_EQ(p.registers()[0], &p.value);
  EXPECT_EQ(p.registers()[1], &p.doubled);
  EXPECT_EQ(p.registers()[2], &p.kick);
  EXPECT_EQ(p.find(0x4), &p.doubled);
  EXPECT_EQ(p.find(0xC), nullptr);
  EXPECT_EQ(p.find(0x2), nullptr);
  EXPECT_EQ(p.base(), ScratchPeripheral::base_address);
  EXPECT_EQ(p.span(), 0x100u);
}

TEST(Peripheral, MemberCallbacksErrorResponsesAndTheDefaultReports) {
  Bench& b = bench();
  ScratchPeripheral& p = b.scratch;
  ScriptInitiator& cpu = b.cpu2;
  const std::uint64_t at = ScratchPeripheral::base_address;
  b.log.clear();
  p.counts = PeripheralStats{};
  p.kicks = 0;
  auto rd = [&](std::uint32_t offset, std::uint32_t& v) {
    return cpu.access(tlm::TLM_READ_COMMAND, at + offset, reinterpret_cast<unsigned char*>(&v), 4);
  };
  auto wr = [&](std::uint32_t offset, std::uint32_t v) {
    return cpu.access(tlm::TLM_WRITE_COMMAND, at + offset, reinterpret_cast<unsigned char*>(&v), 4);
  };
  b.run(
      [&] {
        std::uint32_t v = 0;
        EXPECT_EQ(wr(0x0, 0x1234), tlm::TLM_OK_RESPONSE);
        EXPECT_EQ(p.value.value, 0x34u) << "the write mask";
        EXPECT_EQ(rd(0x4, v), tlm::TLM_OK_RESPONSE);
        EXPECT_EQ(v, 0x68u) << "DOUBLED's member-function read callback";
        const sc_time t0 = sc_core::sc_time_stamp();
        EXPECT_EQ(wr(0x8, 3), tlm::TLM_OK_RESPONSE);
        EXPECT_EQ(p.kicks, 3u) << "KICK's member-function write callback";
        // The initiator waits the delay (5 ns the peripheral's, 1 ns KICK's) plus its own 10 ns.
        EXPECT_EQ(sc_core::sc_time_stamp() - t0, sc_time(16, SC_NS));
        EXPECT_EQ(rd(0xC, v), tlm::TLM_ADDRESS_ERROR_RESPONSE);
        EXPECT_EQ(cpu.access(tlm::TLM_READ_COMMAND, at + 0x100, reinterpret_cast<unsigned char*>(&v), 4),
                  tlm::TLM_ADDRESS_ERROR_RESPONSE);
        EXPECT_EQ(cpu.access(tlm::TLM_READ_COMMAND, at, reinterpret_cast<unsigned char*>(&v), 2),
                  tlm::TLM_BURST_ERROR_RESPONSE);
        EXPECT_EQ(wr(0x4, 1), tlm::TLM_OK_RESPONSE) << "a read-only register is answered OK";
        v = 0xDEADBEEF;
        EXPECT_EQ(rd(0x8, v), tlm::TLM_OK_RESPONSE);
        EXPECT_EQ(v, 0u) << "a write-only register reads 0";
      },
      &cpu);
  ASSERT_EQ(b.log.size(), 5u);
  EXPECT_EQ(b.log[0], "bus error: read at 0x4000000c: no register at offset 0x00c (TLM_ADDRESS_ERROR_RESPONSE)");
  EXPECT_NE(b.log[1].find("outside the register bank [0x40000000, 0x40000100)"), std::string::npos) << b.log[1];
  EXPECT_NE(b.log[2].find("length 2"), std::string::npos) << b.log[2];
  EXPECT_NE(b.log[3].find("scratch: "), std::string::npos) << b.log[3];
  EXPECT_NE(b.log[3].find("DOUBLED write of 0x00000001 at 0x40000004: read-only register: ignored"), std::string::npos)
      << b.log[3];
  EXPECT_NE(b.log[4].find("KICK read at 0x40000008: write-only register: reads 0"), std::string::npos) << b.log[4];
  EXPECT_EQ(p.counts.reads, 2u);
  EXPECT_EQ(p.counts.writes, 3u);
  EXPECT_EQ(p.counts.bus_errors, 3u);
  EXPECT_EQ(p.counts.ro_writes, 1u);
  EXPECT_EQ(p.counts.wo_reads, 1u);
  EXPECT_EQ(p.doubled.reads(), 1u);
  EXPECT_EQ(p.kick.writes(), 1u);
  EXPECT_EQ(p.value.value, 0x34u) << "nothing else stored";
  // At debug, one line per access that reached a register (the base's format).
  b.log.clear();
  gfx::log::apply("regs=debug");
  b.run([&] { EXPECT_EQ(wr(0x0, 0x5A), tlm::TLM_OK_RESPONSE); }, &cpu);
  gfx::log::apply("regs=warn");
  ASSERT_EQ(b.log.size(), 1u);
  EXPECT_NE(b.log[0].find(" ns W VALUE "), std::string::npos) << b.log[0];
  EXPECT_NE(b.log[0].find("0x0000005a"), std::string::npos) << b.log[0];
}

TEST(Peripheral, DebugAccessRunsNoCallbackAndTellsTheModel) {
  Bench& b = bench();
  ScratchPeripheral& p = b.scratch;
  const std::uint64_t at = ScratchPeripheral::base_address;
  p.debug_writes = 0;
  p.counts = PeripheralStats{};
  p.kicks = 0;
  b.run(
      [&] {
        std::uint32_t words[3] = {0xAB, 0, 0};
        EXPECT_EQ(b.cpu2.debug(tlm::TLM_WRITE_COMMAND, at, reinterpret_cast<unsigned char*>(words), 12), 4u)
            << "stops at the read-only DOUBLED";
        EXPECT_EQ(p.value.value, 0xABu);
        EXPECT_EQ(b.cpu2.debug(tlm::TLM_READ_COMMAND, at, reinterpret_cast<unsigned char*>(words), 12), 12u);
        EXPECT_EQ(words[1], 0x156u) << "DOUBLED's read has no side effects: a debug read calls it";
        EXPECT_EQ(words[2], 0u);
      },
      &b.cpu2);
  EXPECT_EQ(p.debug_writes, 1u);
  EXPECT_EQ(p.counts.debug_accesses, 2u);
  EXPECT_EQ(p.counts.reads + p.counts.writes, 0u);
  EXPECT_EQ(p.kicks, 0u);
}

}  // namespace
}  // namespace gfx::register_bank::test
