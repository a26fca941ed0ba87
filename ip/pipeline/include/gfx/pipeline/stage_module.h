// The shell every pipeline stage module shares: an SC_THREAD that takes
// batches from its input TLM FIFO, hands each token to the stage's work
// (on_item / on_frame_start / on_frame_end), and puts what the stage emitted
// into its output TLM FIFO. Time comes only from the StageTiming the stage
// was given, so one module serves every timed fidelity level.
#pragma once

#include <algorithm>
#include <memory>
#include <string>
#include <utility>

#include <systemc>
#include <tlm>

#include "gfx/pipeline/stage_timing.h"
#include "gfx/pipeline/token.h"

namespace gfx::pipeline {

template <class In, class Out>
class StageModule : public sc_core::sc_module {
 public:
  sc_core::sc_port<tlm::tlm_fifo_get_if<Batch<In>>> in;
  // The last stage (the rasterizer) writes the ZBT and has no output FIFO.
  sc_core::sc_port<tlm::tlm_fifo_put_if<Batch<Out>>, 1, sc_core::SC_ZERO_OR_MORE_BOUND> out;

  SC_HAS_PROCESS(StageModule);
  StageModule(sc_core::sc_module_name name, std::unique_ptr<StageTiming> timing)
      : sc_core::sc_module(name), in("in"), out("out"), timing_(std::move(timing)) {
    SC_THREAD(run);
  }

  StageTiming& timing() { return *timing_; }
  const StageTiming& timing() const { return *timing_; }
  const StageCounters& counters() const { return timing_->counters; }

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

  sc_core::sc_time busy_ii(const sc_core::sc_time& start) const {
    return start + timing_->cycles(timing_->params().ii_cycles);
  }
  sc_core::sc_time ready_after_latency(const sc_core::sc_time& start) const {
    return start + timing_->cycles(timing_->params().latency_cycles);
  }

  void emit(const Out& item, const sc_core::sc_time& ready) {
    Token<Out> t;
    t.item = item;
    t.t = ready;
    last_ready_ = std::max(last_ready_, ready);
    pending_.push_back(std::move(t));
    ++timing_->counters.items_out;
  }
  void forward_marker(const Token<In>& token, const sc_core::sc_time& t) {
    pending_.push_back(marker<Out>(token.kind, std::max(t, last_ready_), token.background_word));
    flush();  // markers end a transfer, so a frame is never held back
  }

 private:
  void flush() {
    if (pending_.empty() || out.size() == 0) {
      pending_.clear();
      return;
    }
    const sc_core::sc_time before = sc_core::sc_time_stamp();
    out->put(pending_);
    if (sc_core::sc_time_stamp() > before) timing_->add_stall_out(sc_core::sc_time_stamp() - before);
    pending_.clear();
  }

  void run() {
    for (;;) {
      const std::uint64_t queued = static_cast<std::uint64_t>(in->used());
      const sc_core::sc_time before = sc_core::sc_time_stamp();
      Batch<In> batch = in->get();
      if (timing_->level() == TimingLevel::at && sc_core::sc_time_stamp() > before)
        timing_->add_stall_in(sc_core::sc_time_stamp() - before);
      for (const Token<In>& token : batch) {
        const sc_core::sc_time start = timing_->begin(token.t, queued == 0 ? 1 : queued);
        sc_core::sc_time busy_until = start;
        switch (token.kind) {
          case TokenKind::item:
            ++timing_->counters.items_in;
            busy_until = on_item(token, start);
            break;
          case TokenKind::frame_start: busy_until = on_frame_start(token, start); break;
          case TokenKind::frame_end: busy_until = on_frame_end(token, start); break;
        }
        timing_->end(busy_until);
        if (pending_.size() >= timing_->batch_tokens()) flush();
      }
      flush();
    }
  }

  std::unique_ptr<StageTiming> timing_;
  Batch<Out> pending_;
  sc_core::sc_time last_ready_ = sc_core::SC_ZERO_TIME;  // the latest stamp emit() gave
};

}  // namespace gfx::pipeline
