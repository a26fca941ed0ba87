// SPDX-License-Identifier: Apache-2.0
// What every pipeline stage module shares: the stage's work on one token
// (on_item / on_frame_start / on_frame_end / on_fence, written once for
// every level), called through process() by the fabric that links the
// stages (fabric.h): the lt and at fabrics in the timestamp algebra
// (stamp_chain.h), the cycle fabric's clocked driver on the cycle the stage
// accepts a token (cycle_stage.h). The work emits results stamped with
// ready times and returns the time the stage is busy until.
//
// A module alone (its unit tests) can also run as a shell: an SC_THREAD
// that takes batches from a TLM FIFO bound to `in`, times them with its
// StageTiming (begin/end; at lt the stamp bounds of lt_link.h) and puts
// what it emitted into `out`. The thread does nothing when `in` is unbound.
#pragma once

#include <algorithm>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>

#include <systemc>
#include <tlm>

#include "gfx/pipeline/look_ahead.h"
#include "gfx/pipeline/lt_link.h"
#include "gfx/pipeline/stage_timing.h"
#include "gfx/pipeline/token.h"
#include "gfx/pipeline/trace_recorder.h"

namespace gfx::pipeline {

template <class In, class Out>
class StageModule : public sc_core::sc_module {
 public:
  // Bound by a fabric that runs the stage's thread (gfx/pipeline/fabric.h);
  // at `cycle` the clocked driver holds the FIFOs and the ports stay unbound.
  sc_core::sc_port<tlm::tlm_fifo_get_if<Batch<In>>, 1, sc_core::SC_ZERO_OR_MORE_BOUND> in;
  // The last stage (the rasterizer) writes the ZBT and has no output FIFO.
  sc_core::sc_port<tlm::tlm_fifo_put_if<Batch<Out>>, 1, sc_core::SC_ZERO_OR_MORE_BOUND> out;

  SC_HAS_PROCESS(StageModule);
  StageModule(sc_core::sc_module_name name, std::unique_ptr<StageTiming> timing)
      : sc_core::sc_module(name), in("in"), out("out"), timing_(std::move(timing)) {
    SC_THREAD(run);  // the shell, when a fabric (or a test bench) binds `in`
  }

  StageTiming& timing() { return *timing_; }
  const StageTiming& timing() const { return *timing_; }
  const StageCounters& counters() const { return timing_->counters; }

  // Fidelity cycle: the stage's work on one token it accepts at `start`.
  // What it emitted (stamped with ready times) is appended to `emitted`;
  // returns the time the stage is busy until (>= start).
  sc_core::sc_time process(const Token<In>& token, const sc_core::sc_time& start, Batch<Out>& emitted) {
    const sc_core::sc_time busy_until = token.kind == TokenKind::item ? item(token, start) : dispatch(token, start);
    if (emitted.empty()) {
      emitted.swap(pending_);
    } else {
      for (Token<Out>& t : pending_) emitted.push_back(std::move(t));
    }
    pending_.clear();
    return std::max(busy_until, start);
  }

  // Fidelity lt and at: process() without handing the results over: they
  // are the module's own buffer, valid until its next token. `busy_until`
  // as process() returns it.
  Batch<Out>& process_in_place(const Token<In>& token, const sc_core::sc_time& start, sc_core::sc_time& busy_until) {
    pending_.clear();
    const sc_core::sc_time until = token.kind == TokenKind::item ? item(token, start) : dispatch(token, start);
    busy_until = std::max(until, start);
    return pending_;
  }

  // Fidelity lt and at: an item whose result the stage prepared in
  // look_ahead() (set_prepared), taken without calling the stage's work:
  // the result, stamped, into `out` and the busy-until time, as
  // process_in_place() gives them. False, and nothing done, for an item not
  // prepared. Inline: the chains take most of the matrix units' items this
  // way.
  bool take_prepared(const Token<In>& token, const sc_core::sc_time& start, Token<Out>& out,
                     sc_core::sc_time& busy_until) {
    const Out* r = prepared_ != nullptr ? prepared_->find(token.item, token.seq, *prepared_flags_) : nullptr;
    if (r == nullptr) return false;
    ++timing_->counters.items_in;
    ++timing_->counters.items_out;
    seq_ = token.seq;
    out.kind = TokenKind::item;
    out.item = *r;
    out.t = start + prepared_ready_;
    out.seq = token.seq;
    if (out.t > last_ready_) last_ready_ = out.t;
    busy_until = start + prepared_busy_;
    return true;
  }

