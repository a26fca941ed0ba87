// SPDX-License-Identifier: Apache-2.0
// The fabric: what links the pipeline's stage modules at one fidelity level.
// It carries the tokens from stage to stage, bounds the FIFOs between them
// (almost_full: pix_ready = not almost_full) and meets the CPU's bus at the
// input FIFO. The stage modules' work (on_item, on_frame_*) is written once;
// the fabric decides when it runs and what time it costs. One class per
// level, made by make_fabric() (src/make_stage_timing.cpp, beside
// make_stage_timing), which is the only place that looks at the level:
//
//   lt    (lt_fabric.h): no thread per stage; the CPU's tokens are taken in
//         batches and each token is carried through the whole chain in one
//         loop (token-major) in the timestamp algebra, with the FIFO bounds
//         in the stamps; the CPU runs ahead with a quantum keeper.
//   at    (at_fabric.h): the same algebra with the tokens queued in the
//         FIFOs (stamp_chain.h), no quantum: the rasterizer starts each
//         token when simulated time reaches its start, so every ZBT access
//         is made at its time, and a full input FIFO holds the CPU's bus
//         access until a take frees a slot.
//   cycle (cycle_fabric.h): clocked stages (cycle_stage.h) with their FIFOs,
//         driven by one SC_METHOD at the stages' clock edges.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <systemc>

#include "gfx/pipeline/items.h"
#include "gfx/pipeline/stage_module.h"
#include "gfx/pipeline/stage_timing.h"
#include "gfx/pipeline/token.h"
#include "gfx/pipeline/trace_recorder.h"

namespace gfx::pipeline {

class Clocked;

// The elaborated stage modules in pipeline order (owned by the caller).
template <class T>
struct StageChain {
  StageModule<HostVertex, Vertex<T>>* input = nullptr;
  std::vector<StageModule<Vertex<T>, Vertex<T>>*> units;  // between input and float_to_int, in order
  StageModule<Vertex<T>, ScreenLine>* float_to_int = nullptr;
  StageModule<ScreenLine, int>* rasterizer = nullptr;

  // The stage names in order (the trace's and stats.json's).
  std::vector<std::string> names() const {
    std::vector<std::string> n{input->basename()};
    for (auto* u : units) n.emplace_back(u->basename());
    n.emplace_back(float_to_int->basename());
    n.emplace_back(rasterizer->basename());
    return n;
  }
};

// The input FIFO as STATUS shows it.
struct InputFifoState {
  unsigned level = 0;  // tokens waiting
  bool full = false;   // a write now would stall (not pix_ready)
};

template <class T>
class Fabric {
 public:
  virtual ~Fabric() = default;

  virtual TimingLevel level() const = 0;
  // The CPU runs ahead of simulated time with a quantum keeper (lt) rather
  // than waiting at every access.
  virtual bool temporally_decoupled() const { return false; }
  // Time advances clock edge by clock edge: signals exist (VCD, the DVI's
  // syncs) and clocked observers are evaluated (add_observer).
  virtual bool clocked() const { return false; }

  // The CPU's write of `token` into the input FIFO, a bus access that ends
  // at sc_time_stamp() + delay (b_transport's delay). The token is stamped
  // with the time it enters (once the FIFO has room), and `delay` is left so
  // that the access ends then. `end_transfer`: a marker that must reach the pipeline now (the
  // fence, the frame's end), not with a later batch.
  virtual void cpu_write(Token<HostVertex> token, bool end_transfer, sc_core::sc_time& delay) = 0;
  virtual InputFifoState input_fifo() const = 0;
  // The CPU is about to do something other than a vertex write (a register
  // read, a matrix row, a frame start, a ZBT access): a fabric that gathers
  // writes carries them now, so what the access sees is up to date, and
  // gives the access (its b_transport delay, if it has one) the time the
  // CPU's writes were held.
  virtual void settle(sc_core::sc_time* delay) { (void)delay; }

  // Observation. trace_to: per-stage busy/stall intervals and FIFO levels on
  // the recorder's tracks (stage_tids, fifo_tids in chain order); a level
  // without a timeline says why not (nullptr: it has one).
  virtual const char* no_timeline() const { return nullptr; }
  virtual void trace_to(TraceRecorder& recorder, const std::vector<int>& stage_tids,
                        const std::vector<int>& fifo_tids) = 0;
  // clocked(): the stages' signals into a VCD; evaluates every edge from then on.
  virtual void trace_vcd(sc_core::sc_trace_file*) {}
  // clocked(): a component evaluated at its clock's edges after the stages
  // (the ZBT monitor), so it sees what they booked at the same edge.
  virtual void add_observer(Clocked&) {}

  // After sc_start: every stage's counters up to the end of the run, open
  // trace intervals closed.
  virtual void end_of_run() {}
  // Cycles the CPU's writes waited for pix_ready (clocked levels count them).
  virtual std::uint64_t cpu_write_stall_cycles() const { return 0; }
};

struct FabricOptions {
  bool cycle_skip_idle = true;  // cycle: skip edges where nothing can change
};

// The one factory (src/make_stage_timing.cpp); T: float18, float, double.
template <class T>
std::unique_ptr<Fabric<T>> make_fabric(TimingLevel level, const StageChain<T>& chain, const FabricOptions& options);

// What is left of a bus access's `delay` after `elapsed` of it was spent
// waiting (never below zero: sc_time is unsigned).
inline sc_core::sc_time remaining(const sc_core::sc_time& delay, const sc_core::sc_time& elapsed) {
  return elapsed < delay ? delay - elapsed : sc_core::SC_ZERO_TIME;
}

}  // namespace gfx::pipeline
