// SPDX-License-Identifier: Apache-2.0
// A stage's timing parameters (clock, latency, ii, FIFO), its counters, and
// how its thread spends simulated time when the module runs alone as a
// shell (stage_module.h; the platform's fabrics time the stages themselves:
// fabric.h). make_stage_timing() (src/make_stage_timing.cpp, beside
// make_fabric) is the only place that chooses a level.
//
// A shell calls begin() when it takes a token (stamped with the time it is
// available), does its work, and calls end() with the time it stops being
// busy with that token (start + ii cycles for most stages; the rasterizer's
// set-up plus one cycle a pixel). The token's result is stamped start +
// latency cycles.
//   lt: begin() and end() are arithmetic on the stamps: start = max(arrival,
//       the stage's next free time); nothing waits in simulated time,
//       batches move whole. FIFO bounds are arithmetic too (lt_link.h):
//       a full next FIFO holds the stage (hold_output_until()).
//   at: begin() waits until the token's stamp; end() waits the busy time;
//       FIFO puts block when the next stage's FIFO is full (back-pressure).
//   cycle: the stage has no thread; a clocked driver (cycle_stage.h) calls
//       StageModule::process() on the cycle it accepts a token and keeps
//       the per-cycle state itself. begin() and end() are not used; the
//       timing gives the stage its params, cycles() and counters.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>

#include <systemc>

namespace gfx::pipeline {

// How the platform's stages are timed (the config's platform.fidelity
// other than reference, which runs no pipeline).
enum class TimingLevel { lt, at, cycle };

struct StageParams {
  std::string name;
  sc_core::sc_time period = sc_core::sc_time(1, sc_core::SC_NS);  // the stage's clock
  unsigned latency_cycles = 1;
  unsigned ii_cycles = 1;
  unsigned fifo_depth = 16;
  unsigned almost_full = 14;
  std::size_t lt_batch_tokens = 512;  // lt: tokens per FIFO transfer at most
};

struct StageCounters {
  std::uint64_t items_in = 0;
  std::uint64_t items_out = 0;
  std::uint64_t busy_cycles = 0;
  std::uint64_t stall_in_cycles = 0;   // idle, waiting for an input
  std::uint64_t stall_out_cycles = 0;  // done, waiting for room downstream
  std::uint64_t max_fifo_occupancy = 0;
};

class StageTiming {
 public:
  explicit StageTiming(const StageParams& p)
      : params_(p), latency_(cycles(p.latency_cycles)), ii_(cycles(p.ii_cycles)) {}
  virtual ~StageTiming() = default;

  const StageParams& params() const { return params_; }
  sc_core::sc_time cycles(std::uint64_t n) const { return params_.period * static_cast<double>(n); }
  std::uint64_t to_cycles(const sc_core::sc_time& t) const;
  // cycles(latency_cycles) and cycles(ii_cycles), worked out once.
  const sc_core::sc_time& latency() const { return latency_; }
  const sc_core::sc_time& ii() const { return ii_; }

  virtual TimingLevel level() const = 0;
  // Tokens per FIFO transfer (1 at `at`).
  virtual std::size_t batch_tokens() const = 0;
  // The stage takes a token available at `arrival`; returns when it starts.
  // `queued` is how many tokens were waiting in the input FIFO, this one
  // included (at: read off the FIFO; lt: ignored, derived from the stamps).
  virtual sc_core::sc_time begin(const sc_core::sc_time& arrival, std::uint64_t queued) = 0;
  // The stage is busy with the token until `busy_until` (>= the start).
  virtual void end(const sc_core::sc_time& busy_until) = 0;
  // The time the stage has reached (lt: its local time; at: now).
  virtual sc_core::sc_time local_time() const = 0;
  // lt: the stage's output could only be put at `t` (the next FIFO was
  // full): it is not free before then, and the wait is stall_out.
  virtual void hold_output_until(const sc_core::sc_time&) {}
  // Charge time spent blocked putting into a full FIFO (at).
  void add_stall_out(const sc_core::sc_time& t) { counters.stall_out_cycles += to_cycles(t); }

  // Runs `fn` at simulated time t (>= now; a frame done, a fence done): a
  // stage's thread waits until then, a clocked or gated stage is there
  // already; a fabric that runs the stage ahead of simulated time (lt)
  // schedules it instead (set_scheduler).
  using Scheduler = std::function<void(const sc_core::sc_time&, std::function<void()>)>;
  void set_scheduler(Scheduler s) { scheduler_ = std::move(s); }
  void call_at(const sc_core::sc_time& t, std::function<void()> fn) {
    if (scheduler_) {
      scheduler_(t, std::move(fn));
      return;
    }
    const sc_core::sc_time now = sc_core::sc_time_stamp();
    if (t > now) sc_core::wait(t - now);
    fn();
  }
  void add_stall_in(const sc_core::sc_time& t) { counters.stall_in_cycles += to_cycles(t); }

  StageCounters counters;

 protected:
  StageParams params_;
  sc_core::sc_time latency_, ii_;
  Scheduler scheduler_;
};

std::unique_ptr<StageTiming> make_stage_timing(TimingLevel level, const StageParams& params);

}  // namespace gfx::pipeline
