// SPDX-License-Identifier: Apache-2.0
// The stage shell (StageModule) with a toy stage that doubles integers, at
// both timing levels: results and frame markers in order, batching at lt,
// the finish times of back-to-back items (not pipelined: N * L * P;
// pipelined: (N - 1) * P + L * P), idle gaps, and back-pressure at `at`.
#include <vector>

#include <gtest/gtest.h>

#include "gfx/pipeline/stage_module.h"
#include "gfx/pipeline/testing/stage_bench.h"

namespace gfx::pipeline {
namespace {

using testing::ns;
using testing::stage_params;

class Doubler : public StageModule<int, int> {
 public:
  using StageModule::StageModule;

 protected:
  sc_core::sc_time on_item(const Token<int>& t, const sc_core::sc_time& start) override {
    emit(2 * t.item, ready_after_latency(start));
    return busy_ii(start);
  }
};

using DoublerRig = testing::Rig<Doubler, int, int>;
using Bench = testing::StageBench<int, int>;

constexpr int kN = 8;
const sc_core::sc_time kP = ns(10);

std::vector<int> one_to_n(int n) {
  std::vector<int> v;
  for (int i = 1; i <= n; ++i) v.push_back(i);
  return v;
}

struct World {
  // lt: the frame in one transfer; the stage sends at most 4 tokens a transfer.
  DoublerRig lt_serial{"lt_serial", TimingLevel::lt, stage_params("d", kP, 3, 3, 4), 4, Bench::kUnbounded};
  DoublerRig lt_pipelined{"lt_pipelined", TimingLevel::lt, stage_params("d", kP, 3, 1), 4, Bench::kUnbounded};
  DoublerRig at_serial{"at_serial", TimingLevel::at, stage_params("d", kP, 3, 3), 16, Bench::kUnbounded};
  DoublerRig at_pipelined{"at_pipelined", TimingLevel::at, stage_params("d", kP, 3, 1), 16, Bench::kUnbounded};
  // Items with idle gaps between them (stamps 0 0 0 0 70 75 200 ns).
  DoublerRig lt_gaps{"lt_gaps", TimingLevel::lt, stage_params("d", kP, 3, 2), 4, Bench::kUnbounded};
  DoublerRig at_gaps{"at_gaps", TimingLevel::at, stage_params("d", kP, 3, 2), 16, Bench::kUnbounded};
  // A fast stage into a slow sink through a 2-deep FIFO.
  DoublerRig at_backpressure{"at_backpressure", TimingLevel::at, stage_params("d", kP, 1, 1), 16, 2};
  // A slow stage behind a 3-deep input FIFO: the driver blocks.
  DoublerRig at_input_full{"at_input_full", TimingLevel::at, stage_params("d", kP, 5, 5), 3, Bench::kUnbounded};

