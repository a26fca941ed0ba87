// SPDX-License-Identifier: Apache-2.0
// The test bench every stage module's SystemC tests share: a driver thread
// that puts a script of token batches into the stage's input TLM FIFO, and a
// sink thread that takes the stage's output batches and records each token
// with the simulated time it arrived. A Rig is one stage with its bench.
//
// SystemC elaborates once per process (sc_gtest_main.cpp), so a test
// executable builds all its rigs in one World, runs the simulation once to
// the end (elaborate_and_run), and its test cases then inspect the records.
// The rigs share nothing but the kernel, so each runs as if alone.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <systemc>
#include <tlm>

#include "gfx/numeric/float18.h"
#include "gfx/pipeline/stage_timing.h"
#include "gfx/pipeline/token.h"

namespace gfx::pipeline::testing {

using sc_core::SC_NS;
using sc_core::SC_ZERO_TIME;
using sc_core::sc_time;

inline sc_time ns(double v) { return sc_time(v, SC_NS); }

// One transfer of the script: put `batch` into the input FIFO, not before `at`.
template <class In>
struct Put {
  sc_time at;
  Batch<In> batch;
};

template <class Out>
struct Received {
  Token<Out> token;
  sc_time when;           // simulated time the sink took its transfer
  std::size_t transfer;   // which output transfer it came in
};

template <class In, class Out>
class StageBench : public sc_core::sc_module {
 public:
  static constexpr int kUnbounded = -1;  // tlm_fifo: a negative size is unbounded
  static constexpr int kNoOutput = 0;    // the stage's output port stays unbound

  tlm::tlm_fifo<Batch<In>> in_fifo;
  std::unique_ptr<tlm::tlm_fifo<Batch<Out>>> out_fifo;
  std::vector<Put<In>> script;
  sc_time sink_time_per_token = SC_ZERO_TIME;  // a slow next stage
  std::vector<Received<Out>> received;
  std::vector<std::size_t> transfer_sizes;
  sc_time script_done = SC_ZERO_TIME;  // when the driver's last put returned

  SC_HAS_PROCESS(StageBench);
  StageBench(sc_core::sc_module_name name, int in_depth, int out_depth)
      : sc_core::sc_module(name), in_fifo("in_fifo", in_depth) {
    if (out_depth != kNoOutput) out_fifo = std::make_unique<tlm::tlm_fifo<Batch<Out>>>("out_fifo", out_depth);
    SC_THREAD(drive);
    SC_THREAD(sink);
  }

  template <class Stage>
  void attach(Stage& stage) {
    stage.in(in_fifo);
    if (out_fifo) stage.out(*out_fifo);
  }

  std::vector<Token<Out>> tokens() const {
    std::vector<Token<Out>> v;
    for (const auto& r : received) v.push_back(r.token);
    return v;
  }
  std::vector<const Received<Out>*> items() const {
    std::vector<const Received<Out>*> v;
    for (const auto& r : received)
      if (r.token.kind == TokenKind::item) v.push_back(&r);
    return v;
  }
  std::vector<TokenKind> kinds() const {
    std::vector<TokenKind> v;
    for (const auto& r : received) v.push_back(r.token.kind);
    return v;
  }

 private:
  void drive() {
    for (const Put<In>& p : script) {
      const sc_time now = sc_core::sc_time_stamp();
      if (p.at > now) sc_core::wait(p.at - now);
      in_fifo.put(p.batch);
    }
    script_done = sc_core::sc_time_stamp();
  }
  void sink() {
    if (!out_fifo) return;
    for (std::size_t n = 0;; ++n) {
      const Batch<Out> b = out_fifo->get();
      transfer_sizes.push_back(b.size());
      for (const Token<Out>& t : b) {
        received.push_back({t, sc_core::sc_time_stamp(), n});
        if (sink_time_per_token > SC_ZERO_TIME) sc_core::wait(sink_time_per_token);
      }
    }
  }
};

// A stage module and its bench, wired. `extra` goes to the module's
// constructor after its timing (the rasterizer's ZBT, a module's Params).
template <class Stage, class In, class Out>
struct Rig {
  Stage stage;
  StageBench<In, Out> bench;

  template <class... Extra>
  Rig(const std::string& name, TimingLevel level, const StageParams& p, int in_depth, int out_depth,
      Extra&&... extra)
      : stage(name.c_str(), make_stage_timing(level, p), std::forward<Extra>(extra)...),
        bench((name + "_bench").c_str(), in_depth, out_depth) {
    bench.attach(stage);
  }
};

// --- scripts ---------------------------------------------------------------

template <class In>
Token<In> item(const In& v, sc_time stamp = SC_ZERO_TIME) {
  Token<In> t;
  t.item = v;
  t.t = stamp;
  return t;
}

// frame_start, the items (all stamped `stamp`), frame_end.
template <class In>
std::vector<Token<In>> frame(const std::vector<In>& items, sc_time stamp = SC_ZERO_TIME,
                             std::uint64_t background_word = 0) {
  std::vector<Token<In>> v;
  v.push_back(marker<In>(TokenKind::frame_start, stamp, background_word));
  for (const In& i : items) v.push_back(item(i, stamp));
  v.push_back(marker<In>(TokenKind::frame_end, stamp));
  return v;
}

// The tokens in transfers of at most `per_transfer` (1 at `at`), all put
// as early as the input FIFO takes them.
template <class In>
std::vector<Put<In>> transfers(const std::vector<Token<In>>& tokens, std::size_t per_transfer) {
  std::vector<Put<In>> puts;
  for (std::size_t i = 0; i < tokens.size(); i += per_transfer) {
    Put<In> p{SC_ZERO_TIME, {}};
    for (std::size_t k = i; k < tokens.size() && k < i + per_transfer; ++k) p.batch.push_back(tokens[k]);
    puts.push_back(std::move(p));
  }
  return puts;
}

inline StageParams stage_params(const std::string& name, sc_time period, unsigned latency, unsigned ii,
                                std::size_t lt_batch_tokens = 512) {
  StageParams p;
  p.name = name;
  p.period = period;
  p.latency_cycles = latency;
  p.ii_cycles = ii;
  p.lt_batch_tokens = lt_batch_tokens;
  return p;
}

// --- one elaboration, one run ----------------------------------------------

// Builds the World (every rig of the executable) on first use, runs the
// simulation until nothing is left to do, and hands out the World. The World
// is never destroyed: its modules live as long as the simulation context.
template <class World>
World& elaborate_and_run() {
  static World* world = [] {
    auto* w = new World;
    sc_core::sc_start();
    return w;
  }();
  return *world;
}

// The World of a block's module test that runs the same rigs in float18 and
// in double: one Rigs<T> a format, named "f18" and "f64".
template <template <class> class Rigs>
struct FormatWorld {
  Rigs<numeric::Float18> f18{"f18"};
  Rigs<double> f64{"f64"};
};

// The executable's rigs in format T (Float18 or double), after the run.
template <template <class> class Rigs, class T>
Rigs<T>& format_rigs() {
  FormatWorld<Rigs>& w = elaborate_and_run<FormatWorld<Rigs>>();
  if constexpr (std::is_same_v<T, numeric::Float18>) return w.f18;
  else return w.f64;
}

}  // namespace gfx::pipeline::testing
