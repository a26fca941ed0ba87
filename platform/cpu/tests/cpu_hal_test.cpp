// SPDX-License-Identifier: Apache-2.0
// The CPU model with the C HAL: a C firmware program's Xil_Out32 / Xil_In32
// calls arrive as TLM transactions at a recording target, with the right
// addresses, values and time per access; loosely-timed and strict CPUs give
// the same sequence (running side by side, which also checks that two CPUs
// keep their own HAL binding); wait-for-interrupt blocks until the line
// rises and returns at once when it is high; posted writes are the bus
// writes at the same times; bus errors are counted.
// One elaboration for the whole executable (see sc_gtest_main.cpp).
#include <cstring>
#include <vector>

#include <gtest/gtest.h>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include "gfx/cpu/cpu.h"
#include "hal_test_firmware.h"
#include "gfx3d_scene.h"
#include "xil_io.h"

namespace gfx::cpu::test {
namespace {

using sc_core::sc_time;
using sc_core::SC_NS;
using sc_core::SC_US;

constexpr std::uint64_t kBase = 0x80000000u;

struct Access {
  bool write;
  std::uint64_t addr;
  std::uint32_t value;
  sc_time stamp;      // sc_time_stamp() when the transaction arrived
  sc_time effective;  // stamp + the annotated delay: when it happens
};

// Records every transaction; reads return a value derived from the address;
// annotates a fixed delay of its own; answers one address with an error.
struct RecordingTarget : sc_core::sc_module {
  tlm_utils::simple_target_socket<RecordingTarget> socket{"socket"};
  std::vector<Access> log;
  sc_time annotate{7, SC_NS};
  std::uint64_t error_addr = ~std::uint64_t{0};

  explicit RecordingTarget(const sc_core::sc_module_name& n) : sc_module(n) {
    socket.register_b_transport(this, &RecordingTarget::b_transport);
  }
  static std::uint32_t read_value(std::uint64_t addr) {
    return static_cast<std::uint32_t>(addr * 3 + 1) ^ 0x00A50000u;
  }
  void b_transport(tlm::tlm_generic_payload& tx, sc_time& delay) {
    Access a{tx.is_write(), tx.get_address(), 0, sc_core::sc_time_stamp(),
             sc_core::sc_time_stamp() + delay};
    EXPECT_EQ(tx.get_data_length(), 4u);
    if (a.addr == error_addr) {
      tx.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    } else {
      if (a.write) {
        std::memcpy(&a.value, tx.get_data_ptr(), 4);
      } else {
        a.value = read_value(a.addr);
        std::memcpy(tx.get_data_ptr(), &a.value, 4);
      }
      tx.set_response_status(tlm::TLM_OK_RESPONSE);
    }
    delay += annotate;
    log.push_back(a);
  }
};

// Drives both CPUs' interrupt lines: set(level, after) changes them `after`
// from now.
struct IrqDriver : sc_core::sc_module {
  sc_core::sc_signal<bool> line_lt{"irq_lt"};
  sc_core::sc_signal<bool> line_strict{"irq_strict"};
  sc_core::sc_event go;
  sc_time after = sc_core::SC_ZERO_TIME;
  bool level = false;

  SC_HAS_PROCESS(IrqDriver);
  explicit IrqDriver(const sc_core::sc_module_name& n) : sc_module(n) { SC_THREAD(run); }
  void run() {
    for (;;) {
      wait(go);
      wait(after);
      line_lt.write(level);
      line_strict.write(level);
    }
  }
  void set(bool l, sc_time a) {
    level = l;
    after = a;
    go.notify(sc_core::SC_ZERO_TIME);
  }
};

CpuOptions lt_options() {
  CpuOptions o;
  o.clock_mhz = 100.0;
  o.bus_cycles_per_access = 4;  // 40 ns
  o.timing = Timing::loosely_timed;
  o.quantum = sc_time(200, SC_NS);
  return o;
}
CpuOptions strict_options() {
  CpuOptions o = lt_options();
  o.timing = Timing::strict;
  return o;
}

struct Bench {
  Cpu lt{"cpu_lt", lt_options()};
  Cpu strict{"cpu_strict", strict_options()};
  RecordingTarget target_lt{"target_lt"};
  RecordingTarget target_strict{"target_strict"};
  IrqDriver irq{"irq"};

