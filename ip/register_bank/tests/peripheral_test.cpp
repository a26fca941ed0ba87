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

// A posted write has a bus write's effects without the payload: the value
// through the write mask, the peripheral's delay and the register's, the
// count, the callback, the observer's record; nothing for a read-only or
// missing register or outside the span, nor while accesses are logged at
// debug (b_transport writes those lines).
TEST(Peripheral, APostedWriteIsABusWriteWithoutThePayload) {
  Bench& b = bench();
  ScratchPeripheral& p = b.scratch;
  const std::uint64_t at = ScratchPeripheral::base_address;
  p.counts = PeripheralStats{};
  p.kicks = 0;
  std::vector<AccessRecord> seen;
  p.set_access_observer([&](const AccessRecord& r) { seen.push_back(r); });
  const sc_time now = sc_core::sc_time_stamp();
  sc_time delay(7, SC_NS);
  EXPECT_TRUE(p.post_write(at + 0x0, 0x1234, delay));
  EXPECT_EQ(p.value.value, 0x34u) << "the write mask";
  EXPECT_EQ(delay, sc_time(12, SC_NS)) << "the peripheral's 5 ns";
  delay = sc_time(2, SC_NS);
  EXPECT_TRUE(p.post_write(at + 0x8, 4, delay));
  EXPECT_EQ(p.kicks, 4u) << "KICK's write callback";
  EXPECT_EQ(delay, sc_time(8, SC_NS)) << "5 ns the peripheral's, 1 ns KICK's";
  sc_time untouched(3, SC_NS);
  EXPECT_FALSE(p.post_write(at + 0x4, 1, untouched)) << "read-only";
  EXPECT_FALSE(p.post_write(at + 0xC, 1, untouched)) << "no register";
  EXPECT_FALSE(p.post_write(at + 0x100, 1, untouched)) << "outside";
  EXPECT_FALSE(p.post_write(at - 4, 1, untouched)) << "below";
  gfx::log::apply("regs=debug");
  EXPECT_FALSE(p.post_write(at + 0x0, 0x99, untouched)) << "logged at debug";
  gfx::log::apply("regs=warn");
  EXPECT_EQ(untouched, sc_time(3, SC_NS));
  EXPECT_EQ(p.value.value, 0x34u);
  EXPECT_EQ(p.counts.writes, 2u);
  EXPECT_EQ(p.counts.reads + p.counts.bus_errors + p.counts.ro_writes, 0u);
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0].time, now + sc_time(7, SC_NS)) << "issued at the initiator's local time";
  EXPECT_TRUE(seen[0].write);
  EXPECT_EQ(seen[0].offset, 0x0u);
  EXPECT_STREQ(seen[0].name, "VALUE");
  EXPECT_EQ(seen[0].value, 0x1234u) << "the value written, as b_transport records it";
  EXPECT_EQ(seen[1].time, now + sc_time(2, SC_NS));
  EXPECT_EQ(seen[1].offset, 0x8u);
  EXPECT_STREQ(seen[1].name, "KICK");
  EXPECT_EQ(seen[1].value, 4u);
  p.set_access_observer(nullptr);
}

// The access counter is called after every n-th access that reached a
// register, posted or through b_transport; errors and debug accesses do not
// count.
TEST(Peripheral, TheAccessCounterCountsWhatReachedARegister) {
  Bench& b = bench();
  ScratchPeripheral& p = b.scratch;
  ScriptInitiator& cpu = b.cpu2;
  const std::uint64_t at = ScratchPeripheral::base_address;
  int calls = 0;
  p.set_access_counter(3, [&] { ++calls; });
  sc_time delay = sc_core::SC_ZERO_TIME;
  EXPECT_TRUE(p.post_write(at + 0x0, 1, delay));
  EXPECT_TRUE(p.post_write(at + 0x0, 2, delay));
  EXPECT_EQ(calls, 0);
  EXPECT_FALSE(p.post_write(at + 0xC, 1, delay)) << "no register: not counted";
  b.run(
      [&] {
        std::uint32_t v = 0;
        EXPECT_EQ(cpu.access(tlm::TLM_READ_COMMAND, at + 0xC, reinterpret_cast<unsigned char*>(&v), 4),
                  tlm::TLM_ADDRESS_ERROR_RESPONSE);
        EXPECT_EQ(cpu.debug(tlm::TLM_READ_COMMAND, at, reinterpret_cast<unsigned char*>(&v), 4), 4u);
        EXPECT_EQ(calls, 0) << "an error and a debug access do not count";
        EXPECT_EQ(cpu.access(tlm::TLM_READ_COMMAND, at + 0x4, reinterpret_cast<unsigned char*>(&v), 4),
                  tlm::TLM_OK_RESPONSE);
        EXPECT_EQ(calls, 1) << "the third access";
      },
      &cpu);
  for (int k = 0; k < 5; ++k) EXPECT_TRUE(p.post_write(at + 0x0, 3, delay));
  EXPECT_EQ(calls, 2) << "the sixth";
  p.set_access_counter(3, nullptr);
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(p.post_write(at + 0x0, 3, delay));
  EXPECT_EQ(calls, 2) << "none set";
}

}  // namespace
}  // namespace gfx::register_bank::test
