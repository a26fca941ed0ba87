// SPDX-License-Identifier: Apache-2.0
// The clocked core of fidelity cycle alone (plain C++, no SystemC kernel):
// exact cycle timing of a stage fed back to back, the almost-full threshold,
// back-pressure freezing a stage, clock domains, and the idle skip giving
// the same cycle counts and the same times as evaluating every edge.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "gfx/pipeline/cycle_scheduler.h"
#include "gfx/pipeline/cycle_stage.h"

namespace gfx::pipeline {
namespace {

struct Tok {
  int id = 0;
  std::uint64_t ready = 0;  // when emitted: the time the result is ready
};

// One stage of a toy pipeline: ii and latency in its own cycles; it emits
// `fanout(id)` results per token.
struct ToyStage {
  std::string name;
  std::uint64_t period = 10;
  unsigned ii = 1, latency = 1, depth = 4, almost_full = 4;
  std::function<int(int)> fanout = [](int) { return 1; };
};

struct Arrival {
  int id;
  std::uint64_t time;
  bool operator==(const Arrival& o) const { return id == o.id && time == o.time; }
};

// source -> stages... -> a recording sink stage (ii 1, latency 1, period of the last).
class Toy {
 public:
  Toy(const std::vector<ToyStage>& stages, int tokens, bool skip_idle, std::uint64_t source_period = 10) {
    for (const ToyStage& s : stages) fifos_.push_back(std::make_unique<CycleFifo<Tok>>(s.name + "_fifo", s.depth, s.almost_full));
    sink_fifo_ = std::make_unique<CycleFifo<Tok>>("sink_fifo", 4, 4);
    // Stages downstream first: the sink, then the last stage, ...
    sink_ = std::make_unique<CycleStage<Tok, Tok>>(
        "sink", stages.back().period, *sink_fifo_, nullptr,
        [this](const Tok& t, std::uint64_t start, std::vector<Tok>&) {
          arrivals.push_back({t.id, start});
          return start + 1;
        },
        [](const Tok& t) { return t.ready; });
    sched.add(*sink_);
    for (std::size_t k = stages.size(); k-- > 0;) {
      const ToyStage s = stages[k];
      CycleFifo<Tok>* out = k + 1 < stages.size() ? fifos_[k + 1].get() : sink_fifo_.get();
      auto stage = std::make_unique<CycleStage<Tok, Tok>>(
          s.name, s.period, *fifos_[k], out,
          [s](const Tok& t, std::uint64_t start, std::vector<Tok>& emitted) {
            for (int f = 0; f < s.fanout(t.id); ++f) emitted.push_back({t.id, start + s.latency * s.period});
            return start + s.ii * s.period;
          },
          [](const Tok& t) { return t.ready; });
      sched.add(*stage);
      stages_.insert(stages_.begin(), std::move(stage));
    }
    source_ = std::make_unique<CycleSource<Tok>>("source", source_period, *fifos_[0]);
    sched.add(*source_);
    for (std::size_t k = 0; k < stages.size(); ++k)
      fifos_[k]->connect(k == 0 ? static_cast<Clocked*>(source_.get()) : stages_[k - 1].get(), stages_[k].get());
    sink_fifo_->connect(stages_.back().get(), sink_.get());
    sched.set_skip_idle(skip_idle);
    int next = 0;
    source_->feed([next, tokens](Tok& t) mutable {
      if (next == tokens) return false;
      t = Tok{next++, 0};
      return true;
    });
  }

  void run(std::uint64_t end) {
    sched.run_until(end);
    sched.finish(end);
  }

  CycleScheduler sched;
  std::vector<Arrival> arrivals;
  const CycleCounters& counters(std::size_t k) const { return stages_[k]->counters(); }
  const CycleFifo<Tok>& fifo(std::size_t k) const { return *fifos_[k]; }
  const CycleSource<Tok>& source() const { return *source_; }

