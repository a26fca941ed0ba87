// SPDX-License-Identifier: Apache-2.0
// The pipeline in the timestamp algebra, in plain C++ (no process, no wait):
// what the lt and at fabrics compute. Each stage, for each token in order:
//
//   take  = max(free, put)        the stage takes the token off its FIFO
//   start = max(stamp, free)      its work starts (stall_in before)
//   free  = busy_until            the module's work says (StageModule::process)
//   put   = max(free, room)       each result enters the next FIFO once the
//                                 consumer took the token almost_full before it
//                                 (the stage is held meanwhile: stall_out)
//   stamp = max(ready, put)
//
// which is what a thread per stage on bounded FIFOs computes (a full FIFO
// blocks the producer; pix_ready = not almost_full). A stage moves when it
// can: its pending results go out while the next FIFO's room is known, and
// it takes its next token once they are out. advance() steps the stages
// that may move, downstream first, until none can; the last stage may be
// gated (at: it starts a token only when simulated time has reached the
// start, so its ZBT requests are made at their time).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include <systemc>

#include "gfx/pipeline/fabric.h"

namespace gfx::pipeline {

// A stage's counters from the times it kept in the stamps (StampStage here,
// LtStage in lt_chain.h): busy, stalled for input, held on output, and the
// most tokens its FIFO held.
inline void publish_stage_counters(StageTiming& t, const sc_core::sc_time& busy, const sc_core::sc_time& stall_in,
                                   const sc_core::sc_time& stall_out, std::uint64_t max_occupancy) {
  t.counters.busy_cycles = t.to_cycles(busy);
  t.counters.stall_in_cycles = t.to_cycles(stall_in);
  t.counters.stall_out_cycles = t.to_cycles(stall_out);
  t.counters.max_fifo_occupancy = max_occupancy;
}

// The first edge of a clock of `period` strictly after t: a CPU write whose
// bus access ends at t is taken by the input FIFO there at the earliest
// (the bus crosses into the input's clock; cycle_stage.h's CycleSource).
inline sc_core::sc_time edge_after(const sc_core::sc_time& t, const sc_core::sc_time& period) {
  return t - t % period + period;  // inline, where sc_time::from_value is the kernel's call
}

// The storage of a ring of at least n slots: a power of two, so that a slot
// is an index masked, not divided.
inline std::uint64_t ring_slots(std::uint64_t n) {
  std::uint64_t r = 1;
  while (r < n) r *= 2;
  return r;
}

// The FIFO into a stage: put and take times of the tokens still in it or
// taken lately (token n + capacity cannot be put before n is taken, so a
// ring of `capacity` slots or more is enough).
class StampLink {
 public:
  explicit StampLink(unsigned capacity)
      : cap_(std::max(1u, capacity)), mask_(ring_slots(cap_) - 1), put_(mask_ + 1, sc_core::SC_ZERO_TIME),
        taken_(mask_ + 1, sc_core::SC_ZERO_TIME) {}

  unsigned capacity() const { return static_cast<unsigned>(cap_); }
  std::uint64_t produced() const { return produced_; }
  std::uint64_t consumed() const { return consumed_; }
  // Producer: the consumer has taken the token that makes room for the next.
  bool room_known() const { return produced_ < cap_ || consumed_ > produced_ - cap_; }
  // Producer: the earliest time the next token may enter (room_known()).
  sc_core::sc_time room() const {
    return produced_ < cap_ ? sc_core::SC_ZERO_TIME : taken_[(produced_ - cap_) & mask_];
  }
  void put(const sc_core::sc_time& t) { put_[produced_++ & mask_] = t; }
  // Consumer: takes its next token when free from `free`; returns the take time.
  sc_core::sc_time take(const sc_core::sc_time& free) {
    const std::uint64_t k = consumed_++ & mask_;
    taken_[k] = std::max(free, put_[k]);
    return taken_[k];
  }
  // Tokens in the FIFO at time t: put by t and not taken by t.
  unsigned level_at(const sc_core::sc_time& t) const {
    unsigned n = 0;
    for (std::uint64_t k = produced_ > cap_ ? produced_ - cap_ : 0; k < produced_; ++k)
      if (put_[k & mask_] <= t && (k >= consumed_ || taken_[k & mask_] > t)) ++n;
    return n;
  }

