// SPDX-License-Identifier: Apache-2.0
// The clocked core of fidelity `cycle`, in plain C++ (no SystemC): clocked
// components and the scheduler that evaluates them edge by edge.
//
// Time is an integer count of the kernel's time unit (sc_time::value(), 1 ps
// by default). A component runs on one clock (its period; the clock domain
// is the set of components of one period); cycle n of it is the edge at
// time n * period. The scheduler evaluates, at each edge time in increasing
// order, every component that has an edge then and is due, in the order
// they were added: downstream first, so a stage that frees a FIFO entry in
// a cycle lets its upstream push into it in the same cycle (ready
// propagates within the cycle), while a token pushed in a cycle is seen
// downstream from the next edge on.
//
// Idle skip (exact): a component says after each evaluation which cycle it
// must next be evaluated at (kNever when only its neighbours can change
// its state), and what every cycle until then is (held state): cycles
// nobody evaluates are accounted in bulk as that held state (idle()). A
// neighbour that changes its state (a FIFO push or pop) wakes it. With
// every_cycle set, each component is evaluated at every edge of its clock
// instead; the results are identical (tests/platform, cycle_scheduler_test).
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace gfx::pipeline {

constexpr std::uint64_t kNever = std::numeric_limits<std::uint64_t>::max();

class Clocked {
 public:
  Clocked(std::string name, std::uint64_t period);
  virtual ~Clocked() = default;
  Clocked(const Clocked&) = delete;
  Clocked& operator=(const Clocked&) = delete;

  const std::string& name() const { return name_; }
  std::uint64_t period() const { return period_; }
  std::uint64_t time_of(std::uint64_t cycle) const { return cycle * period_; }
  std::uint64_t edge_at_or_after(std::uint64_t t) const { return (t + period_ - 1) / period_; }
  std::uint64_t edge_after(std::uint64_t t) const { return t / period_ + 1; }

  // The cycle it is due at (kNever: not until woken), and its time.
  std::uint64_t next_cycle() const { return next_; }
  std::uint64_t next_time() const { return next_time_; }
  // The first cycle not evaluated or accounted yet.
  std::uint64_t first_open_cycle() const { return open_; }

  // Make it due at `cycle` (or its first open cycle, if later) unless due earlier.
  void wake(std::uint64_t cycle);
  void wake_at_or_after(std::uint64_t t) { wake(edge_at_or_after(t)); }
  void wake_after(std::uint64_t t) { wake(edge_after(t)); }

  void set_every_cycle(bool on) { every_cycle_ = on; }
  bool every_cycle() const { return every_cycle_; }

  // Evaluates cycle n (>= first_open_cycle()): the cycles skipped since the
  // last evaluation are accounted first.
  void evaluate(std::uint64_t n);
  // Accounts every cycle whose edge is at or before end_time (the end of
  // the run). Idempotent.
  void finish(std::uint64_t end_time);
  std::uint64_t evaluations() const { return evaluations_; }

 protected:
  // One clock edge: update the state, return the next cycle it must be
  // evaluated at (> n) or kNever.
  virtual std::uint64_t tick(std::uint64_t n) = 0;
  // Cycles [from, to) passed without an evaluation: nothing changed, so
  // each was what the last tick left it (its held state).
  virtual void idle(std::uint64_t from, std::uint64_t to) = 0;

 private:
  std::string name_;
  std::uint64_t period_;
  void set_next(std::uint64_t cycle) {
    next_ = cycle;
    next_time_ = cycle == kNever ? kNever : time_of(cycle);
  }

  std::uint64_t next_ = 0;
  std::uint64_t next_time_ = 0;  // time_of(next_), kept for the scheduler's scans
  std::uint64_t open_ = 0;
  bool every_cycle_ = false;
  std::uint64_t evaluations_ = 0;
};

class CycleScheduler {
 public:
  // Evaluation order at a common edge time: add downstream components first.
  void add(Clocked& c);
  void set_skip_idle(bool skip);  // false: every component at every edge
  bool skip_idle() const { return skip_idle_; }

  // The earliest time a component is due (kNever: none).
  std::uint64_t next_time() const;
  // Evaluates every component due at time t, in order (t <= next_time()
  // is a no-op when none is due at t).
  void evaluate_at(std::uint64_t t);
  // Evaluates edge after edge until none is due before `until` (exclusive).
  // For runs without a SystemC kernel, and for finish().
  void run_until(std::uint64_t until);
  // The end of the run: what is due at or before end_time is evaluated,
  // then every component accounts its cycles up to end_time.
  void finish(std::uint64_t end_time);

  std::uint64_t passes() const { return passes_; }
  std::uint64_t evaluations() const;
  const std::vector<Clocked*>& components() const { return order_; }

 private:
  std::vector<Clocked*> order_;
  bool skip_idle_ = true;
  std::uint64_t passes_ = 0;
};

}  // namespace gfx::pipeline