 private:
  std::vector<std::unique_ptr<CycleFifo<Tok>>> fifos_;
  std::unique_ptr<CycleFifo<Tok>> sink_fifo_;
  std::vector<std::unique_ptr<CycleStage<Tok, Tok>>> stages_;
  std::unique_ptr<CycleStage<Tok, Tok>> sink_;
  std::unique_ptr<CycleSource<Tok>> source_;
};

TEST(CycleStage, NotPipelinedStageFedBackToBackTakesATokenEveryIiCycles) {
  // Source pushes at cycle 0, the stage sees it from cycle 1: accepts at 1,
  // 4, 7, ...; each result leaves 3 cycles after its accept and reaches the
  // sink's FIFO then, which takes it one cycle later.
  Toy toy({{"unit", 10, 3, 3, 4, 4}}, 5, true);
  toy.run(1000);
  ASSERT_EQ(toy.arrivals.size(), 5u);
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(toy.arrivals[k].id, k);
    EXPECT_EQ(toy.arrivals[k].time, (1 + 3 * k + 3 + 1) * 10u) << k;
  }
  const CycleCounters& c = toy.counters(0);
  EXPECT_EQ(c.accepted, 5u);
  EXPECT_EQ(c.busy_cycles, 15u);
  EXPECT_EQ(c.stall_out_cycles, 0u);
  // Cycle 0 (nothing yet), then idle from cycle 16 to the end (cycle 100).
  EXPECT_EQ(c.stall_in_cycles, 1u + (100 - 16 + 1));
}

TEST(CycleStage, PipelinedStageKeepsLatencyOverIiItemsInFlight) {
  // ii 1, latency 4: one result a cycle once full.
  Toy toy({{"unit", 10, 1, 4, 8, 8}}, 6, true);
  toy.run(1000);
  ASSERT_EQ(toy.arrivals.size(), 6u);
  // Source pushes at 0..; the stage accepts token k at cycle k + 1.
  for (int k = 0; k < 6; ++k) EXPECT_EQ(toy.arrivals[k].time, (k + 1 + 4 + 1) * 10u) << k;
}

TEST(CycleStage, AlmostFullStopsTheProducerBelowTheDepth) {
  // A slow stage behind a FIFO of depth 8 with almost_full 5: the level
  // never exceeds 5; the source waits for pix_ready.
  Toy toy({{"slow", 10, 20, 20, 8, 5}}, 12, true);
  toy.run(100000);
  EXPECT_EQ(toy.fifo(0).max_level(), 5u);
  EXPECT_GT(toy.source().stall_cycles(), 0u);
  EXPECT_EQ(toy.arrivals.size(), 12u);
}

TEST(CycleStage, BackPressureFreezesTheUpstreamStage) {
  // fast (ii 1) -> slow (ii 10, FIFO almost_full 2): fast's results wait in
  // its output register, counted as stall_out, and nothing is lost.
  Toy toy({{"fast", 10, 1, 2, 4, 4}, {"slow", 10, 10, 10, 4, 2}}, 20, true);
  toy.run(100000);
  ASSERT_EQ(toy.arrivals.size(), 20u);
  for (int k = 0; k < 20; ++k) EXPECT_EQ(toy.arrivals[k].id, k);
  EXPECT_GT(toy.counters(0).stall_out_cycles, 100u);
  EXPECT_EQ(toy.fifo(1).max_level(), 2u);
  // The slow stage is the bound: 10 cycles a token once it is fed.
  EXPECT_EQ(toy.arrivals[19].time - toy.arrivals[10].time, 9u * 100u);
}

TEST(CycleStage, TwoResultsATokenLeaveOneACycle) {
  Toy toy({{"clipper", 10, 1, 1, 4, 4, [](int) { return 2; }}}, 4, true);
  toy.run(1000);
  ASSERT_EQ(toy.arrivals.size(), 8u);
  for (std::size_t k = 1; k < 8; ++k) EXPECT_EQ(toy.arrivals[k].time - toy.arrivals[k - 1].time, 10u) << k;
}

TEST(CycleStage, ClockDomainsMeetAtTheirEdges) {
  // Source and first stage at period 3, second at period 7: a result pushed
  // at time t is taken at the consumer's first edge after t.
  Toy toy({{"a", 3, 2, 2, 4, 4}, {"b", 7, 1, 1, 4, 4}}, 3, true, 3);
  toy.run(1000);
  ASSERT_EQ(toy.arrivals.size(), 3u);
  // a accepts at cycles 1, 3, 5 (times 3, 9, 15); results at 9, 15, 21;
  // b takes them at its first edge after: 14, 21, 28; the sink (period 7)
  // one edge later plus b's latency: 28, 35, 42.
  EXPECT_EQ(toy.arrivals[0].time, 28u);
  EXPECT_EQ(toy.arrivals[1].time, 35u);
  EXPECT_EQ(toy.arrivals[2].time, 42u);
}

// Random pipelines: the idle skip must not change a single count or time.
TEST(CycleStage, IdleSkipIsExact) {
  std::mt19937 rng(20240611);
  auto pick = [&](unsigned lo, unsigned hi) { return std::uniform_int_distribution<unsigned>(lo, hi)(rng); };
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<ToyStage> stages;
    const unsigned n = pick(1, 5);
    for (unsigned k = 0; k < n; ++k) {
      ToyStage s;
      s.name = "s" + std::to_string(k);
      s.period = pick(2, 9);
      s.latency = pick(1, 30);
      s.ii = pick(1, s.latency);
      s.depth = pick(1, 16);
      s.almost_full = pick(1, s.depth);
      const unsigned drop = pick(0, 3);
      s.fanout = [drop](int id) { return static_cast<int>((id + drop) % 4 == 0 ? 0 : 1 + (id % 2 == 0 && drop == 1)); };
      stages.push_back(s);
    }
    const int tokens = static_cast<int>(pick(1, 200));
    const std::uint64_t source_period = pick(2, 9);
    const std::uint64_t end = 200000;
    Toy skip(stages, tokens, true, source_period);
    Toy every(stages, tokens, false, source_period);
    skip.run(end);
    every.run(end);
    SCOPED_TRACE("trial " + std::to_string(trial));
    ASSERT_EQ(skip.arrivals.size(), every.arrivals.size());
    EXPECT_TRUE(skip.arrivals == every.arrivals);
    for (unsigned k = 0; k < n; ++k) {
      const CycleCounters& a = skip.counters(k);
      const CycleCounters& b = every.counters(k);
      EXPECT_EQ(a.accepted, b.accepted) << k;
      EXPECT_EQ(a.busy_cycles, b.busy_cycles) << k;
      EXPECT_EQ(a.stall_in_cycles, b.stall_in_cycles) << k;
      EXPECT_EQ(a.stall_out_cycles, b.stall_out_cycles) << k;
      EXPECT_EQ(skip.fifo(k).max_level(), every.fifo(k).max_level()) << k;
    }
    EXPECT_EQ(skip.source().stall_cycles(), every.source().stall_cycles());
    EXPECT_LT(skip.sched.evaluations(), every.sched.evaluations());
  }
}

}  // namespace
}  // namespace gfx::pipeline
