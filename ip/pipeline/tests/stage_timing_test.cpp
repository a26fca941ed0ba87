// SPDX-License-Identifier: Apache-2.0
// StageTiming, the interface behind which the fidelity levels differ:
//   lt  start = max(arrival, free) on the stamps, nothing waits; busy and
//       stall_in counted in cycles; FIFO occupancy derived from the stamps;
//   at  begin() waits until the stamp, end() waits the busy time;
// and make_stage_timing picks the level asked for.
#include <vector>

#include <gtest/gtest.h>

#include "gfx/pipeline/lt_link.h"
#include "gfx/pipeline/stamp_chain.h"
#include "gfx/pipeline/stage_timing.h"
#include "gfx/pipeline/testing/stage_bench.h"

namespace gfx::pipeline {
namespace {

using testing::ns;

StageParams params_10ns(unsigned latency, unsigned ii) {
  return testing::stage_params("unit", ns(10), latency, ii, 7);
}

TEST(StageTimingFactory, ReturnsTheLevelAskedFor) {
  const auto lt = make_stage_timing(TimingLevel::lt, params_10ns(3, 2));
  const auto at = make_stage_timing(TimingLevel::at, params_10ns(3, 2));
  EXPECT_EQ(lt->level(), TimingLevel::lt);
  EXPECT_EQ(at->level(), TimingLevel::at);
  EXPECT_EQ(lt->batch_tokens(), 7u);  // lt_batch_tokens
  EXPECT_EQ(at->batch_tokens(), 1u);  // one item per FIFO transfer
  EXPECT_EQ(lt->params().latency_cycles, 3u);
  EXPECT_EQ(at->params().ii_cycles, 2u);
}

TEST(StageTimingCycles, ConvertsWithTheStagePeriod) {
  const auto t = make_stage_timing(TimingLevel::lt, params_10ns(1, 1));
  EXPECT_EQ(t->cycles(26), ns(260));
  EXPECT_EQ(t->to_cycles(ns(260)), 26u);
  EXPECT_EQ(t->to_cycles(ns(0)), 0u);
  EXPECT_EQ(t->to_cycles(ns(14)), 1u);  // rounded to the nearest cycle
  EXPECT_EQ(t->to_cycles(ns(16)), 2u);
}

// The lt recurrence on a known arrival pattern (period 10 ns, ii 2 cycles):
//   arrival  0   0   0   0   70  75  200
//   start    0   20  40  60  80  100 200   = max(arrival, previous start + 20)
//   queued   1   1   2   3   1   2   1     = earlier items not started by the
//                                            arrival, plus this one
// stall_in = the idle gap before item 6: 200 - 120 = 80 ns = 8 cycles;
// busy = 7 items * 2 cycles.
TEST(LooselyTimed, StartIsMaxOfArrivalAndFreeAndCountersFollowTheStamps) {
  const auto t = make_stage_timing(TimingLevel::lt, params_10ns(3, 2));
  const std::vector<double> arrivals = {0, 0, 0, 0, 70, 75, 200};
  const std::vector<double> starts = {0, 20, 40, 60, 80, 100, 200};
  for (std::size_t i = 0; i < arrivals.size(); ++i) {
    const auto start = t->begin(ns(arrivals[i]), 99);  // `queued` is ignored at lt
    EXPECT_EQ(start, ns(starts[i])) << "item " << i;
    t->end(start + t->cycles(2));
    EXPECT_EQ(t->local_time(), ns(starts[i] + 20));
  }
  EXPECT_EQ(t->counters.busy_cycles, 14u);
  EXPECT_EQ(t->counters.stall_in_cycles, 8u);
  EXPECT_EQ(t->counters.max_fifo_occupancy, 3u);
  EXPECT_EQ(t->counters.stall_out_cycles, 0u);
  EXPECT_EQ(sc_core::sc_time_stamp(), sc_core::SC_ZERO_TIME);  // nothing waited
}

TEST(LooselyTimed, BusyIsWhatEndSaysAndNeverNegative) {
  const auto t = make_stage_timing(TimingLevel::lt, params_10ns(10, 10));
  auto s = t->begin(ns(0), 1);
  t->end(s + ns(55));  // a rasterizer line: set-up plus pixels, not a multiple of ii
  EXPECT_EQ(t->local_time(), ns(55));
  s = t->begin(ns(0), 1);
  EXPECT_EQ(s, ns(55));
  t->end(s - ns(5));  // busy_until before the start: zero busy, free stays at the start
  EXPECT_EQ(t->local_time(), ns(55));
  EXPECT_EQ(t->counters.busy_cycles, 6u);  // 5.5 cycles rounds to 6; then 0
  EXPECT_EQ(t->counters.stall_in_cycles, 0u);
}

TEST(LooselyTimed, AllArrivingTogetherQueueBehindEachOther) {
  const auto t = make_stage_timing(TimingLevel::lt, params_10ns(4, 4));
  for (int i = 0; i < 6; ++i) t->end(t->begin(ns(0), 1) + t->cycles(4));
  // Items 1..5 each found all earlier unstarted ones waiting: 5 at most.
  EXPECT_EQ(t->counters.max_fifo_occupancy, 5u);
  EXPECT_EQ(t->local_time(), ns(6 * 40));
}

// at: a thread calls begin/end and records the simulated times.
struct AtProbe : sc_core::sc_module {
  std::unique_ptr<StageTiming> t = make_stage_timing(TimingLevel::at, params_10ns(3, 3));
  std::vector<sc_core::sc_time> starts, after_end;

