// SPDX-License-Identifier: Apache-2.0
// Fidelity `cycle`, plain C++ (no SystemC): a stage's input FIFO, the
// clocked state machine of a stage around its work function, and the bus
// master that pushes into the first FIFO. Times and periods as in
// cycle_scheduler.h.
//
// CycleFifo: capacity fifo_depth; the producer may push only while its
// level is below almost_full (pix_ready = not almost_full, as in the
// thesis's VHDL). A push wakes the consumer at its next edge; a pop wakes
// the producer at its edge at or after the pop (same time: the producer is
// evaluated after its consumer, so the freed entry is usable that cycle).
//
// CycleStage, each cycle n of its clock, in this order:
//  1. Output register: the oldest result whose ready cycle has come is
//     valid; it moves into the next FIFO if that is ready (one a cycle).
//     Valid but not ready: the stage is frozen this cycle (back-pressure:
//     its pipeline, the countdowns of what it is working on included,
//     stands still), counted as stall_out.
//  2. Accept: if not frozen, not busy (the previous token's busy-until has
//     passed: the initiation interval, or the rasterizer's line) and fewer
//     than out_buffer results are valid and waiting, it takes the FIFO's
//     head and calls the work function at this edge's time. The work
//     returns its busy-until time and the results it emitted with their
//     ready times; both become cycle counts of this clock, rounded up.
//     With ii < latency, ceil(latency / ii) items are in flight at once.
//  3. Counts: busy cycles (the busy-until span of every accepted token, at
//     the accept), stall_in (idle, FIFO empty), stall_out (frozen, or a
//     token waiting while the output buffer is full).
#pragma once

#include <algorithm>
#include <cstdint>
#include <deque>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "gfx/pipeline/cycle_scheduler.h"
#include "gfx/pipeline/trace_recorder.h"

namespace gfx::pipeline {

// Where the cycle model's activity goes besides the counters: a Chrome trace
// (time units to microseconds: us_per_unit).
struct CycleTrace {
  TraceRecorder* recorder = nullptr;
  double us_per_unit = 1e-6;
  double us(std::uint64_t t) const { return static_cast<double>(t) * us_per_unit; }
};

template <class T>
class CycleFifo {
 public:
  // Plain values that follow the FIFO each cycle, for sc_trace (VCD).
  struct Probe {
    unsigned level = 0;
    bool ready = true;  // pix_ready = not almost_full
  };

  CycleFifo(std::string name, unsigned depth, unsigned almost_full)
      : name_(std::move(name)), depth_(std::max(1u, depth)), almost_full_(std::max(1u, std::min(almost_full, depth_))),
        ring_(depth_) {
    probe_.ready = ready();
  }

  const std::string& name() const { return name_; }
  unsigned depth() const { return depth_; }
  unsigned almost_full() const { return almost_full_; }
  std::size_t level() const { return size_; }
  bool empty() const { return size_ == 0; }
  bool ready() const { return size_ < almost_full_; }
  const T& front() const { return ring_[head_]; }
  std::uint64_t max_level() const { return max_level_; }
  std::uint64_t pushes() const { return pushes_; }
  const Probe& probe() const { return probe_; }

  void connect(Clocked* producer, Clocked* consumer) {
    producer_ = producer;
    consumer_ = consumer;
  }
  void trace_to(const CycleTrace& trace, int tid) {
    trace_ = trace;
    tid_ = tid;
    if (trace_.recorder) trace_.recorder->fifo_level(tid_, 0.0, 0);
  }

  // At time t, by the producer (only while ready()).
  void push(T v, std::uint64_t t) {
    if (size_ >= depth_) throw std::logic_error(name_ + ": push into a full FIFO");
    ring_[(head_ + size_) % depth_] = std::move(v);
    ++size_;
    ++pushes_;
    max_level_ = std::max<std::uint64_t>(max_level_, size_);
    changed(t);
    if (consumer_) consumer_->wake_after(t);
  }
  // At time t, by the consumer.
  T pop(std::uint64_t t) {
    if (size_ == 0) throw std::logic_error(name_ + ": pop from an empty FIFO");
    T v = std::move(ring_[head_]);
    head_ = (head_ + 1) % depth_;
    --size_;
    changed(t);
    if (producer_) producer_->wake_at_or_after(t);
    return v;
  }

 private:
  void changed(std::uint64_t t) {
    probe_.level = static_cast<unsigned>(size_);
    probe_.ready = ready();
    if (trace_.recorder) trace_.recorder->fifo_level(tid_, trace_.us(t), size_);
  }

