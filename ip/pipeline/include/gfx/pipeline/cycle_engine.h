// SPDX-License-Identifier: Apache-2.0
// Fidelity `cycle` in SystemC: the CycleEngine advances the clocks of a
// CycleScheduler (cycle_scheduler.h) in simulated time, and the glue that
// puts a StageModule's work behind a CycleStage.
//
// The engine is one SC_METHOD. It runs at each time some clocked component
// is due (the edges of every clock domain in time order; with the idle skip
// only the edges where something can change), evaluates the components due
// then, and sleeps until the next such edge or until woken (a bus master
// posts a token, post_and_wait()). All state lives in the plain C++
// components; the engine only advances clocks.
#pragma once

#include <cstdint>
#include <memory>

#include <systemc>

#include "gfx/pipeline/cycle_scheduler.h"
#include "gfx/pipeline/cycle_stage.h"
#include "gfx/pipeline/stage_module.h"
#include "gfx/pipeline/token.h"

namespace gfx::pipeline {

class CycleEngine : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(CycleEngine);
  CycleEngine(sc_core::sc_module_name name, CycleScheduler& scheduler);

  CycleScheduler& scheduler() { return scheduler_; }
  // Re-plan after a component was woken from outside the engine (now).
  void wake() { wake_.notify(); }
  // The same, when the earliest change is at time t (>= now): the engine
  // wakes then, not now.
  void wake_at(std::uint64_t t) {
    const std::uint64_t now = sc_core::sc_time_stamp().value();
    wake_.notify(sc_core::sc_time::from_value(t > now ? t - now : 0));
  }
  // From a thread (the CPU's bus access): offers `token` to `source` at the
  // first edge after `at` and waits until it was pushed (while the FIFO is
  // not ready the access stalls; nothing is dropped).
  template <class Tok>
  void post_and_wait(CycleSource<Tok>& source, Tok token, const sc_core::sc_time& at) {
    source.post(std::move(token), at.value());
    wake_at(source.next_time());
    while (source.pending()) sc_core::wait(pushed_);
  }
  // What a source calls when it pushed (resumes post_and_wait).
  void pushed() { pushed_.notify(); }
  // After sc_start: every component accounts its cycles up to now.
  void finish();

  std::uint64_t activations() const { return activations_; }

 private:
  void step();

  CycleScheduler& scheduler_;
  sc_core::sc_event wake_;
  sc_core::sc_event pushed_;
  std::uint64_t activations_ = 0;
};

template <class In, class Out>
using ModuleCycleStage = CycleStage<Token<In>, Token<Out>>;

// A CycleStage whose work is the module's process() at the edge's time.
template <class In, class Out>
std::unique_ptr<ModuleCycleStage<In, Out>> make_cycle_stage(StageModule<In, Out>& module, CycleFifo<Token<In>>& in,
                                                             CycleFifo<Token<Out>>* out) {
  auto work = [&module](const Token<In>& token, std::uint64_t start, std::vector<Token<Out>>& emitted) {
    return module.process(token, sc_core::sc_time::from_value(start), emitted).value();
  };
  auto ready_of = [](const Token<Out>& t) { return t.t.value(); };
  return std::make_unique<ModuleCycleStage<In, Out>>(module.basename(), module.timing().params().period.value(), in,
                                                     out, std::move(work), std::move(ready_of));
}

// The cycle driver's counts into the module's stats.json counters (items in
// and out are the module's own).
template <class In, class Out>
void publish_counters(const ModuleCycleStage<In, Out>& stage, StageModule<In, Out>& module) {
  StageCounters& c = module.timing().counters;
  c.busy_cycles = stage.counters().busy_cycles;
  c.stall_in_cycles = stage.counters().stall_in_cycles;
  c.stall_out_cycles = stage.counters().stall_out_cycles;
}

}  // namespace gfx::pipeline