  // Fidelity lt, before a batch of the CPU's vertices is carried (at, for
  // the items waiting in the stage's FIFO, when prepares_in_batch()): what
  // the stage expects to emit for each of the n items in[k] (the batch's
  // vertex items as they reach it, in order) is written to out[k]
  // (look_ahead.h).
  // A stage whose work is a pure function of its item prepares exact
  // results and takes them when the items come; the default guesses that
  // the items pass unchanged (the clipper's endpoints of a line drawn
  // unclipped) and returns false where In and Out differ (no guess: the
  // stages after it get none). n = 0 forgets what was prepared. `index`:
  // the in[k] are the batch's distinct items, and CPU vertex seq is
  // in[index.slot[seq]] (look_ahead.h). `out` null: the stages after use
  // no guess (at), nothing is written to it.
  virtual bool look_ahead(const In* in, std::size_t n, Out* out, const LookAheadIndex& index = {}) {
    (void)index;
    if constexpr (std::is_same_v<In, Out>) {
      if (out) std::copy(in, in + n, out);
      return true;
    } else {
      (void)in, (void)n, (void)out;
      return false;
    }
  }

  // look_ahead prepares the exact results in a batch kernel, at a fraction
  // of the cost of working the items out one by one (the matrix units): at
  // looks ahead only at such a stage (lt looks ahead at every stage before
  // the first that has no guess, for the guesses the stages after use).
  virtual bool prepares_in_batch() const { return false; }

  // Fidelity lt: the bounds of the FIFO into this stage and of the one out
  // of it (lt_link.h); without them lt FIFOs are unbounded in time.
  void set_lt_in(std::shared_ptr<LtLink> link) { lt_in_ = std::move(link); }
  void set_lt_out(std::shared_ptr<LtLink> link) { lt_out_ = std::move(link); }

  // Fidelity at: record busy and stall intervals on `tid` of `recorder`
  // (vp run --trace). Null stops recording.
  void set_trace(TraceRecorder* recorder, int tid) {
    trace_ = recorder;
    trace_tid_ = tid;
  }

 protected:
  // The stage's work on one item, started at `start`. It emits results with
  // emit() and returns the time it is busy until (default: start + ii).
  virtual sc_core::sc_time on_item(const Token<In>& token, const sc_core::sc_time& start) = 0;
  // Frame markers: by default passed on, stamped after the stage's last item
  // (no earlier than the last result it emitted: with ii < latency, or the
  // divide's extra latency, a result is ready after the stage is free).
  virtual sc_core::sc_time on_frame_start(const Token<In>& token, const sc_core::sc_time& start) {
    forward_marker(token, start);
    return start;
  }
  virtual sc_core::sc_time on_frame_end(const Token<In>& token, const sc_core::sc_time& start) {
    forward_marker(token, start);
    return start;
  }

  // A fence is passed on like a frame marker (after the stage's last
  // result); a strip restart is passed on in order without ending the
  // transfer (the clipper overrides it and consumes it).
  virtual sc_core::sc_time on_fence(const Token<In>& token, const sc_core::sc_time& start) {
    forward_marker(token, start);
    return start;
  }
  virtual sc_core::sc_time on_strip_restart(const Token<In>& token, const sc_core::sc_time& start) {
    pending_.push_back(marker<Out>(token.kind, std::max(start, last_ready_)));
    return start;
  }

  // For take_prepared(), by a stage whose work on an item is one result
  // and nothing else (the input converters, the matrix units): the results
  // it prepared are found in `ahead` (their flags added to `flags`), one is
  // ready `ready_after` after the item's start and the stage is busy for
  // `busy_for` (>= 0). Valid until the next call; null: none.
  void set_prepared(const LookAhead<In, Out>* ahead, numeric::FloatFlags* flags, const sc_core::sc_time& ready_after,
                    const sc_core::sc_time& busy_for) {
    prepared_ = ahead;
    prepared_flags_ = flags;
    prepared_ready_ = ready_after;
    prepared_busy_ = busy_for;
  }

  sc_core::sc_time busy_ii(const sc_core::sc_time& start) const {
    return start + timing_->ii();
  }
  sc_core::sc_time ready_after_latency(const sc_core::sc_time& start) const {
    return start + timing_->latency();
  }

  void emit(const Out& item, const sc_core::sc_time& ready) {
    Token<Out>& t = pending_.emplace_back();  // made in place: a token is not small
    t.item = item;
    t.t = ready;
    t.seq = seq_;
    last_ready_ = std::max(last_ready_, ready);
    ++timing_->counters.items_out;
  }
  void forward_marker(const Token<In>& token, const sc_core::sc_time& t) {
    pending_.push_back(marker<Out>(token.kind, std::max(t, last_ready_), token.background_word));
    // Markers end a transfer, so a frame is never held back (bounded lt:
    // once the marker's put time is known, after the stage's end()).
    if (lt_out_) {
      flush_after_item_ = true;
    } else {
      flush();
    }
  }