  World() {
    const auto f = testing::frame(one_to_n(kN));
    lt_serial.bench.script = testing::transfers(f, f.size());
    lt_pipelined.bench.script = testing::transfers(f, f.size());
    at_serial.bench.script = testing::transfers(f, 1);
    at_pipelined.bench.script = testing::transfers(f, 1);
    std::vector<Token<int>> gaps;
    const std::vector<double> stamps = {0, 0, 0, 0, 70, 75, 200};
    for (std::size_t i = 0; i < stamps.size(); ++i) gaps.push_back(testing::item(int(i), ns(stamps[i])));
    lt_gaps.bench.script = testing::transfers(gaps, gaps.size());
    at_gaps.bench.script = testing::transfers(gaps, 1);
    at_backpressure.bench.script = testing::transfers(testing::frame(one_to_n(10)), 1);
    at_backpressure.bench.sink_time_per_token = ns(100);
    at_input_full.bench.script = testing::transfers(testing::frame(one_to_n(kN)), 1);
  }
};

World& world() { return testing::elaborate_and_run<World>(); }

void expect_frame_of_doubles(const Bench& b, int n) {
  const auto tokens = b.tokens();
  ASSERT_EQ(tokens.size(), static_cast<std::size_t>(n + 2));
  EXPECT_EQ(tokens.front().kind, TokenKind::frame_start);
  EXPECT_EQ(tokens.back().kind, TokenKind::frame_end);
  for (int k = 0; k < n; ++k) {
    EXPECT_EQ(tokens[k + 1].kind, TokenKind::item);
    EXPECT_EQ(tokens[k + 1].item, 2 * (k + 1));
  }
}

// Item k (0-based) of back-to-back items starts at k * ii and is ready
// latency cycles later.
void expect_ready_stamps(const Bench& b, unsigned latency, unsigned ii) {
  const auto items = b.items();
  for (std::size_t k = 0; k < items.size(); ++k)
    EXPECT_EQ(items[k]->token.t, kP * double(k * ii + latency)) << "item " << k;
}

TEST(StageModuleLt, NotPipelinedItemsFinishAtNTimesLatency) {
  const auto& r = world().lt_serial;
  expect_frame_of_doubles(r.bench, kN);
  expect_ready_stamps(r.bench, 3, 3);
  EXPECT_EQ(r.bench.items().back()->token.t, kP * double(kN * 3));  // N * L * P = 240 ns
  EXPECT_EQ(r.bench.tokens().front().t, ns(0));                     // frame_start before any item
  EXPECT_EQ(r.bench.tokens().back().t, kP * double(kN * 3));       // frame_end after the last
  const StageCounters& c = r.stage.counters();
  EXPECT_EQ(c.items_in, 8u);
  EXPECT_EQ(c.items_out, 8u);
  EXPECT_EQ(c.busy_cycles, 24u);
  EXPECT_EQ(c.stall_in_cycles, 0u);
  EXPECT_EQ(c.stall_out_cycles, 0u);
  // Every token stamped 0 queues behind the earlier ones; the frame_end
  // (token 9) finds items 1..7 not yet started: 7 + itself.
  EXPECT_EQ(c.max_fifo_occupancy, 8u);
}

TEST(StageModuleLt, BatchesMoveWholeInZeroSimulatedTime) {
  const auto& b = world().lt_serial.bench;
  // A marker ends a transfer; items go 4 (lt_batch_tokens) at a time.
  EXPECT_EQ(b.transfer_sizes, (std::vector<std::size_t>{1, 4, 4, 1}));
  for (const auto& r : b.received) EXPECT_EQ(r.when, ns(0));
  EXPECT_EQ(b.script_done, ns(0));
}

TEST(StageModuleLt, PipelinedItemsFinishAtNMinusOnePeriodsPlusLatency) {
  const auto& r = world().lt_pipelined;
  expect_frame_of_doubles(r.bench, kN);
  expect_ready_stamps(r.bench, 3, 1);
  EXPECT_EQ(r.bench.items().back()->token.t, kP * double((kN - 1) + 3));  // 100 ns
  EXPECT_EQ(r.stage.counters().busy_cycles, 8u);
}

TEST(StageModuleLt, FrameEndIsStampedNoEarlierThanTheLastItem) {
  for (const DoublerRig* r : {&world().lt_serial, &world().lt_pipelined}) {
    const auto tokens = r->bench.tokens();
    ASSERT_GE(tokens.size(), 2u);
    EXPECT_GE(tokens.back().t, tokens[tokens.size() - 2].t) << r->stage.name();
  }
}

TEST(StageModuleAt, NotPipelinedItemsAreReceivedAsTheyFinish) {
  const auto& r = world().at_serial;
  expect_frame_of_doubles(r.bench, kN);
  expect_ready_stamps(r.bench, 3, 3);
  const auto items = r.bench.items();
  for (std::size_t k = 0; k < items.size(); ++k) EXPECT_EQ(items[k]->when, kP * double(3 * (k + 1)));
  EXPECT_EQ(r.bench.received.back().when, kP * double(kN * 3));
  EXPECT_EQ(r.bench.transfer_sizes, std::vector<std::size_t>(kN + 2, 1));  // one token a transfer
  const StageCounters& c = r.stage.counters();
  EXPECT_EQ(c.items_in, 8u);
  EXPECT_EQ(c.items_out, 8u);
  EXPECT_EQ(c.busy_cycles, 24u);
  EXPECT_EQ(c.stall_in_cycles, 0u);
  EXPECT_EQ(c.stall_out_cycles, 0u);
}

TEST(StageModuleAt, PipelinedItemsLeaveEachPeriodStampedWithTheirLatency) {
  const auto& r = world().at_pipelined;
  expect_frame_of_doubles(r.bench, kN);
  expect_ready_stamps(r.bench, 3, 1);
  const auto items = r.bench.items();
  for (std::size_t k = 0; k < items.size(); ++k) EXPECT_EQ(items[k]->when, kP * double(k + 1));
  EXPECT_EQ(items.back()->token.t, kP * double((kN - 1) + 3));
  EXPECT_GE(r.bench.tokens().back().t, items.back()->token.t);  // frame_end not before the last item
}

// Stamps 0 0 0 0 70 75 200 ns, ii 2 cycles: starts 0 20 40 60 80 100 200,
// the same at both levels.
TEST(StageModule, IdleGapsCountAsStallInAtBothLevels) {
  const std::vector<double> starts = {0, 20, 40, 60, 80, 100, 200};
  for (const DoublerRig* r : {&world().lt_gaps, &world().at_gaps}) {
    const auto items = r->bench.items();
    ASSERT_EQ(items.size(), starts.size()) << r->stage.name();
    for (std::size_t k = 0; k < items.size(); ++k) {
      EXPECT_EQ(items[k]->token.t, ns(starts[k] + 30)) << r->stage.name() << " item " << k;
      EXPECT_EQ(items[k]->token.item, int(2 * k));
    }
    EXPECT_EQ(r->stage.counters().busy_cycles, 14u) << r->stage.name();
    EXPECT_EQ(r->stage.counters().stall_in_cycles, 8u) << r->stage.name();  // 120 -> 200 ns
  }
  EXPECT_EQ(world().lt_gaps.stage.counters().max_fifo_occupancy, 3u);
}

TEST(StageModuleAt, ASlowSinkStallsTheStageAndNothingIsLost) {
  const auto& r = world().at_backpressure;
  expect_frame_of_doubles(r.bench, 10);
  const StageCounters& c = r.stage.counters();
  EXPECT_EQ(c.items_in, 10u);
  EXPECT_EQ(c.items_out, 10u);
  EXPECT_EQ(c.busy_cycles, 10u);
  // The sink takes a token every 100 ns (frame_start at 0, item k at
  // k * 100 ns, frame_end at 1100 ns). With two tokens of room the stage
  // puts item k + 2 when the sink takes item k and its last put (frame_end)
  // returns at 900 ns: 10 cycles busy, the other 80 stalled for output.
  EXPECT_EQ(r.bench.received.back().when, ns(1100));
  for (int k = 1; k <= 10; ++k) EXPECT_EQ(r.bench.received[k].when, ns(100.0 * k));
  EXPECT_EQ(c.stall_out_cycles, 80u);
  EXPECT_EQ(c.stall_in_cycles, 0u);
}

TEST(StageModuleAt, AFullInputFifoHoldsTheDriverAndIsSeenAsOccupancy) {
  const auto& r = world().at_input_full;
  expect_frame_of_doubles(r.bench, kN);
  EXPECT_EQ(r.stage.counters().max_fifo_occupancy, 3u);  // the FIFO's depth
  EXPECT_GT(r.bench.script_done, ns(0));                 // the driver waited for room
  EXPECT_EQ(r.bench.received.back().when, kP * double(kN * 5));
}

}  // namespace
}  // namespace gfx::pipeline