 private:
  std::uint64_t cap_, mask_;  // mask_ + 1 slots
  std::vector<sc_core::sc_time> put_, taken_;
  std::uint64_t produced_ = 0, consumed_ = 0;
};

// A stage's input queue: the tokens put into its FIFO and not taken yet (at
// most the FIFO's capacity, so a fixed ring).
template <class Tok>
class TokenRing {
 public:
  explicit TokenRing(std::size_t capacity) : buf_(ring_slots(capacity)), mask_(buf_.size() - 1) {}
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  Tok& front() { return buf_[head_]; }
  const Tok& front() const { return buf_[head_]; }
  Tok& operator[](std::size_t k) { return buf_[(head_ + k) & mask_]; }
  // Inline (a token goes through here at every stage): the slot count is
  // kept as a mask, not worked out from the vector's size (a division by
  // the token's size).
  __attribute__((always_inline)) void push_back(Tok&& t) {
    if (size_ > mask_) grow();
    buf_[(head_ + size_++) & mask_] = std::move(t);
  }
  void pop_front() {
    head_ = (head_ + 1) & mask_;
    --size_;
  }

 private:
  __attribute__((noinline)) void grow() {
    std::vector<Tok> b(buf_.size() * 2);
    for (std::size_t k = 0; k < size_; ++k) b[k] = std::move(buf_[(head_ + k) & mask_]);
    buf_.swap(b);
    mask_ = buf_.size() - 1;
    head_ = 0;
  }
  std::vector<Tok> buf_;  // a power of two slots
  std::size_t mask_;      // buf_.size() - 1
  std::size_t head_ = 0, size_ = 0;
};

// Where a stage reports what it did in time (the fabric's trace, if any).
struct StampObserver {
  virtual ~StampObserver() = default;
  virtual void busy(std::size_t stage, const char* what, const sc_core::sc_time& start, const sc_core::sc_time& until) = 0;
  virtual void stall_out(std::size_t stage, const sc_core::sc_time& from, const sc_core::sc_time& to) = 0;
  virtual void put(std::size_t fifo, const sc_core::sc_time& t) = 0;
  virtual void taken(std::size_t fifo, const sc_core::sc_time& t) = 0;
};

// One stage in the algebra. Counters are kept in time and become the
// stage's cycles in publish().
template <class In, class Out>
class StampStage {
 public:
  StampStage(StageModule<In, Out>* m, std::size_t index)
      : module(m), in(m->timing().params().almost_full), queue(in.capacity() + 1), index_(index),
        window_(in.capacity() + 2), starts_(ring_slots(window_), sc_core::SC_ZERO_TIME) {}

  StageModule<In, Out>* module;
  StampLink in;               // the FIFO into this stage
  TokenRing<Token<In>> queue;  // put into it, not taken yet
  // The module works its queued items out ahead (look_ahead.h) whenever it
  // is to take one it has not seen: the items waiting in its FIFO, in the
  // batch kernels, instead of one by one (the matrix units:
  // StageModule::prepares_in_batch).
  bool looks_ahead = false;

  bool idle() const { return queue.empty() && next_out_ == out_count_; }
  // The start the next queued token would have.
  sc_core::sc_time next_start() const { return std::max(queue.front().t, free_); }

  // What step() did, for the stages next to it: it took a token (the stage
  // before may have room now) or put one into the next stage's empty queue
  // (the next stage may have work now).
  enum Moved : unsigned { took = 1, fed_next = 2 };

