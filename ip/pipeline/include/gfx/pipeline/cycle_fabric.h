// SPDX-License-Identifier: Apache-2.0
// Fidelity cycle: each stage's FIFO and clocked driver (cycle_stage.h), the
// CPU as the bus master of the input FIFO, clocked observers (the ZBT
// monitor), and the engine, in the scheduler's order: downstream first, the
// observers last, so they see what the stages booked at the same edge. The
// stage modules have no thread; each driver calls the module's process() on
// the cycle it accepts a token.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <systemc>

#include "gfx/log/log.h"
#include "gfx/pipeline/cycle_engine.h"
#include "gfx/pipeline/cycle_stage.h"
#include "gfx/pipeline/fabric.h"

namespace gfx::pipeline {

template <class T>
class CycleFabric final : public Fabric<T> {
  template <class Item>
  using Fifo = CycleFifo<Token<Item>>;
  template <class In, class Out>
  using Stage = std::unique_ptr<ModuleCycleStage<In, Out>>;
  using Vtx = Vertex<T>;

 public:
  CycleFabric(const StageChain<T>& chain, const FabricOptions& options) : chain_(chain) {
    auto fifo = [](const auto* module) { return make_fifo(*module); };
    f_input_ = fifo(chain.input);
    for (auto* u : chain.units) f_units_.push_back(fifo(u));
    f_float_to_int_ = fifo(chain.float_to_int);
    f_rasterizer_ = fifo(chain.rasterizer);

    auto next_fifo = [&](std::size_t k) { return k < f_units_.size() ? f_units_[k].get() : f_float_to_int_.get(); };
    input_ = make_cycle_stage(*chain.input, *f_input_, next_fifo(0));
    for (std::size_t k = 0; k < chain.units.size(); ++k)
      units_.push_back(make_cycle_stage(*chain.units[k], *f_units_[k], next_fifo(k + 1)));
    float_to_int_ = make_cycle_stage(*chain.float_to_int, *f_float_to_int_, f_rasterizer_.get());
    rasterizer_ = make_cycle_stage<ScreenLine, int>(*chain.rasterizer, *f_rasterizer_, nullptr);
    cpu_ = std::make_unique<CycleSource<Token<HostVertex>>>("cpu", chain.input->timing().params().period.value(),
                                                           *f_input_);

    f_input_->connect(cpu_.get(), input_.get());
    Clocked* producer = input_.get();
    for (std::size_t k = 0; k < units_.size(); ++k) {
      f_units_[k]->connect(producer, units_[k].get());
      producer = units_[k].get();
    }
    f_float_to_int_->connect(producer, float_to_int_.get());
    f_rasterizer_->connect(float_to_int_.get(), rasterizer_.get());

    scheduler_.set_skip_idle(options.cycle_skip_idle);
    scheduler_.add(*rasterizer_);
    scheduler_.add(*float_to_int_);
    for (auto it = units_.rbegin(); it != units_.rend(); ++it) scheduler_.add(**it);  // downstream first
    scheduler_.add(*input_);
    scheduler_.add(*cpu_);
    engine_ = std::make_unique<CycleEngine>("cycle_engine", scheduler_);
    CycleEngine* engine = engine_.get();
    cpu_->on_pushed = [engine](std::uint64_t) { engine->pushed(); };
  }

  TimingLevel level() const override { return TimingLevel::cycle; }
  bool clocked() const override { return true; }
  void add_observer(Clocked& c) override { scheduler_.add(c); }

  // A bus write: waits for pix_ready at the input's clock edges; the wait is
  // the end of the bus access.
  void cpu_write(Token<HostVertex> token, bool, sc_core::sc_time& delay) override {
    const sc_core::sc_time before = sc_core::sc_time_stamp();
    token.t = before + delay;
    const sc_core::sc_time at = token.t;
    engine_->post_and_wait(*cpu_, std::move(token), at);
    const sc_core::sc_time after = sc_core::sc_time_stamp();
    delay = remaining(delay, after - before);
  }

  InputFifoState input_fifo() const override {
    return InputFifoState{static_cast<unsigned>(f_input_->level()), !f_input_->ready()};
  }

