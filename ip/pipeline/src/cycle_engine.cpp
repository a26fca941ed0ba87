// SPDX-License-Identifier: Apache-2.0
// CycleEngine: the SC_METHOD that advances the clocks (see cycle_engine.h).
#include "gfx/pipeline/cycle_engine.h"

#include <stdexcept>

namespace gfx::pipeline {

CycleEngine::CycleEngine(sc_core::sc_module_name name, CycleScheduler& scheduler)
    : sc_core::sc_module(name), scheduler_(scheduler) {
  // Statically sensitive to one event that carries both the timeouts (the
  // next edge due, notified by step itself) and wake-ups from outside: an
  // sc_event keeps only its earliest pending notification.
  SC_METHOD(step);
  sensitive << wake_;
}

void CycleEngine::step() {
  ++activations_;
  const std::uint64_t now = sc_core::sc_time_stamp().value();
  std::uint64_t next = scheduler_.next_time();
  if (next < now) throw std::logic_error("cycle engine: a component is due in the past");
  while (next == now) {  // one pass, unless a component was woken out of order
    scheduler_.evaluate_at(now);
    next = scheduler_.next_time();
  }
  if (next != kNever) wake_.notify(sc_core::sc_time::from_value(next - now));
}

void CycleEngine::finish() { scheduler_.finish(sc_core::sc_time_stamp().value()); }

}  // namespace gfx::pipeline