  Bench() {
    lt.bus.bind(target_lt.socket);
    strict.bus.bind(target_strict.socket);
    lt.irq(irq.line_lt);
    strict.irq(irq.line_strict);
  }
  void fresh() {
    irq.set(false, sc_core::SC_ZERO_TIME);
    sc_core::sc_start(sc_time(1, SC_US));
    target_lt.log.clear();
    target_strict.log.clear();
    target_lt.error_addr = target_strict.error_addr = ~std::uint64_t{0};
  }
  // Runs the simulation until every given CPU's firmware has returned.
  void run_until_done(std::initializer_list<Cpu*> cpus) {
    for (int step = 0; step < 10000; ++step) {
      bool all = true;
      for (Cpu* c : cpus) all = all && c->exit_code().has_value();
      if (all) return;
      sc_core::sc_start(sc_time(1, SC_US));
    }
    ADD_FAILURE() << "firmware did not finish";
  }
};

Bench& bench() {
  static Bench* b = [] {
    auto* made = new Bench;
    sc_core::sc_start(sc_core::SC_ZERO_TIME);  // end of elaboration
    return made;
  }();
  return *b;
}

// The program's accesses, without times.
std::vector<Access> expected_program_accesses() {
  std::vector<Access> e;
  for (std::uint32_t i = 0; i < 8; ++i) e.push_back({true, kBase + 4 * i, 0x100 + i, {}, {}});
  const std::uint32_t v = RecordingTarget::read_value(kBase + 0x40);
  e.push_back({false, kBase + 0x40, v, {}, {}});
  e.push_back({true, kBase + 0x44, v + 1, {}, {}});
  e.push_back({true, kBase + 0x48, 0xD0E, {}, {}});
  return e;
}

void expect_same_accesses(const std::vector<Access>& got, const std::vector<Access>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].write, want[i].write) << "access " << i;
    EXPECT_EQ(got[i].addr, want[i].addr) << "access " << i;
    EXPECT_EQ(got[i].value, want[i].value) << "access " << i;
  }
}

TEST(CpuHal, FirmwareAccessesArriveAsTransactionsWithTheConfiguredTimePerAccess) {
  Bench& b = bench();
  b.fresh();
  const sc_time irq_at = sc_core::sc_time_stamp() + sc_time(5, SC_US);
  b.irq.set(true, sc_time(5, SC_US));
  b.strict.load_firmware([] { return hal_test_program(kBase); });
  b.run_until_done({&b.strict});

  EXPECT_EQ(b.strict.access_time(), sc_time(40, SC_NS));
  const std::vector<Access>& log = b.target_strict.log;
  expect_same_accesses(log, expected_program_accesses());
  ASSERT_EQ(log.size(), 11u);
  // Each access takes 40 ns of CPU time plus the target's 7 ns.
  const sc_time start = log[0].effective - sc_time(40, SC_NS);
  for (std::size_t i = 0; i < 10; ++i) {
    EXPECT_EQ(log[i].effective, start + sc_time(40, SC_NS) + static_cast<double>(i) * sc_time(47, SC_NS))
        << "access " << i;
  }
  // The access after the wait for interrupt: one access time after the line rose.
  EXPECT_EQ(log[10].effective, irq_at + sc_time(40, SC_NS));
  EXPECT_EQ(b.strict.exit_code(), static_cast<int>(RecordingTarget::read_value(kBase + 0x40) & 0x7FFF));
  EXPECT_EQ(b.strict.stats().reads, 1u);
  EXPECT_EQ(b.strict.stats().writes >= 10, true);
  EXPECT_EQ(b.target_lt.log.size(), 0u);  // nothing leaked to the other CPU's bus
}

