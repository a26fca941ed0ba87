// SPDX-License-Identifier: Apache-2.0
// The vertex registers' posted write (RegisterBank::post_vertex_write, how
// the CPU writes every vertex) against the same writes through b_transport,
// on the bench's bank with a 3 ns access delay: the same registers, counts,
// pushes, refusals and their log lines, access-counter calls and, with an
// observer, records; each write lengthened by the access delay. Anything
// but VERTEX_X.._W, and everything while accesses are logged at debug, is
// left to b_transport.
#include <regex>
#include <string>
#include <tuple>
#include <vector>

#include "bank_bench.h"

namespace gfx::register_bank::test {
namespace {

using sc_core::SC_NS;
using sc_core::sc_time;

// A pushed vertex, an access record (its time from the script's start), as
// values to compare.
using Pushed = std::tuple<float, float, float, float, std::uint32_t>;
using Record = std::tuple<std::uint64_t, bool, std::uint32_t, std::string, std::uint32_t>;

// What a script of vertex writes left behind.
struct Outcome {
  std::vector<std::uint32_t> values;  // VERTEX_X.._W, COLOR, ERROR, IRQ_STATUS
  std::vector<std::uint64_t> writes;  // VERTEX_X.._W's counts during the script
  std::vector<std::uint64_t> stats;   // the BankStats the script changes, during it
  std::vector<Pushed> pushed;
  std::vector<std::string> log;  // times left out: the refusal's is checked apart
  std::vector<Record> records;
  int counter_calls = 0;
};

std::vector<std::uint64_t> counted(const BankStats& s) {
  return {s.reads, s.writes, s.bus_errors, s.vertices_pushed, s.vertices_refused, s.sequence_errors};
}

std::vector<std::uint64_t> minus(std::vector<std::uint64_t> after, const std::vector<std::uint64_t>& before) {
  for (std::size_t i = 0; i < after.size(); ++i) after[i] -= before[i];
  return after;
}

// A frame with vertices (one pushing x, y, z again), its end, then a vertex
// refused (the frame is drawing); the vertex registers posted or through
// b_transport, everything else through b_transport. A posted write waits
// its delay plus 10 ns, as the script initiator's b_transport does.
Outcome run_script(bool posted, bool observed) {
  Bench& b = bench();
  b.fresh();
  RegisterBank& bank = b.delayed_bank;
  ScriptInitiator& cpu = b.cpu3;
  const std::uint64_t base = Bench::delayed_base;
  Register* const vertex[4] = {&bank.vertex_x, &bank.vertex_y, &bank.vertex_z, &bank.vertex_w};
  Outcome out;
  sc_time start;
  std::string refused_at;  // the refused write's issue time, as the log writes it
  b.delayed_port.depth = 16;
  auto bus = [&](std::uint32_t offset, std::uint32_t v) {
    EXPECT_EQ(cpu.access(tlm::TLM_WRITE_COMMAND, base + offset, reinterpret_cast<unsigned char*>(&v), 4),
              tlm::TLM_OK_RESPONSE);
  };
  auto vertex_write = [&](std::uint32_t offset, float f) {
    if (!posted) return bus(offset, bits(f));
    sc_time delay = sc_core::SC_ZERO_TIME;
    EXPECT_TRUE(RegisterBank::post_vertex_write(&bank, base + offset, bits(f), delay));
    EXPECT_EQ(delay, sc_time(3, SC_NS)) << "the bank's access delay";
    sc_core::wait(delay + sc_time(10, SC_NS));
  };
  std::vector<std::uint64_t> writes_before, stats_before;
  b.run(
      [&] {
        bus(GFX3D_REG_CONTROL, GFX3D_CONTROL_SOFT_RESET);
        b.delayed_port.clear();
        b.log.clear();
        start = sc_core::sc_time_stamp();
        if (observed) {
          bank.set_access_observer([&](const AccessRecord& r) {
            out.records.emplace_back((r.time - start).value(), r.write, r.offset, r.name, r.value);
          });
        }
        bank.set_access_counter(3, [&] { ++out.counter_calls; });
        for (const Register* r : vertex) writes_before.push_back(r->writes());
        stats_before = counted(bank.stats());
        bus(GFX3D_REG_CONTROL, GFX3D_CONTROL_ENABLE);
        bus(GFX3D_REG_COLOR, GFX3D_RGB666(1, 2, 3));
        bus(GFX3D_REG_FRAME_START, 1);
        vertex_write(GFX3D_REG_VERTEX_X, 1.0f);
        vertex_write(GFX3D_REG_VERTEX_Y, 2.0f);
        vertex_write(GFX3D_REG_VERTEX_Z, -3.5f);
        vertex_write(GFX3D_REG_VERTEX_W, 1.0f);
        vertex_write(GFX3D_REG_VERTEX_W, 0.5f);  // x, y, z again
        vertex_write(GFX3D_REG_VERTEX_X, 7.0f);
        bus(GFX3D_REG_FRAME_END, 1);
        refused_at = ns(sc_core::sc_time_stamp());
        vertex_write(GFX3D_REG_VERTEX_W, 2.0f);  // the frame is drawing: refused
      },
      &cpu);
  for (Register* r : {&bank.vertex_x, &bank.vertex_y, &bank.vertex_z, &bank.vertex_w, &bank.color, &bank.error,
                      &bank.irq_status})
    out.values.push_back(r->value);
  for (int k = 0; k < 4; ++k) out.writes.push_back(vertex[k]->writes() - writes_before[k]);
  out.stats = minus(counted(bank.stats()), stats_before);
  for (const HostVertex& v : b.delayed_port.fifo) out.pushed.emplace_back(v.x, v.y, v.z, v.w, v.color);
  const std::regex time(R"([0-9]+\.[0-9]{3} ns)");
  for (const std::string& line : b.log) {
    EXPECT_NE(line.find(refused_at), std::string::npos) << "dated at the refused write's issue: " << line;
    out.log.push_back(std::regex_replace(line, time, "T"));
  }
  bank.set_access_observer(nullptr);
  bank.set_access_counter(0, nullptr);
  return out;
}

void expect_same(const Outcome& posted, const Outcome& bus) {
  EXPECT_EQ(posted.values, bus.values);
  EXPECT_EQ(posted.writes, bus.writes);
  EXPECT_EQ(posted.stats, bus.stats);
  EXPECT_EQ(posted.pushed, bus.pushed);
  EXPECT_EQ(posted.log, bus.log);
  EXPECT_EQ(posted.records, bus.records);
  EXPECT_EQ(posted.counter_calls, bus.counter_calls);
}

TEST(PostedVertexWrite, HasTheEffectsOfTheBusWrite) {
  const Outcome bus = run_script(false, false);
  // What the script does, so that the comparison compares something.
  EXPECT_EQ(bus.writes, (std::vector<std::uint64_t>{2, 1, 1, 3}));
  EXPECT_EQ(bus.stats, (std::vector<std::uint64_t>{0, 11, 0, 2, 1, 1})) << "reads, writes, bus errors, pushed, refused, sequence errors";
  ASSERT_EQ(bus.pushed.size(), 2u);
  EXPECT_EQ(bus.pushed[1], (Pushed{1.0f, 2.0f, -3.5f, 0.5f, GFX3D_RGB666(1, 2, 3)}));
  ASSERT_EQ(bus.log.size(), 1u);
  EXPECT_NE(bus.log[0].find("VERTEX_W write of 0x40000000"), std::string::npos) << bus.log[0];
  EXPECT_EQ(bus.values[5], GFX3D_ERR_SEQUENCE);
  EXPECT_EQ(bus.counter_calls, 3) << "11 accesses, every third";
  expect_same(run_script(true, false), bus);
}

TEST(PostedVertexWrite, WithAnObserverRecordsWhatTheBusWriteRecords) {
  const Outcome bus = run_script(false, true);
  ASSERT_EQ(bus.records.size(), 11u);
  EXPECT_EQ(bus.records[3], (Record{39000, true, GFX3D_REG_VERTEX_X, "VERTEX_X", bits(1.0f)}))
      << "in ps: 13 ns (the bank's 3, the initiator's 10) after each of the three writes before it";
  expect_same(run_script(true, true), bus);
}

TEST(PostedVertexWrite, LeavesAnythingElseToTheBus) {
  Bench& b = bench();
  b.fresh();
  RegisterBank& bank = b.delayed_bank;
  const std::uint64_t base = Bench::delayed_base;
  const BankStats before = bank.stats();
  const std::uint32_t x = bank.vertex_x.value;
  sc_time delay(1, SC_NS);
  for (std::uint64_t addr : {base + GFX3D_REG_VERTEX_X - 4, base + GFX3D_REG_VERTEX_W + 4,
                             base + GFX3D_REG_VERTEX_X + 2, base + GFX3D_REG_VERTEX_W + 1, base + GFX3D_REG_CONTROL,
                             base - 4, std::uint64_t{GFX3D_REG_VERTEX_X}})
    EXPECT_FALSE(RegisterBank::post_vertex_write(&bank, addr, 5, delay)) << std::hex << addr;
  gfx::log::apply("regs=debug");
  EXPECT_FALSE(RegisterBank::post_vertex_write(&bank, base + GFX3D_REG_VERTEX_X, 5, delay))
      << "logged at debug: b_transport writes the line";
  gfx::log::apply("regs=warn");
  EXPECT_EQ(delay, sc_time(1, SC_NS));
  EXPECT_EQ(bank.vertex_x.value, x);
  EXPECT_EQ(bank.stats().writes, before.writes);
}

// A push refused in the posted write's path is reported at the initiator's
// time of the access (the kernel's time plus the delay it was issued with),
// as b_transport reports it.
TEST(PostedVertexWrite, ARefusedPushIsDatedAtTheAccesssIssue) {
  Bench& b = bench();
  b.fresh();
  RegisterBank& bank = b.delayed_bank;
  b.run(
      [&] {
        std::uint32_t reset = GFX3D_CONTROL_SOFT_RESET;
        b.cpu3.access(tlm::TLM_WRITE_COMMAND, Bench::delayed_base + GFX3D_REG_CONTROL,
                      reinterpret_cast<unsigned char*>(&reset), 4);
        b.log.clear();
        const sc_time issued = sc_core::sc_time_stamp() + sc_time(2, SC_NS);
        sc_time delay(2, SC_NS);
        EXPECT_TRUE(RegisterBank::post_vertex_write(&bank, Bench::delayed_base + GFX3D_REG_VERTEX_W, bits(1.0f), delay));
        EXPECT_EQ(delay, sc_time(5, SC_NS));
        ASSERT_EQ(b.log.size(), 1u);
        EXPECT_NE(b.log[0].find(ns(issued) + ": VERTEX_W write of 0x3f800000"), std::string::npos) << b.log[0];
        EXPECT_NE(b.log[0].find("CONTROL.ENABLE = 0"), std::string::npos) << b.log[0];
      },
      &b.cpu3);
  EXPECT_EQ(bank.error.value, GFX3D_ERR_SEQUENCE);
}

}  // namespace
}  // namespace gfx::register_bank::test