  void trace_to(TraceRecorder& r, const std::vector<int>& stage_tids, const std::vector<int>& fifo_tids) override {
    CycleTrace ct{&r, sc_core::sc_get_time_resolution().to_seconds() * 1e6};
    std::size_t k = 0;
    auto stage_trace = [&](auto& stage, auto& fifo) {
      using Tok = std::decay_t<decltype(stage->input().front())>;
      stage->trace_to(ct, stage_tids[k], [](const Tok& t) { return token_kind_name(t.kind); });
      fifo.trace_to(ct, fifo_tids[k]);
      ++k;
    };
    stage_trace(input_, *f_input_);
    for (std::size_t u = 0; u < units_.size(); ++u) stage_trace(units_[u], *f_units_[u]);
    stage_trace(float_to_int_, *f_float_to_int_);
    stage_trace(rasterizer_, *f_rasterizer_);
  }

  void trace_vcd(sc_core::sc_trace_file* tf) override {
    scheduler_.set_skip_idle(false);  // the signals as they are at every edge
    auto stage = [&](const auto& st, const auto& fifo, const std::string& n) {
      sc_core::sc_trace(tf, fifo.probe().level, n + ".fifo_level");
      sc_core::sc_trace(tf, fifo.probe().ready, n + ".in_ready");
      sc_core::sc_trace(tf, st->probe().valid, n + ".out_valid");
      sc_core::sc_trace(tf, st->probe().busy, n + ".busy");
      sc_core::sc_trace(tf, st->probe().stall_out, n + ".stall_out");
    };
    const std::vector<std::string> names = chain_.names();
    std::size_t k = 0;
    stage(input_, *f_input_, names[k++]);
    for (std::size_t u = 0; u < units_.size(); ++u) stage(units_[u], *f_units_[u], names[k++]);
    stage(float_to_int_, *f_float_to_int_, names[k++]);
    stage(rasterizer_, *f_rasterizer_, names[k++]);
    sc_core::sc_trace(tf, cpu_->pending_flag(), "cpu.pix_valid");
  }

  void end_of_run() override {
    engine_->finish();
    gfx::log::get("cycle").debug("cycle: {} activations, {} passes, {} evaluations", engine_->activations(),
                                 scheduler_.passes(), scheduler_.evaluations());
    const std::uint64_t end = sc_core::sc_time_stamp().value();
    auto publish = [end](auto& stage, auto& module, const auto& fifo) {
      stage->close_trace(end);
      publish_counters(*stage, module);
      module.timing().counters.max_fifo_occupancy = fifo.max_level();
    };
    publish(input_, *chain_.input, *f_input_);
    for (std::size_t u = 0; u < units_.size(); ++u) publish(units_[u], *chain_.units[u], *f_units_[u]);
    publish(float_to_int_, *chain_.float_to_int, *f_float_to_int_);
    publish(rasterizer_, *chain_.rasterizer, *f_rasterizer_);
  }

  std::uint64_t cpu_write_stall_cycles() const override { return cpu_->stall_cycles(); }

 private:
  // A module's input FIFO, as its params say (depth, almost_full).
  template <class In, class Out>
  static std::unique_ptr<Fifo<In>> make_fifo(const StageModule<In, Out>& module) {
    const StageParams& p = module.timing().params();
    return std::make_unique<Fifo<In>>(p.name, p.fifo_depth, p.almost_full);
  }

  StageChain<T> chain_;
  CycleScheduler scheduler_;
  std::unique_ptr<Fifo<HostVertex>> f_input_;
  std::vector<std::unique_ptr<Fifo<Vtx>>> f_units_;
  std::unique_ptr<Fifo<Vtx>> f_float_to_int_;
  std::unique_ptr<Fifo<ScreenLine>> f_rasterizer_;
  Stage<HostVertex, Vtx> input_;
  std::vector<Stage<Vtx, Vtx>> units_;
  Stage<Vtx, ScreenLine> float_to_int_;
  Stage<ScreenLine, int> rasterizer_;
  std::unique_ptr<CycleSource<Token<HostVertex>>> cpu_;
  std::unique_ptr<CycleEngine> engine_;
};

}  // namespace gfx::pipeline