TEST(CpuHal, LooselyTimedAndStrictGiveTheSameSequenceAtTheSameTimes) {
  Bench& b = bench();
  b.fresh();
  const std::uint64_t syncs_before = b.lt.stats().syncs;
  b.irq.set(true, sc_time(3, SC_US));
  // Both CPUs run their firmware at the same time: each must keep its own
  // HAL binding across the other's waits.
  b.lt.load_firmware([] { return hal_test_program(kBase); });
  b.strict.load_firmware([] { return hal_test_program(kBase); });
  b.run_until_done({&b.lt, &b.strict});

  const std::vector<Access>& lt = b.target_lt.log;
  const std::vector<Access>& st = b.target_strict.log;
  expect_same_accesses(lt, expected_program_accesses());
  expect_same_accesses(st, expected_program_accesses());
  ASSERT_EQ(lt.size(), st.size());
  for (std::size_t i = 0; i < lt.size(); ++i) {
    EXPECT_EQ(lt[i].effective, st[i].effective) << "access " << i;
  }
  // Strict: SystemC time is always the access's own (only the 40 ns of the
  // access itself is annotated). Loosely timed: the CPU ran ahead of SystemC
  // time, by at most a quantum plus one access.
  bool ran_ahead = false;
  for (std::size_t i = 0; i < lt.size(); ++i) {
    EXPECT_EQ(st[i].effective - st[i].stamp, sc_time(40, SC_NS)) << "access " << i;
    ran_ahead = ran_ahead || lt[i].effective - lt[i].stamp > sc_time(40, SC_NS);
    EXPECT_LE(lt[i].effective - lt[i].stamp, b.lt.options().quantum + sc_time(47, SC_NS));
  }
  EXPECT_TRUE(ran_ahead);
  const std::uint64_t syncs = b.lt.stats().syncs - syncs_before;
  EXPECT_GT(syncs, 0u);
  EXPECT_LT(syncs, lt.size());  // fewer synchronisations than accesses
  EXPECT_EQ(b.lt.exit_code(), b.strict.exit_code());
}

TEST(CpuHal, WaitForInterruptReturnsAtOnceWhenTheLineIsHigh) {
  Bench& b = bench();
  b.fresh();
  b.irq.set(true, sc_core::SC_ZERO_TIME);
  sc_core::sc_start(sc_time(1, SC_US));
  for (Cpu* cpu : {&b.lt, &b.strict}) {
    const std::uint64_t waits_before = cpu->stats().irq_waits;
    const sc_time started = sc_core::sc_time_stamp();
    cpu->load_firmware([] { return hal_test_wait_twice(kBase); });
    b.run_until_done({cpu});
    RecordingTarget& t = cpu == &b.lt ? b.target_lt : b.target_strict;
    ASSERT_EQ(t.log.size(), 1u);
    // No time passed in the two waits: the write is the first thing that costs.
    EXPECT_EQ(t.log[0].effective, started + sc_time(40, SC_NS));
    EXPECT_EQ(cpu->stats().irq_waits, waits_before + 2);
    EXPECT_EQ(cpu->exit_code(), 7);
  }
}

// The instruction-set simulator's time: compute() delays the next access by
// that much at both timings (the quantum keeper's offset at lt, a wait before
// the access when strict), and the scene image reaches gfx3d_scene().
TEST(CpuHal, ComputeTimeDelaysTheNextAccessAtBothTimings) {
  Bench& b = bench();
  b.fresh();
  for (auto [cpu, target] : {std::pair{&b.lt, &b.target_lt}, std::pair{&b.strict, &b.target_strict}}) {
    Cpu* c = cpu;
    static const gfx3d_scene_image image{};
    c->set_scene(&image);
    c->load_firmware([c] {
      c->write32(kBase, 1);
      c->compute(sc_time(100, SC_NS));
      c->write32(kBase + 4, 2);
      return gfx3d_scene() == &image ? 0 : 1;
    });
    b.run_until_done({c});
    EXPECT_EQ(c->exit_code(), 0) << c->name() << ": gfx3d_scene() did not return the CPU's scene image";
    c->set_scene(nullptr);
    ASSERT_EQ(target->log.size(), 2u) << c->name();
    // 40 ns access + 7 ns annotated by the target + 100 ns computing.
    EXPECT_EQ(target->log[1].effective - target->log[0].effective, sc_time(147, SC_NS)) << c->name();
    EXPECT_EQ(c->last_access().addr, kBase + 4);
    EXPECT_TRUE(c->last_access().write);
  }
}

// A posted-write target (Cpu::PostedWrite): takes writes to the first four
// words at kBase, records them as RecordingTarget does and annotates its
// 7 ns; refuses the rest (they go through b_transport).
struct PostedTarget {
  std::vector<Access> log;
  static bool post(void* target, std::uint64_t addr, std::uint32_t value, sc_time& delay) {
    PostedTarget& t = *static_cast<PostedTarget*>(target);
    if (addr < kBase || addr >= kBase + 16) return false;
    t.log.push_back({true, addr, value, sc_core::sc_time_stamp(), sc_core::sc_time_stamp() + delay});
    delay += sc_time(7, SC_NS);
    return true;
  }
};

