// SPDX-License-Identifier: Apache-2.0
// Fidelity at: every CPU bus access, every FIFO bound and every ZBT request
// at its own simulated time, with no quantum; the SystemC work is where time
// is decided. The stages run in the timestamp algebra (stamp_chain.h): a
// CPU write is carried as far down the chain as the FIFOs' rooms are known
// the moment it is made, and the CPU's access waits until the token has
// entered the input FIFO: at the first input-clock edge after the access,
// once the FIFO has room (a full FIFO holds the access, as pix_ready does).
// The rasterizer, the one stage that meets other masters (the ZBT's CPU
// window and the DVI), starts each token only when simulated time has
// reached its start: one SC_METHOD activation a token, at its time, so its
// ZBT requests are made in time order with everyone else's, and the frame
// done and fence done happen then. Its takes free the room upstream; a CPU
// write whose room is not known yet waits for them.
#pragma once

#include <algorithm>
#include <vector>

#include <systemc>

#include "gfx/pipeline/fabric.h"
#include "gfx/pipeline/fifo_level_stream.h"
#include "gfx/pipeline/stamp_chain.h"

namespace gfx::pipeline {

template <class T>
class AtFabric final : public sc_core::sc_module, public Fabric<T>, private StampObserver {
  using sc_time = sc_core::sc_time;

 public:
  SC_HAS_PROCESS(AtFabric);
  AtFabric(sc_core::sc_module_name name, const StageChain<T>& chain) : sc_core::sc_module(name), chain_(chain) {
    modules_.push_back(&chain.input->timing());
    for (auto* u : chain.units) modules_.push_back(&u->timing());
    modules_.push_back(&chain.float_to_int->timing());
    modules_.push_back(&chain.rasterizer->timing());
    SC_METHOD(rasterizer_due);
    sensitive << due_;
    dont_initialize();
  }

  TimingLevel level() const override { return TimingLevel::at; }

  void cpu_write(Token<HostVertex> token, bool, sc_time& delay) override {
    sc_time now = time_now();
    const sc_time end = edge_after(now + delay, chain_.input.module->timing().params().period);
    if (!chain_.input.in.room_known()) {  // the input FIFO is full until a take not simulated yet
      cpu_waiting_ = true;
      do {
        sc_core::wait(progress_);
      } while (!chain_.input.in.room_known());
      cpu_waiting_ = false;
      now = time_now();
    }
    token.t = std::max(end, chain_.input.in.room());
    const sc_time entered = token.t;
    chain_.input.in.put(token.t);
    if (trace_) put(0, token.t);
    chain_.enter(std::move(token));
    // Time may have reached the rasterizer's next start (due_ fires now, its
    // method has not run yet): it starts here then, as it would there.
    advance(now, due_pending_ && due_at_ <= now);
    // The access ends when the token entered.
    delay = entered > now ? entered - now : sc_core::SC_ZERO_TIME;
  }

  InputFifoState input_fifo() const override {
    const unsigned level = chain_.input.in.level_at(sc_core::sc_time_stamp());
    return InputFifoState{level, level >= chain_.input.in.capacity()};
  }

  void trace_to(TraceRecorder& r, const std::vector<int>& stage_tids, const std::vector<int>& fifo_tids) override {
    trace_ = &r;
    stage_tids_ = stage_tids;
    fifo_tids_ = fifo_tids;
    fifo_levels_.assign(fifo_tids.size(), {});
    for (int tid : fifo_tids_) trace_->fifo_level(tid, 0.0, 0);
    chain_.observer = this;
  }

  void end_of_run() override {
    chain_.publish();
    if (trace_) write_fifo_levels();
  }

 private:
  // `retry_gated`: the rasterizer's next start may have come (else it
  // moves only once fed, and at due_).
  void advance(const sc_time& now, bool retry_gated) {
    const bool input_took = chain_.advance(
        [this, &now](const sc_time& start) {
          if (start <= now) return true;
          if (!due_pending_ || start < due_at_) {  // an earlier pending notification stands
            due_.notify(start - now);
            due_at_ = start;
            due_pending_ = true;
          }
          return false;
        },
        retry_gated);
    if (input_took && cpu_waiting_) progress_.notify();
  }
  void rasterizer_due() {
    due_pending_ = false;
    advance(time_now(), true);
  }
  // sc_time_stamp(), inline (the kernel's call costs more than the look).
  static const sc_time& time_now() { return sc_core::sc_get_curr_simcontext()->time_stamp(); }

  // StampObserver: the trace (busy and stall intervals as they are
  // computed; FIFO levels from the put and take times, as soon as final).
  static double us(const sc_time& t) { return t.to_seconds() * 1e6; }
  void busy(std::size_t s, const char* what, const sc_time& start, const sc_time& until) override {
    trace_->busy(stage_tids_[s], what, us(start), us(until - start), modules_[s]->to_cycles(until - start));
  }
  void stall_out(std::size_t s, const sc_time& from, const sc_time& to) override {
    trace_->stall_out(stage_tids_[s], us(from), us(to - from), modules_[s]->to_cycles(to - from));
  }
  void put(std::size_t f, const sc_time& t) override {
    fifo_levels_[f].put(t.value());
    fifo_levels_[f].drain(level_writer(f));
  }
  void taken(std::size_t f, const sc_time& t) override {
    fifo_levels_[f].taken(t.value());
    fifo_levels_[f].drain(level_writer(f));
  }
  auto level_writer(std::size_t f) {
    return [this, f](std::uint64_t t, std::uint64_t level) {
      trace_->fifo_level(fifo_tids_[f], us(sc_time::from_value(t)), level);
    };
  }
  void write_fifo_levels() {
    for (std::size_t f = 0; f < fifo_levels_.size(); ++f) fifo_levels_[f].finish(level_writer(f));
  }

  StampChain<T> chain_;
  std::vector<StageTiming*> modules_;
  sc_core::sc_event due_;       // the rasterizer's next start
  sc_time due_at_;              // when due_ is notified for, if due_pending_
  bool due_pending_ = false;
  sc_core::sc_event progress_;  // a stage moved (a waiting CPU write may have room)
  bool cpu_waiting_ = false;
  TraceRecorder* trace_ = nullptr;
  std::vector<int> stage_tids_, fifo_tids_;
  std::vector<FifoLevelStream> fifo_levels_;  // written as they become final
};

}  // namespace gfx::pipeline
