// SPDX-License-Identifier: Apache-2.0
// A FIFO's level over time, from its put and take times as they become
// known, written out as soon as no later put or take can change it, so a
// trace of a long run keeps only a few events a FIFO in memory. Plain C++
// (times are integers, e.g. SystemC's picosecond values).
//
// What it relies on: put times do not decrease (tokens enter in order),
// take times do not decrease (they leave in order), and a token is taken no
// earlier than it was put. Then no event still to come is earlier than the
// last put, nor earlier than the put of the oldest token not taken yet (or
// the last take), and the level before that frontier is final. Events at
// one time are summed and give one level; a level is never below 0.
//
// Memory: the times of the events at or after the frontier (events at one
// time are counted, not kept one by one), at most about twice the FIFO's
// capacity: the tokens in it, put and not taken, and the takes of those put
// before the last put.
#pragma once

#include <algorithm>
#include <cstdint>
#include <deque>
#include <utility>

namespace gfx::pipeline {

class FifoLevelStream {
 public:
  using Time = std::uint64_t;

  void put(Time t) {
    add(puts_, t);
    untaken_.push_back(t);
    last_put_ = t;
    any_put_ = true;
  }
  void taken(Time t) {
    add(takes_, t);
    if (!untaken_.empty()) untaken_.pop_front();
    last_take_ = t;
  }

  // Calls emit(time, level) for every level that is final now, in time order.
  template <class Emit>
  void drain(Emit&& emit) {
    if (!any_put_) return;
    const Time lowest_take = std::max(last_take_, untaken_.empty() ? last_put_ : untaken_.front());
    emit_before(std::min(last_put_, lowest_take), false, emit);
  }
  // At the end of the run: every level that is left.
  template <class Emit>
  void finish(Emit&& emit) {
    emit_before(0, true, emit);
  }

  // Times with events not written out yet (for tests of the bound).
  std::size_t pending() const { return puts_.size() + takes_.size(); }

 private:
  template <class Emit>
  void emit_before(Time frontier, bool all, Emit& emit) {
    for (;;) {
      const bool p = !puts_.empty(), k = !takes_.empty();
      if (!p && !k) return;
      const Time t = !k ? puts_.front().first : !p ? takes_.front().first : std::min(puts_.front().first, takes_.front().first);
      if (!all && t >= frontier) return;  // more events may still come at t
      if (p && puts_.front().first == t) {
        level_ += puts_.front().second;
        puts_.pop_front();
      }
      if (k && takes_.front().first == t) {
        level_ -= takes_.front().second;
        takes_.pop_front();
      }
      emit(t, static_cast<std::uint64_t>(std::max<std::int64_t>(0, level_)));
    }
  }

  using Events = std::deque<std::pair<Time, std::int64_t>>;  // (time, how many at it)
  static void add(Events& e, Time t) {
    if (!e.empty() && e.back().first == t) {
      ++e.back().second;
    } else {
      e.emplace_back(t, 1);
    }
  }

  Events puts_, takes_;            // not written out yet, each in time order

  std::deque<Time> untaken_;       // put times of the tokens not taken yet
  Time last_put_ = 0, last_take_ = 0;
  bool any_put_ = false;
  std::int64_t level_ = 0;
};

}  // namespace gfx::pipeline
