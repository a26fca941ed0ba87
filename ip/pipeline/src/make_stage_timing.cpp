// SPDX-License-Identifier: Apache-2.0
// The two factories that choose a fidelity level: a stage's timing
// (make_stage_timing) and the fabric that links the stages (make_fabric).
// Nothing else in the platform looks at the level.
#include <algorithm>
#include <cmath>

#include "gfx/numeric/float18.h"
#include "gfx/pipeline/at_fabric.h"
#include "gfx/pipeline/cycle_fabric.h"
#include "gfx/pipeline/fabric.h"
#include "gfx/pipeline/lt_fabric.h"
#include "gfx/pipeline/stage_timing.h"

namespace gfx::pipeline {

using sc_core::sc_time;

std::uint64_t StageTiming::to_cycles(const sc_time& t) const {
  return static_cast<std::uint64_t>(std::llround(t / params_.period));
}

namespace {

// lt: timestamp algebra. start_i = max(a_i, free); free = busy_until, or
// later if the output could not be put (hold_output_until).
// Items arrive in order, so the input FIFO's occupancy when item i arrives
// is the number of earlier items not yet started by a_i (a sliding window of
// start times).
class LooselyTimed final : public StageTiming {
 public:
  using StageTiming::StageTiming;
  TimingLevel level() const override { return TimingLevel::lt; }
  std::size_t batch_tokens() const override { return params_.lt_batch_tokens; }

  sc_time begin(const sc_time& arrival, std::uint64_t) override {
    while (!waiting_.empty() && waiting_.front() <= arrival) waiting_.pop_front();
    const sc_time start = std::max(arrival, free_);
    if (start > free_) add_stall_in(start - free_);
    start_ = start;
    waiting_.push_back(start);
    counters.max_fifo_occupancy = std::max<std::uint64_t>(counters.max_fifo_occupancy, waiting_.size());
    return start;
  }
  void end(const sc_time& busy_until) override {
    const sc_time until = std::max(busy_until, start_);
    counters.busy_cycles += to_cycles(until - start_);
    free_ = until;
  }
  sc_time local_time() const override { return free_; }
  void hold_output_until(const sc_time& t) override {
    if (t <= free_) return;
    add_stall_out(t - free_);
    free_ = t;
  }

 private:
  sc_time free_ = sc_core::SC_ZERO_TIME;
  sc_time start_ = sc_core::SC_ZERO_TIME;
  std::deque<sc_time> waiting_;
};

// at: the stage thread really waits: until the token's stamp, then the busy
// time. FIFO puts block (the shell charges that as stall_out).
class ApproximatelyTimed final : public StageTiming {
 public:
  using StageTiming::StageTiming;
  TimingLevel level() const override { return TimingLevel::at; }
  std::size_t batch_tokens() const override { return 1; }

  sc_time begin(const sc_time& arrival, std::uint64_t queued) override {
    counters.max_fifo_occupancy = std::max(counters.max_fifo_occupancy, queued);
    const sc_time now = sc_core::sc_time_stamp();
    if (arrival > now) {
      add_stall_in(arrival - now);
      sc_core::wait(arrival - now);
    }
    start_ = sc_core::sc_time_stamp();
    return start_;
  }
  void end(const sc_time& busy_until) override {
    const sc_time now = sc_core::sc_time_stamp();
    if (busy_until > now) sc_core::wait(busy_until - now);
    counters.busy_cycles += to_cycles(std::max(busy_until, start_) - start_);
  }
  sc_time local_time() const override { return sc_core::sc_time_stamp(); }

 private:
  sc_time start_ = sc_core::SC_ZERO_TIME;
};

// cycle: time is kept by the clocked driver (cycle_stage.h), which calls the
// module's process() at the cycle it accepts a token and fills the counters;
// begin() and end() only pass the times through.
class CycleLevel final : public StageTiming {
 public:
  using StageTiming::StageTiming;
  TimingLevel level() const override { return TimingLevel::cycle; }
  std::size_t batch_tokens() const override { return 1; }
  sc_time begin(const sc_time& arrival, std::uint64_t) override { return arrival; }
  void end(const sc_time&) override {}
  sc_time local_time() const override { return sc_core::sc_time_stamp(); }
};

}  // namespace

std::unique_ptr<StageTiming> make_stage_timing(TimingLevel level, const StageParams& params) {
  switch (level) {
    case TimingLevel::lt: return std::make_unique<LooselyTimed>(params);
    case TimingLevel::cycle: return std::make_unique<CycleLevel>(params);
    case TimingLevel::at: break;
  }
  return std::make_unique<ApproximatelyTimed>(params);
}

template <class T>
std::unique_ptr<Fabric<T>> make_fabric(TimingLevel level, const StageChain<T>& chain, const FabricOptions& options) {
  switch (level) {
    case TimingLevel::cycle: return std::make_unique<CycleFabric<T>>(chain, options);
    case TimingLevel::lt: return std::make_unique<LtFabric<T>>("lt_fabric", chain);
    case TimingLevel::at: break;
  }
  return std::make_unique<AtFabric<T>>("at_fabric", chain);
}

template std::unique_ptr<Fabric<numeric::Float18>> make_fabric(TimingLevel, const StageChain<numeric::Float18>&,
                                                               const FabricOptions&);
template std::unique_ptr<Fabric<float>> make_fabric(TimingLevel, const StageChain<float>&, const FabricOptions&);
template std::unique_ptr<Fabric<double>> make_fabric(TimingLevel, const StageChain<double>&, const FabricOptions&);

}  // namespace gfx::pipeline