  std::string name_;
  unsigned depth_, almost_full_;
  std::vector<T> ring_;
  std::size_t head_ = 0, size_ = 0;
  std::uint64_t max_level_ = 0, pushes_ = 0;
  Clocked* producer_ = nullptr;
  Clocked* consumer_ = nullptr;
  Probe probe_;
  CycleTrace trace_;
  int tid_ = 0;
};

struct CycleCounters {
  std::uint64_t accepted = 0;  // tokens taken from the FIFO
  std::uint64_t sent = 0;      // results passed on
  std::uint64_t busy_cycles = 0;
  std::uint64_t stall_in_cycles = 0;
  std::uint64_t stall_out_cycles = 0;
  std::uint64_t first_accept_cycle = kNever;
  // One past the last busy cycle, or the last cycle a result left: the
  // stage is done with everything it accepted from then on.
  std::uint64_t done_cycle = 0;
};

template <class InTok, class OutTok>
class CycleStage final : public Clocked {
 public:
  // The stage's work on a token accepted at `start`: append what it emits
  // to `emitted`, return the time it is busy until.
  using Work = std::function<std::uint64_t(const InTok& token, std::uint64_t start, std::vector<OutTok>& emitted)>;
  using ReadyOf = std::function<std::uint64_t(const OutTok&)>;  // an emitted token's ready time
  using KindOf = std::function<const char*(const InTok&)>;      // trace label of a token

  struct Probe {
    bool valid = false;  // a result is valid at the output register
    bool busy = false;   // working on a token, not frozen (the cycles it is high are busy_cycles)
    bool stall_out = false;
  };

  // out == nullptr: the last stage (its results, if any, leave at once).
  CycleStage(std::string name, std::uint64_t period, CycleFifo<InTok>& in, CycleFifo<OutTok>* out, Work work,
             ReadyOf ready_of, unsigned out_buffer = 2)
      : Clocked(std::move(name), period), in_(in), out_(out), work_(std::move(work)), ready_of_(std::move(ready_of)),
        out_buffer_(std::max(1u, out_buffer)) {}

  const CycleCounters& counters() const { return c_; }
  const Probe& probe() const { return probe_; }
  CycleFifo<InTok>& input() { return in_; }
  bool idle_now() const { return outq_.empty() && in_.empty() && !probe_.busy; }

  void trace_to(const CycleTrace& trace, int tid, KindOf kind_of) {
    trace_ = trace;
    tid_ = tid;
    kind_of_ = std::move(kind_of);
  }

 protected:
  std::uint64_t tick(std::uint64_t n) override {
    const std::uint64_t t = time_of(n);
    const std::uint64_t p = n - frozen_;  // pipeline time: stands still while frozen

    // 1. The output register.
    bool blocked = false;
    probe_.valid = !outq_.empty() && outq_.front().ready_p <= p;
    if (probe_.valid) {
      if (out_ == nullptr || out_->ready()) {
        if (out_) out_->push(std::move(outq_.front().token), t);
        outq_.pop_front();
        ++c_.sent;
        c_.done_cycle = std::max(c_.done_cycle, n);
      } else {
        blocked = true;
      }
    }

    // 2. Accept.
    const bool was_busy = p < busy_until_p_;
    bool accepted = false;
    if (!blocked && !was_busy && !in_.empty() && valid_waiting(p) < out_buffer_) {
      const InTok token = in_.pop(t);
      emitted_.clear();
      const std::uint64_t until = work_(token, t, emitted_);
      const std::uint64_t span = cycles_after(t, until);
      busy_until_p_ = p + span;
      c_.busy_cycles += span;
      ++c_.accepted;
      if (c_.first_accept_cycle == kNever) c_.first_accept_cycle = n;
      c_.done_cycle = std::max(c_.done_cycle, n + span);
      for (OutTok& o : emitted_) {
        std::uint64_t ready_p = p + cycles_after(t, ready_of_(o));
        if (!outq_.empty()) ready_p = std::max(ready_p, outq_.back().ready_p);  // results leave in order
        outq_.push_back({std::move(o), ready_p});
      }
      accepted = true;
      if (trace_.recorder && span > 0)
        trace_.recorder->busy(tid_, kind_of_ ? kind_of_(token) : "item", trace_.us(t), trace_.us(span * period()),
                              span);
    }

    // 3. What this cycle was.
    if (blocked) {
      if (!frozen_now_) {
        stall_start_ = t;
        stall_start_count_ = c_.stall_out_cycles;
      }
      ++frozen_;
      ++c_.stall_out_cycles;
    } else {
      if (frozen_now_) close_stall(t);
      if (!accepted && !was_busy) {
        if (in_.empty()) ++c_.stall_in_cycles;
        else ++c_.stall_out_cycles;  // a token waits: the output buffer is full
      }
    }
    frozen_now_ = blocked;
    probe_.stall_out = blocked;

    // The next cycle it must see, and what the cycles until then are.
    const std::uint64_t p1 = blocked ? p : p + 1;  // pipeline time at n + 1
    // busy: working on a token this cycle; a frozen stage is not (it is
    // stalled), so the cycles busy is high add up to busy_cycles.
    probe_.busy = !blocked && busy_until_p_ > p;
    if (blocked) {
      held_ = Held::stall_out;
      return kNever;  // until the next stage pops
    }
    std::uint64_t next = kNever;
    if (busy_until_p_ > p1) next = n + 1 + (busy_until_p_ - p1);
    else if (!in_.empty()) next = n + 1;
    if (!outq_.empty()) {
      const std::uint64_t r = outq_.front().ready_p;
      next = std::min(next, r <= p1 ? n + 1 : n + 1 + (r - p1));
    }
    held_ = busy_until_p_ > p1 ? Held::busy : (in_.empty() ? Held::stall_in : Held::busy);
    return next;
  }