  SC_HAS_PROCESS(AtProbe);
  explicit AtProbe(sc_core::sc_module_name n) : sc_core::sc_module(n) { SC_THREAD(run); }

  void step(double arrival, std::uint64_t queued, double busy_ns) {
    const auto s = t->begin(ns(arrival), queued);
    starts.push_back(s);
    EXPECT_EQ(sc_core::sc_time_stamp(), s);
    t->end(s + ns(busy_ns));
    after_end.push_back(sc_core::sc_time_stamp());
  }
  void run() {
    step(50, 2, 30);  // waits until the stamp (5 cycles idle), then 3 busy
    step(60, 5, 0);   // stamp already past: starts now, zero busy
    step(80, 1, 20);  // stamp == now
    step(130, 3, 10);  // 30 ns idle
  }
};

struct AtWorld {
  AtProbe probe{"at_probe"};
};

TEST(ApproximatelyTimed, BeginWaitsForTheStampAndEndWaitsTheBusyTime) {
  AtProbe& p = testing::elaborate_and_run<AtWorld>().probe;
  const std::vector<sc_core::sc_time> starts = {ns(50), ns(80), ns(80), ns(130)};
  const std::vector<sc_core::sc_time> ends = {ns(80), ns(80), ns(100), ns(140)};
  EXPECT_EQ(p.starts, starts);
  EXPECT_EQ(p.after_end, ends);
  EXPECT_EQ(p.t->counters.stall_in_cycles, 5u + 3u);
  EXPECT_EQ(p.t->counters.busy_cycles, 3u + 0u + 2u + 1u);
  EXPECT_EQ(p.t->counters.max_fifo_occupancy, 5u);  // the largest `queued` seen
  EXPECT_EQ(p.t->local_time(), sc_core::sc_time_stamp());
}

// Bounded lt: a FIFO of capacity 2. Token n may enter once the consumer
// took token n - 2; the consumer takes a token when free, not before it was put.
TEST(LtLink, TokenEntersOnceTheOneCapacityBeforeWasTaken) {
  LtLink link(2);
  EXPECT_TRUE(link.room_known(0));
  EXPECT_TRUE(link.room_known(1));
  EXPECT_FALSE(link.room_known(2)) << "nothing taken yet";
  link.put(ns(10));
  link.put(ns(20));
  EXPECT_EQ(link.take(ns(5)), ns(10)) << "not before it was put";
  EXPECT_TRUE(link.room_known(2));
  EXPECT_EQ(link.room_at(2), ns(10));
  EXPECT_FALSE(link.room_known(3));
  link.put(ns(30));
  EXPECT_EQ(link.take(ns(100)), ns(100)) << "when the consumer is free";
  EXPECT_EQ(link.room_at(3), ns(100));
  EXPECT_EQ(link.take(ns(110)), ns(110));
  EXPECT_EQ(link.consumed(), 3u);
  EXPECT_EQ(link.produced(), 3u);
}

TEST(LtLink, AHeldOutputDelaysTheStageAndCountsAsStallOut) {
  const auto lt = make_stage_timing(TimingLevel::lt, params_10ns(2, 2));
  EXPECT_EQ(lt->begin(ns(0), 1), ns(0));
  lt->end(ns(20));
  lt->hold_output_until(ns(15));  // earlier than free: nothing
  EXPECT_EQ(lt->local_time(), ns(20));
  lt->hold_output_until(ns(50));
  EXPECT_EQ(lt->local_time(), ns(50));
  EXPECT_EQ(lt->counters.stall_out_cycles, 3u);
  EXPECT_EQ(lt->begin(ns(30), 1), ns(50)) << "the next item starts once the output left";
}

// The fabrics' FIFO in the stamps (stamp_chain.h): token n enters once the
// consumer took token n - capacity; a take is when the consumer is free and
// the token is there; the level at a time counts what is put and not taken.
TEST(StampLink, RoomTakeAndLevel) {
  StampLink link(2);
  EXPECT_TRUE(link.room_known());
  EXPECT_EQ(link.room(), ns(0));
  link.put(ns(10));
  link.put(ns(20));
  EXPECT_FALSE(link.room_known()) << "two in a FIFO of two, none taken";
  EXPECT_EQ(link.level_at(ns(15)), 1u);
  EXPECT_EQ(link.level_at(ns(20)), 2u);
  EXPECT_EQ(link.take(ns(5)), ns(10)) << "not before it was put";
  ASSERT_TRUE(link.room_known());
  EXPECT_EQ(link.room(), ns(10)) << "the third enters when the first was taken";
  EXPECT_EQ(link.level_at(ns(12)), 0u) << "the first taken, the second not put yet";
  EXPECT_EQ(link.level_at(ns(25)), 1u);
  link.put(ns(40));
  EXPECT_EQ(link.take(ns(100)), ns(100)) << "when the consumer is free";
  EXPECT_EQ(link.room(), ns(100));
  EXPECT_EQ(link.level_at(ns(50)), 2u);
  EXPECT_EQ(link.level_at(ns(100)), 1u);
}

// A capacity that is not a power of two (its ring has more slots than the
// capacity), over many wraps: token n enters when n - 3 was taken, the
// level counts only the last three put.
TEST(StampLink, ACapacityOfThreeOverManyTokens) {
  StampLink link(3);
  for (int n = 0; n < 40; ++n) {
    ASSERT_TRUE(link.room_known()) << n;
    EXPECT_EQ(link.room(), n < 3 ? ns(0) : ns(100 * (n - 3) + 50)) << n;
    link.put(ns(100 * n));
    if (n >= 2) {
      EXPECT_EQ(link.take(ns(100 * (n - 2) + 50)), ns(100 * (n - 2) + 50)) << n;
      EXPECT_EQ(link.level_at(ns(100 * n)), 2u) << n;
    }
    EXPECT_EQ(link.produced(), static_cast<std::uint64_t>(n + 1));
  }
  ASSERT_TRUE(link.room_known());
  link.put(ns(4000));
  EXPECT_FALSE(link.room_known()) << "three in the FIFO, none of them taken";
}

// A stage's token queue keeps its order through wraps and growth.
TEST(TokenRing, OrderThroughWrapsAndGrowth) {
  TokenRing<int> ring(3);
  int next_in = 0, next_out = 0;
  for (int round = 0; round < 10; ++round) {
    for (int k = 0; k < round % 7 + 1; ++k) ring.push_back(int(next_in++));
    while (ring.size() > static_cast<std::size_t>(round % 3)) {
      EXPECT_EQ(ring.front(), next_out++);
      ring.pop_front();
    }
  }
  EXPECT_EQ(ring.size(), static_cast<std::size_t>(next_in - next_out));
}

// A CPU write whose bus access ends at t crosses into the input's clock at
// the first edge strictly after t (as cycle's CycleSource offers it).
TEST(StampLink, TheBusCrossesIntoTheClockAtTheNextEdge) {
  using sc_core::sc_time;
  const sc_time period(5897, sc_core::SC_PS);
  EXPECT_EQ(edge_after(sc_time(0, sc_core::SC_PS), period), period);
  EXPECT_EQ(edge_after(sc_time(20, sc_core::SC_NS), period), sc_time(4 * 5897, sc_core::SC_PS));
  EXPECT_EQ(edge_after(sc_time(4 * 5897, sc_core::SC_PS), period), sc_time(5 * 5897, sc_core::SC_PS))
      << "on an edge: the next one";
}

}  // namespace
}  // namespace gfx::pipeline