 private:
  static double us(const sc_core::sc_time& t) { return t.to_seconds() * 1e6; }

  void flush() { flush_first(pending_.size()); }

  // Puts the first n pending tokens into the output FIFO.
  void flush_first(std::size_t n) {
    if (!shell_) return;  // process() hands the results over
    if (n == 0 || out.size() == 0) {
      pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(n));
      return;
    }
    const sc_core::sc_time before = sc_core::sc_time_stamp();
    if (n == pending_.size()) {
      out->put(pending_);
    } else {
      out->put(Batch<Out>(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(n)));
    }
    if (sc_core::sc_time_stamp() > before) {
      const sc_core::sc_time blocked = sc_core::sc_time_stamp() - before;
      timing_->add_stall_out(blocked);
      if (trace_) trace_->stall_out(trace_tid_, us(before), us(blocked), timing_->to_cycles(blocked));
    }
    if (n == pending_.size()) {
      pending_.clear();
    } else {
      pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(n));
    }
  }

  // Bounded lt: the tokens the last item emitted (pending_ from `first`)
  // enter the next FIFO in order, each once the consumer took the token
  // `capacity` before it; a later entry holds the stage and the token.
  void bound_outputs(std::size_t first) {
    for (std::size_t k = first; k < pending_.size(); ++k) {
      const std::uint64_t n = lt_out_->next();
      if (!lt_out_->room_known(n)) {
        // The consumer has not got that far: hand it what is ready, then
        // wait (zero time) until it has simulated the take.
        flush_first(k);
        k = 0;
        lt_out_->wait_for_room(n);
      }
      const sc_core::sc_time room = lt_out_->room_at(n);
      timing_->hold_output_until(room);
      const sc_core::sc_time put = timing_->local_time();
      pending_[k].t = std::max(pending_[k].t, put);
      lt_out_->put(put);
    }
  }

  // The stage's work on one item, and on any token (every level).
  sc_core::sc_time item(const Token<In>& token, const sc_core::sc_time& start) {
    ++timing_->counters.items_in;
    seq_ = token.seq;
    return on_item(token, start);
  }
  sc_core::sc_time dispatch(const Token<In>& token, const sc_core::sc_time& start) {
    switch (token.kind) {
      case TokenKind::item: return item(token, start);
      case TokenKind::frame_start: return on_frame_start(token, start);
      case TokenKind::frame_end: return on_frame_end(token, start);
      case TokenKind::fence: return on_fence(token, start);
      case TokenKind::strip_restart: return on_strip_restart(token, start);
    }
    return start;
  }

  void run() {
    if (in.size() == 0) return;  // no FIFO: the fabric calls process()
    shell_ = true;
    for (;;) {
      const std::uint64_t queued = static_cast<std::uint64_t>(in->used());
      const sc_core::sc_time before = sc_core::sc_time_stamp();
      Batch<In> batch = in->get();
      if (timing_->level() == TimingLevel::at && sc_core::sc_time_stamp() > before)
        timing_->add_stall_in(sc_core::sc_time_stamp() - before);
      for (const Token<In>& token : batch) {
        if (lt_in_) lt_in_->take(timing_->local_time());
        const sc_core::sc_time start = timing_->begin(token.t, queued == 0 ? 1 : queued);
        const std::size_t first_out = pending_.size();
        const sc_core::sc_time busy_until = dispatch(token, start);
        timing_->end(busy_until);
        if (trace_ && busy_until > start)
          trace_->busy(trace_tid_, token_kind_name(token.kind), us(start), us(busy_until - start),
                       timing_->to_cycles(busy_until - start));
        if (lt_out_) bound_outputs(first_out);
        if (pending_.size() >= timing_->batch_tokens() || flush_after_item_) {
          flush_after_item_ = false;
          flush();
        }
      }
      flush();
    }
  }

  std::unique_ptr<StageTiming> timing_;
  Batch<Out> pending_;
  std::shared_ptr<LtLink> lt_in_, lt_out_;  // bounded lt only
  bool flush_after_item_ = false;           // bounded lt: a marker is pending
  bool shell_ = false;                      // run() moves the tokens (else process())
  sc_core::sc_time last_ready_ = sc_core::SC_ZERO_TIME;  // the latest stamp emit() gave
  std::uint32_t seq_ = 0;                                   // of the item being worked on
  const LookAhead<In, Out>* prepared_ = nullptr;            // set_prepared()
  numeric::FloatFlags* prepared_flags_ = nullptr;
  sc_core::sc_time prepared_ready_, prepared_busy_;
  TraceRecorder* trace_ = nullptr;
  int trace_tid_ = 0;
};

}  // namespace gfx::pipeline
