// SPDX-License-Identifier: Apache-2.0
// Fidelity lt: the pipeline in the timestamp algebra, carried depth first.
// The same algebra as stamp_chain.h (which at also runs, with a gated
// rasterizer and an observer), for each stage and each token in order:
//
//   take  = max(free, put)        the stage takes the token off its FIFO
//   start = max(stamp, free)      its work starts (stall_in before)
//   free  = busy_until            the module's work says (StageModule::process)
//   put   = max(free, room)       each result enters the next FIFO once the
//                                 consumer took the token almost_full before it
//                                 (the stage is held meanwhile: stall_out)
//   stamp = max(ready, put)
//
// At lt no stage is gated, so every token can go down the whole chain before
// the next one enters: each result a stage emits is put and then taken and
// worked on by the next stage at once, before the stage's next result is
// put. The take that makes room for a put is then always known (the FIFO
// before it is empty by the time), and the values are those of any other
// order the equations allow: each stage still works on its tokens in their
// order, and what a stage does touches only its own state. So a FIFO here is
// a ring of take times, not a queue of tokens, and a token is never copied
// between stages: the results a stage emitted are handed down from its own
// buffer. An item whose result the stage prepared (the input converters and
// the matrix units, from the batch's look-ahead) is taken without calling
// the stage's work (StageModule::take_prepared).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include <systemc>

#include "gfx/pipeline/fabric.h"
#include "gfx/pipeline/stamp_chain.h"

namespace gfx::pipeline {

// One stage and the FIFO into it.
template <class In, class Out>
class LtStage {
  using sc_time = sc_core::sc_time;

 public:
  explicit LtStage(StageModule<In, Out>* m)
      : module(m), cap_(std::max(1u, m->timing().params().almost_full)), mask_(ring_slots(cap_) - 1),
        takes_(mask_ + 1, sc_core::SC_ZERO_TIME), window_(cap_ + 2),
        starts_(ring_slots(window_), sc_core::SC_ZERO_TIME) {}

  StageModule<In, Out>* module;

  unsigned capacity() const { return static_cast<unsigned>(cap_); }
  // The earliest time the next token may enter the FIFO: once the token
  // `capacity` before it was taken (every earlier token was).
  const sc_time& room() const { return taken_ < cap_ ? sc_core::SC_ZERO_TIME : takes_[(taken_ - cap_) & mask_]; }

  // The results of the token worked on last: the module's buffer, or the
  // stage's own token for an item the module prepared (take_prepared);
  // valid until the stage's next token. A pointer and a count rather than a
  // one-token vector as StampStage has: a vector's size() divides by the
  // token's size, and this is every token at every stage (8.8 M
  // instructions of the sphere at lt in float18).
  struct Results {
    Token<Out>* first;
    std::size_t count;
    Token<Out>* begin() const { return first; }
    Token<Out>* end() const { return first + count; }
  };

  // The stage takes `tok` (put into its FIFO at `put`) and works on it;
  // returns its results. `free()` is then when it can put the first of
  // them. Inline: every token at every stage comes through here.
  __attribute__((always_inline)) Results work(const Token<In>& tok, const sc_time& put) {
    takes_[taken_++ & mask_] = std::max(free_, put);
    const sc_time start = std::max(tok.t, free_);
    if (start > free_) stall_in_ += start - free_;
    // Tokens that arrived before this one and had not started by its
    // arrival (starts and arrivals both grow: a sliding window).
    const std::uint64_t mask = starts_.size() - 1, started = started_;
    std::uint64_t oldest = oldest_;
    while (oldest < started && starts_[oldest & mask] <= tok.t) ++oldest;
    if (started - oldest > window_ - 2) oldest = started - (window_ - 2);
    oldest_ = oldest;
    if (started - oldest + 1 > max_occupancy_) max_occupancy_ = started - oldest + 1;
    starts_[started & mask] = start;
    started_ = started + 1;
    sc_time until;
    Results out{&one_, 1};
    if (tok.kind != TokenKind::item || !module->take_prepared(tok, start, one_, until)) {
      Batch<Out>& b = module->process_in_place(tok, start, until);
      out = Results{b.data(), b.size()};
    }
    busy_ += until - start;
    free_ = until;
    return out;
  }