  // Moves what it can (see the file comment); `gate(start)`: may the stage
  // start its next token at `start` now? Returns what moved (Moved bits).
  template <class Down, class Gate>
  unsigned step(StampLink* next_link, TokenRing<Token<Down>>* next_queue, StampObserver* obs, Gate&& gate) {
    unsigned moved = 0;
    for (;;) {
      while (next_out_ < out_count_) {
        Token<Out>& e = (*out_)[next_out_];
        if (next_link) {
          if (!next_link->room_known()) return moved;
          const sc_core::sc_time room = next_link->room();
          if (room > free_) {
            if (obs) obs->stall_out(index_, free_, room);
            stall_out_ += room - free_;
            free_ = room;
          }
          e.t = std::max(e.t, free_);
          next_link->put(free_);
          if (obs) obs->put(index_ + 1, free_);
          if (next_queue->empty()) moved |= fed_next;
          next_queue->push_back(std::move(e));
        }
        ++next_out_;
      }
      if (queue.empty()) return moved;
      const sc_core::sc_time start = next_start();
      if (!gate(start)) return moved;
      if (looks_ahead && ahead_in_queue_ == 0) look_ahead();
      carry(queue.front(), start, obs);
      queue.pop_front();
      if (ahead_in_queue_ > 0) --ahead_in_queue_;
      moved |= took;
    }
  }

  void publish() { publish_stage_counters(module->timing(), busy_, stall_in_, stall_out_, max_occupancy_); }

 private:
  // The queue's items, numbered from 0 in order (Token::seq: how the module
  // finds what it prepared), to the module's look-ahead.
  void look_ahead() {
    ahead_in_.clear();
    for (std::size_t k = 0; k < queue.size(); ++k) {
      Token<In>& tok = queue[k];
      if (tok.kind != TokenKind::item) continue;
      tok.seq = static_cast<std::uint32_t>(ahead_in_.size());
      ahead_in_.push_back(tok.item);
    }
    module->look_ahead(ahead_in_.data(), ahead_in_.size(), nullptr);  // no stage after uses a guess
    ahead_in_queue_ = queue.size();
  }

  void carry(const Token<In>& tok, const sc_core::sc_time& start, StampObserver* obs) {
    const sc_core::sc_time taken = in.take(free_);
    if (obs) obs->taken(index_, taken);
    if (start > free_) stall_in_ += start - free_;
    // Tokens that arrived before this one and had not started by its
    // arrival (starts and arrivals both grow: a sliding window).
    const std::uint64_t mask = starts_.size() - 1;
    while (oldest_ < started_ && starts_[oldest_ & mask] <= tok.t) ++oldest_;
    if (started_ - oldest_ > window_ - 2) oldest_ = started_ - (window_ - 2);
    max_occupancy_ = std::max<std::uint64_t>(max_occupancy_, started_ - oldest_ + 1);
    starts_[started_++ & mask] = start;
    sc_core::sc_time until;
    if (tok.kind == TokenKind::item && module->take_prepared(tok, start, one_.front(), until)) {
      out_ = &one_;
    } else {
      out_ = &module->process_in_place(tok, start, until);
    }
    next_out_ = 0;
    out_count_ = out_->size();
    if (obs && until > start) obs->busy(index_, token_kind_name(tok.kind), start, until);
    busy_ += until - start;
    free_ = until;
  }

  std::size_t index_;  // in the chain (its FIFO's index too)
  sc_core::sc_time free_ = sc_core::SC_ZERO_TIME;
  sc_core::sc_time busy_ = sc_core::SC_ZERO_TIME, stall_in_ = sc_core::SC_ZERO_TIME,
                   stall_out_ = sc_core::SC_ZERO_TIME;
  std::uint64_t window_;                  // the latest starts that count (FIFO occupancy)
  std::vector<sc_core::sc_time> starts_;  // ring of them (a power of two slots)
  std::uint64_t started_ = 0, oldest_ = 0, max_occupancy_ = 0;
  // The results of the token taken last: the module's own buffer, which
  // stays while they go out (the module gets no token before), or one_ for
  // an item the module prepared (StageModule::take_prepared).
  Batch<Out>* out_ = nullptr;
  Batch<Out> one_ = Batch<Out>(1);
  std::size_t next_out_ = 0, out_count_ = 0;  // out_count_: out_->size()
  std::vector<In> ahead_in_;        // the queue's items, to look ahead
  std::size_t ahead_in_queue_ = 0;  // tokens at the queue's front looked ahead
};

// The whole chain: input, the units, float to integer, the rasterizer.
template <class T>
class StampChain {
  using Vtx = Vertex<T>;