// What a CPU's run of the test program did: every access in order of its
// effective time, the counts, the bus wait, the last access.
struct ProgramRun {
  std::vector<Access> accesses;
  std::uint64_t reads = 0, writes = 0;
  sc_time bus_wait;
  LastAccess last;
};

ProgramRun run_program(Bench& b, Cpu& cpu, RecordingTarget& bus, PostedTarget* posted) {
  b.fresh();
  const CpuStats before = cpu.stats();
  cpu.set_posted_write(posted ? &PostedTarget::post : nullptr, posted);
  b.irq.set(true, sc_time(3, SC_US));
  cpu.load_firmware([] { return hal_test_program(kBase); });
  b.run_until_done({&cpu});
  cpu.set_posted_write(nullptr, nullptr);
  ProgramRun r;
  r.accesses = bus.log;
  if (posted) r.accesses.insert(r.accesses.begin(), posted->log.begin(), posted->log.end());
  r.reads = cpu.stats().reads - before.reads;
  r.writes = cpu.stats().writes - before.writes;
  r.bus_wait = cpu.stats().bus_wait_time - before.bus_wait_time;
  r.last = cpu.last_access();
  return r;
}

// Posted writes are the same accesses at the same times as through
// b_transport, at both timings: the first four words posted (in zero
// simulated time, no sync, no wait of their own), the rest refused by the
// posted target and transported; the same counts, bus wait, last access.
TEST(CpuHal, PostedWritesAreTheBusWritesAtTheSameTimes) {
  Bench& b = bench();
  for (auto [cpu, bus] : {std::pair{&b.lt, &b.target_lt}, std::pair{&b.strict, &b.target_strict}}) {
    const ProgramRun transported = run_program(b, *cpu, *bus, nullptr);
    PostedTarget posted;
    const ProgramRun run = run_program(b, *cpu, *bus, &posted);
    EXPECT_EQ(posted.log.size(), 4u) << cpu->name();
    EXPECT_EQ(bus->log.size(), 7u) << cpu->name() << ": the others transported";
    expect_same_accesses(run.accesses, expected_program_accesses());
    ASSERT_EQ(run.accesses.size(), transported.accesses.size()) << cpu->name();
    const sc_time shift = run.accesses[0].effective - transported.accesses[0].effective;  // fresh() ran on
    for (std::size_t i = 0; i < run.accesses.size(); ++i)
      EXPECT_EQ(run.accesses[i].effective - shift, transported.accesses[i].effective) << cpu->name() << " access " << i;
    EXPECT_EQ(run.reads, transported.reads) << cpu->name();
    EXPECT_EQ(run.writes, transported.writes) << cpu->name();
    EXPECT_EQ(run.bus_wait, transported.bus_wait) << cpu->name();
    EXPECT_EQ(run.bus_wait, 11.0 * sc_time(7, SC_NS)) << cpu->name() << ": the targets' 7 ns at every access";
    EXPECT_TRUE(run.last.valid && run.last.write) << cpu->name();
    EXPECT_EQ(run.last.addr, transported.last.addr) << cpu->name();
    EXPECT_EQ(run.last.value, transported.last.value) << cpu->name();
    EXPECT_EQ(run.last.time - shift, transported.last.time) << cpu->name();
  }
}

TEST(CpuHal, ABusErrorIsCountedAndTheReadReturnsZero) {
  Bench& b = bench();
  b.fresh();
  b.target_lt.error_addr = kBase + 0x40;
  const std::uint64_t errors_before = b.lt.stats().bus_errors;
  b.irq.set(true, sc_time(2, SC_US));
  b.lt.load_firmware([] { return hal_test_program(kBase); });
  b.run_until_done({&b.lt});
  EXPECT_EQ(b.lt.stats().bus_errors, errors_before + 1);
  ASSERT_EQ(b.target_lt.log.size(), 11u);
  EXPECT_EQ(b.target_lt.log[9].addr, kBase + 0x44);
  EXPECT_EQ(b.target_lt.log[9].value, 1u);  // 0 + 1
  EXPECT_EQ(b.lt.exit_code(), 0);
}

TEST(CpuHal, TheHalWithNoCpuBoundStopsWithAMessage) {
  EXPECT_EQ(gfx_hal_vp_bound(), nullptr);  // nothing stays bound between firmware runs
  EXPECT_DEATH(Xil_In32(kBase), "no CPU model bound");
}

}  // namespace
}  // namespace gfx::cpu::test
