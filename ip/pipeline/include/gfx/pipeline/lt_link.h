// SPDX-License-Identifier: Apache-2.0
// Fidelity lt: the bound of one stage-to-stage FIFO in the timestamp algebra
// (the TLM FIFO itself carries whole batches and bounds nothing in time).
//
// The FIFO holds at most `capacity` tokens (the consumer's almost_full:
// pix_ready = not almost_full), so the producer puts token n only once the
// consumer has taken token n - capacity out of it; until then the
// producer's output register holds and it cannot start its next item. The
// consumer takes a token when it is free for it (after its previous item and
// that item's own put), no earlier than the token was put — as at `at`,
// where the TLM FIFO really blocks.
//
// Both sides go in token order. The producer records when it put token n,
// the consumer when it took it; a ring of `capacity` entries is enough,
// because token n + capacity cannot be put before token n is taken. A
// producer that needs a take the consumer has not simulated yet waits for
// it in zero simulated time (after handing over what it has), so lt still
// moves batches but the lead of a producer over its consumer is bounded by
// the FIFO.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include <systemc>

namespace gfx::pipeline {

class LtLink {
 public:
  explicit LtLink(unsigned capacity)
      : capacity_(std::max(1u, capacity)), put_(capacity_, sc_core::SC_ZERO_TIME), taken_(capacity_) {}

  unsigned capacity() const { return capacity_; }
  std::uint64_t produced() const { return produced_; }
  std::uint64_t consumed() const { return consumed_; }

  // Producer: has the consumer taken the token that makes room for token n?
  bool room_known(std::uint64_t n) const { return n < capacity_ || consumed_ > n - capacity_; }
  // Producer: the number of the token it puts next, and the earliest time it
  // can enter (requires room_known(n)).
  std::uint64_t next() const { return produced_; }
  sc_core::sc_time room_at(std::uint64_t n) const {
    return n < capacity_ ? sc_core::SC_ZERO_TIME : taken_[(n - capacity_) % capacity_];
  }
  // Producer: token next() was put at `t`.
  void put(const sc_core::sc_time& t) { put_[produced_++ % capacity_] = t; }
  // Producer: wait (zero simulated time) until room_known(n).
  void wait_for_room(std::uint64_t n) {
    while (!room_known(n)) {
      waiting_ = true;
      sc_core::wait(progress_);
    }
    waiting_ = false;
  }

  // Consumer: it takes its next token (number consumed()) when it is free
  // from `free`; returns the take time, max(free, the token's put).
  sc_core::sc_time take(const sc_core::sc_time& free) {
    const sc_core::sc_time t = std::max(free, put_[consumed_ % capacity_]);
    taken_[consumed_ % capacity_] = t;
    ++consumed_;
    if (waiting_) progress_.notify();
    return t;
  }

 private:
  unsigned capacity_;
  std::vector<sc_core::sc_time> put_, taken_;
  std::uint64_t produced_ = 0, consumed_ = 0;
  bool waiting_ = false;
  sc_core::sc_event progress_;
};

}  // namespace gfx::pipeline