 public:
  explicit StampChain(const StageChain<T>& chain)
      : input(chain.input, 0), float_to_int(chain.float_to_int, chain.units.size() + 1),
        rasterizer(chain.rasterizer, chain.units.size() + 2) {
    sc_assert(chain.units.size() + 3 <= 64);  // a bit each in dirty_
    for (std::size_t k = 0; k < chain.units.size(); ++k) units.emplace_back(chain.units[k], k + 1);
    input.looks_ahead = chain.input->prepares_in_batch();
    for (auto& u : units) u.looks_ahead = u.module->prepares_in_batch();
  }

  StampStage<HostVertex, Vtx> input;
  std::vector<StampStage<Vtx, Vtx>> units;
  StampStage<Vtx, ScreenLine> float_to_int;
  StampStage<ScreenLine, int> rasterizer;
  StampObserver* observer = nullptr;

  // The CPU's write (stamped with the time it entered, put into the input's
  // link already).
  void enter(Token<HostVertex> tok) {
    if (input.queue.empty()) dirty_ |= 1u;
    input.queue.push_back(std::move(tok));
  }

  // Every stage moves as far as it can, the rasterizer only where `gate`
  // lets it start. A stage can move only once something next to it did (it
  // was fed a token into its empty queue, or the stage after it took one,
  // which may make the room its results wait for) or, the rasterizer, once
  // time reaches its next start: so only those are stepped (`dirty_`), the
  // furthest downstream first, so that the room a take makes is used by
  // the stage before it at once, up the whole chain (at, the chain is
  // back-pressured by the gated rasterizer: each of its starts frees a slot
  // that every stage before it moves into). `retry_gated`: step the
  // rasterizer too (its gate may open now). The stamps do not depend on
  // the order, only on what is known. Returns whether the input took a
  // token (a CPU write waiting for room in its FIFO may go on).
  template <class Gate>
  bool advance(Gate&& gate, bool retry_gated = true) {
    const std::size_t last = units.size() + 2;
    if (retry_gated) dirty_ |= std::uint64_t{1} << last;
    bool input_took = false;
    while (dirty_ != 0) {
      const std::size_t s = 63 - static_cast<std::size_t>(__builtin_clzll(dirty_));
      dirty_ &= ~(std::uint64_t{1} << s);
      const unsigned m = step_stage(s, gate);
      if (m & Moved::took) {
        if (s == 0) {
          input_took = true;
        } else {
          dirty_ |= std::uint64_t{1} << (s - 1);
        }
      }
      if (m & Moved::fed_next) dirty_ |= std::uint64_t{1} << (s + 1);
    }
    return input_took;
  }

  void publish() {
    input.publish();
    for (auto& u : units) u.publish();
    float_to_int.publish();
    rasterizer.publish();
  }

 private:
  using Moved = typename StampStage<Vtx, Vtx>::Moved;

  // Stage s of the chain: 0 the input, 1 to units.size() the units, then
  // float to integer and the rasterizer.
  template <class Gate>
  unsigned step_stage(std::size_t s, Gate& gate) {
    const auto always = [](const sc_core::sc_time&) { return true; };
    const std::size_t n = units.size();
    if (s == n + 2) return rasterizer.template step<int>(nullptr, nullptr, observer, gate);
    if (s == n + 1) return float_to_int.step(&rasterizer.in, &rasterizer.queue, observer, always);
    if (s == 0) {
      if (n == 0) return input.step(&float_to_int.in, &float_to_int.queue, observer, always);
      return input.step(&units[0].in, &units[0].queue, observer, always);
    }
    if (s == n) return units[s - 1].step(&float_to_int.in, &float_to_int.queue, observer, always);
    return units[s - 1].step(&units[s].in, &units[s].queue, observer, always);
  }

  std::uint64_t dirty_ = 0;  // the stages to step (bit s: stage s)
};

}  // namespace gfx::pipeline
