// SPDX-License-Identifier: Apache-2.0
// Clocked components and their scheduler (see cycle_scheduler.h).
#include "gfx/pipeline/cycle_scheduler.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace gfx::pipeline {

Clocked::Clocked(std::string name, std::uint64_t period) : name_(std::move(name)), period_(period) {
  if (period_ == 0) throw std::invalid_argument(name_ + ": clock period must be > 0");
}

void Clocked::wake(std::uint64_t cycle) {
  cycle = std::max(cycle, open_);
  if (cycle < next_) set_next(cycle);
}

void Clocked::evaluate(std::uint64_t n) {
  if (n < open_) throw std::logic_error(name_ + ": cycle evaluated twice");
  if (n > open_) idle(open_, n);
  open_ = n + 1;
  set_next(kNever);
  ++evaluations_;
  const std::uint64_t want = tick(n);
  set_next(every_cycle_ ? n + 1 : std::min(next_, std::max(want, open_)));
}

void Clocked::finish(std::uint64_t end_time) {
  const std::uint64_t end = end_time / period_ + 1;  // one past the last edge at or before end_time
  if (end > open_) {
    idle(open_, end);
    open_ = end;
  }
  set_next(std::max(next_, open_));
}

void CycleScheduler::add(Clocked& c) {
  c.set_every_cycle(!skip_idle_);
  order_.push_back(&c);
}

void CycleScheduler::set_skip_idle(bool skip) {
  skip_idle_ = skip;
  for (Clocked* c : order_) c->set_every_cycle(!skip);
}

std::uint64_t CycleScheduler::next_time() const {
  std::uint64_t t = kNever;
  for (const Clocked* c : order_) t = std::min(t, c->next_time());
  return t;
}

void CycleScheduler::evaluate_at(std::uint64_t t) {
  ++passes_;
  // A component woken during the pass for time t (an upstream freed by a
  // downstream pop) comes later in the order, so one pass sees it.
  for (Clocked* c : order_)
    if (c->next_time() == t) c->evaluate(c->next_cycle());
}

void CycleScheduler::run_until(std::uint64_t until) {
  for (std::uint64_t t = next_time(); t < until && t != kNever; t = next_time()) evaluate_at(t);
}

void CycleScheduler::finish(std::uint64_t end_time) {
  // Edges at end_time may or may not have run before the kernel stopped:
  // evaluate what is still due up to it, so the count does not depend on it.
  if (end_time != kNever) run_until(end_time + 1);
  for (Clocked* c : order_) c->finish(end_time);
}

std::uint64_t CycleScheduler::evaluations() const {
  std::uint64_t n = 0;
  for (const Clocked* c : order_) n += c->evaluations();
  return n;
}

}  // namespace gfx::pipeline