  void idle(std::uint64_t from, std::uint64_t to) override {
    const std::uint64_t k = to - from;
    switch (held_) {
      case Held::stall_out:
        frozen_ += k;
        c_.stall_out_cycles += k;
        break;
      case Held::stall_in: c_.stall_in_cycles += k; break;
      case Held::busy: break;  // counted at the accept
    }
  }

 public:
  // The end of the run: an open stall interval goes to the trace.
  void close_trace(std::uint64_t end_time) {
    if (frozen_now_) close_stall(end_time);
  }

 private:
  enum class Held : std::uint8_t { busy, stall_in, stall_out };
  struct Slot {
    OutTok token;
    std::uint64_t ready_p;  // pipeline cycle it is valid from
  };

  std::uint64_t cycles_after(std::uint64_t start, std::uint64_t t) const {
    return t > start ? (t - start + period() - 1) / period() : 0;
  }
  unsigned valid_waiting(std::uint64_t p) const {
    unsigned k = 0;
    for (auto it = outq_.begin(); it != outq_.end() && it->ready_p <= p && k < out_buffer_; ++it) ++k;
    return k;
  }
  void close_stall(std::uint64_t t) {
    if (trace_.recorder && t > stall_start_)
      trace_.recorder->stall_out(tid_, trace_.us(stall_start_), trace_.us(t - stall_start_),
                                 c_.stall_out_cycles - stall_start_count_);
    frozen_now_ = false;
  }

  CycleFifo<InTok>& in_;
  CycleFifo<OutTok>* out_;
  Work work_;
  ReadyOf ready_of_;
  unsigned out_buffer_;
  std::deque<Slot> outq_;
  std::vector<OutTok> emitted_;
  std::uint64_t frozen_ = 0;        // cycles frozen so far: pipeline time = cycle - frozen_
  std::uint64_t busy_until_p_ = 0;  // pipeline cycle the stage is free again
  bool frozen_now_ = false;
  Held held_ = Held::stall_in;
  CycleCounters c_;
  Probe probe_;
  CycleTrace trace_;
  int tid_ = 0;
  KindOf kind_of_;
  std::uint64_t stall_start_ = 0, stall_start_count_ = 0;
};

// The master upstream of the first FIFO: pushes one token at a time at the
// FIFO's clock, at the first edge after it is posted at which the FIFO is
// ready (a bus write that stalls while pix_ready is low), or, fed by a
// generator, a token at every edge the FIFO is ready (back to back).
template <class Tok>
class CycleSource final : public Clocked {
 public:
  CycleSource(std::string name, std::uint64_t period, CycleFifo<Tok>& fifo)
      : Clocked(std::move(name), period), fifo_(fifo) {}

  // Called at the time a token was pushed.
  std::function<void(std::uint64_t t)> on_pushed;

  bool pending() const { return has_; }
  const bool& pending_flag() const { return has_; }  // pix_valid, for sc_trace
  // One token, offered from the first edge after time t on.
  void post(Tok tok, std::uint64_t t) {
    if (has_) throw std::logic_error(name() + ": a token is still waiting");
    tok_ = std::move(tok);
    has_ = true;
    offer_from_ = std::max(edge_after(t), first_open_cycle());
    wake(offer_from_);
  }
  // Back to back from cycle 0: generator gives the next token (false: none left).
  void feed(std::function<bool(Tok&)> generator) {
    generator_ = std::move(generator);
    wake(0);
  }
  std::uint64_t pushed() const { return pushed_; }
  // Cycles a token waited for pix_ready.
  std::uint64_t stall_cycles() const { return stall_cycles_; }

 protected:
  std::uint64_t tick(std::uint64_t n) override {
    const std::uint64_t t = time_of(n);
    if (!has_ && generator_) has_ = generator_(tok_);
    waiting_ = false;
    if (!has_) return kNever;
    if (n < offer_from_) return offer_from_;  // evaluated every edge: not offered yet
    if (!fifo_.ready()) {
      ++stall_cycles_;
      waiting_ = true;
      return kNever;  // until the FIFO pops
    }
    fifo_.push(std::move(tok_), t);
    has_ = false;
    ++pushed_;
    if (on_pushed) on_pushed(t);
    return generator_ ? n + 1 : kNever;
  }
  void idle(std::uint64_t from, std::uint64_t to) override {
    if (waiting_) stall_cycles_ += to - from;
  }

 private:
  CycleFifo<Tok>& fifo_;
  Tok tok_{};
  bool has_ = false;
  bool waiting_ = false;
  std::uint64_t offer_from_ = 0;  // the first edge a posted token is offered at
  std::function<bool(Tok&)> generator_;
  std::uint64_t pushed_ = 0, stall_cycles_ = 0;
};

}  // namespace gfx::pipeline