  // One of its results enters the next stage's FIFO (room: next.room()):
  // the stage is held until there is room; returns the put time and
  // stamps the result.
  const sc_time& put(Token<Out>& e, const sc_time& room) {
    if (room > free_) {
      stall_out_ += room - free_;
      free_ = room;
    }
    if (free_ > e.t) e.t = free_;
    return free_;
  }

  void publish() { publish_stage_counters(module->timing(), busy_, stall_in_, stall_out_, max_occupancy_); }

 private:
  Token<Out> one_;              // the result of a prepared item
  std::uint64_t cap_, mask_;    // mask_ + 1 slots
  std::vector<sc_time> takes_;  // ring of the latest take times
  std::uint64_t taken_ = 0;     // tokens taken so far
  sc_time free_ = sc_core::SC_ZERO_TIME;
  sc_time busy_ = sc_core::SC_ZERO_TIME, stall_in_ = sc_core::SC_ZERO_TIME, stall_out_ = sc_core::SC_ZERO_TIME;
  std::uint64_t window_;                  // the latest starts that count (FIFO occupancy)
  std::vector<sc_time> starts_;           // ring of them (a power of two slots)
  std::uint64_t started_ = 0, oldest_ = 0, max_occupancy_ = 0;
};

// The whole chain: input, the units, float to integer, the rasterizer.
template <class T>
class LtChain {
  using Vtx = Vertex<T>;
  using sc_time = sc_core::sc_time;

 public:
  explicit LtChain(const StageChain<T>& chain)
      : input(chain.input), float_to_int(chain.float_to_int), rasterizer(chain.rasterizer) {
    units.reserve(chain.units.size());
    for (auto* u : chain.units) units.emplace_back(u);
    n_units_ = units.size();
  }

  LtStage<HostVertex, Vtx> input;
  std::vector<LtStage<Vtx, Vtx>> units;
  LtStage<Vtx, ScreenLine> float_to_int;
  LtStage<ScreenLine, int> rasterizer;

  // The CPU's write, stamped with the time it entered the input FIFO (once
  // input.room() allowed), through the whole chain.
  void enter(const Token<HostVertex>& tok) {
    for (Token<Vtx>& e : input.work(tok, tok.t)) {
      const sc_time put = input.put(e, room_after(0));
      to_unit(0, e, put);
    }
  }

  void publish() {
    input.publish();
    for (auto& u : units) u.publish();
    float_to_int.publish();
    rasterizer.publish();
  }

 private:
  // The room in the FIFO into units[k] (float to integer's after the last).
  const sc_time& room_after(std::size_t k) const { return k < n_units_ ? units[k].room() : float_to_int.room(); }

  // Down the units from units[k]: a stage's one result goes on in the loop,
  // each of several (or none) down the rest of the chain in turn.
  void to_unit(std::size_t k, const Token<Vtx>& tok, const sc_time& put) {
    const Token<Vtx>* cur = &tok;
    sc_time p = put;
    for (; k < n_units_; ++k) {
      LtStage<Vtx, Vtx>& u = units[k];
      const auto out = u.work(*cur, p);
      if (out.count != 1) {
        for (Token<Vtx>& e : out) {
          const sc_time q = u.put(e, room_after(k + 1));
          to_unit(k + 1, e, q);
        }
        return;
      }
      p = u.put(*out.first, room_after(k + 1));
      cur = out.first;
    }
    to_float_to_int(*cur, p);
  }

  void to_float_to_int(const Token<Vtx>& tok, const sc_time& put) {
    for (Token<ScreenLine>& e : float_to_int.work(tok, put)) {
      const sc_time p = float_to_int.put(e, rasterizer.room());
      rasterizer.work(e, p);  // its results (none but markers) go nowhere
    }
  }

  std::size_t n_units_ = 0;  // units.size(), which divides by a stage's size
};

}  // namespace gfx::pipeline
