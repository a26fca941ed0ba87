// Fidelity at (and, for now, lt): a thread per stage (StageModule's shell)
// on TLM FIFOs. At `at` a FIFO holds almost_full one-token transfers, so a
// full FIFO blocks its producer and back-pressure reaches the CPU's bus
// access; at `lt` a FIFO holds a few batches and the bound in time is the
// stamps' (lt_link.h).
#pragma once

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>

#include "gfx/pipeline/fabric.h"
#include "gfx/pipeline/lt_link.h"

namespace gfx::pipeline {

template <class T>
class ThreadedFabric final : public sc_core::sc_module, public Fabric<T> {
  template <class Item>
  using Fifo = tlm::tlm_fifo<Batch<Item>>;

 public:
  SC_HAS_PROCESS(ThreadedFabric);
  ThreadedFabric(sc_core::sc_module_name name, TimingLevel level, const StageChain<T>& chain)
      : sc_core::sc_module(name), level_(level), chain_(chain) {
    const auto capacity = [&](const StageTiming& t) {
      return level == TimingLevel::at ? static_cast<int>(std::max(1u, t.params().almost_full)) : 4;
    };
    auto fifo_name = [](const auto* m) { return std::string(m->basename()) + "_fifo"; };
    f_input_ = std::make_unique<Fifo<HostVertex>>(fifo_name(chain.input).c_str(), capacity(chain.input->timing()));
    for (auto* u : chain.units)
      f_units_.push_back(std::make_unique<Fifo<Vertex<T>>>(fifo_name(u).c_str(), capacity(u->timing())));
    f_float_to_int_ = std::make_unique<Fifo<Vertex<T>>>(fifo_name(chain.float_to_int).c_str(),
                                                      capacity(chain.float_to_int->timing()));
    f_rasterizer_ = std::make_unique<Fifo<ScreenLine>>(fifo_name(chain.rasterizer).c_str(),
                                                       capacity(chain.rasterizer->timing()));
    chain.input->in(*f_input_);
    chain.input->out(f_units_.empty() ? *f_float_to_int_ : *f_units_.front());
    for (std::size_t k = 0; k < chain.units.size(); ++k) {
      chain.units[k]->in(*f_units_[k]);
      chain.units[k]->out(k + 1 < f_units_.size() ? *f_units_[k + 1] : *f_float_to_int_);
    }
    chain.float_to_int->in(*f_float_to_int_);
    chain.float_to_int->out(*f_rasterizer_);
    chain.rasterizer->in(*f_rasterizer_);
    if (level == TimingLevel::lt) link_lt();
  }

  TimingLevel level() const override { return level_; }
  bool temporally_decoupled() const override { return level_ == TimingLevel::lt; }
  const char* no_timeline() const override {
    return level_ == TimingLevel::lt ? "--trace needs fidelity at or cycle (lt moves batches, not a timeline)" : nullptr;
  }

  void cpu_write(Token<HostVertex> token, bool end_transfer, sc_core::sc_time& delay) override {
    const sc_core::sc_time before = sc_core::sc_time_stamp();
    token.t = before + delay;
    if (cpu_link_) {  // lt: the write enters once the input stage took the token almost_full before it
      const std::uint64_t n = cpu_link_->next();
      if (!cpu_link_->room_known(n)) {
        if (!input_batch_.empty()) {
          f_input_->put(input_batch_);
          input_batch_.clear();
        }
        cpu_link_->wait_for_room(n);  // zero simulated time
      }
      token.t = std::max(token.t, cpu_link_->room_at(n));
      cpu_link_->put(token.t);
    }
    const sc_core::sc_time entered = token.t;
    input_batch_.push_back(std::move(token));
    const std::size_t limit = level_ == TimingLevel::at ? 1 : chain_.input->timing().params().lt_batch_tokens;
    if (end_transfer || input_batch_.size() >= limit) {
      f_input_->put(input_batch_);  // at: blocks when the FIFO is full: the bus access stalls
      input_batch_.clear();
    }
    // at: time spent blocked on a full FIFO is part of the bus access.
    const sc_core::sc_time after = sc_core::sc_time_stamp();
    delay = remaining(delay, after - before);
    // lt: so is the wait for room in the stamps (the CPU's local time moves on).
    if (cpu_link_ && entered > after + delay) delay = entered - after;
  }

  InputFifoState input_fifo() const override {
    InputFifoState s;
    s.level = static_cast<unsigned>(std::max(0, f_input_->used()));
    s.full = f_input_->used() >= f_input_->size();
    return s;
  }

  void trace_to(TraceRecorder& r, const std::vector<int>& stage_tids, const std::vector<int>& fifo_tids) override {
    trace_ = &r;
    fifo_tids_ = fifo_tids;
    std::size_t k = 0;
    chain_.input->set_trace(&r, stage_tids[k++]);
    for (auto* u : chain_.units) u->set_trace(&r, stage_tids[k++]);
    chain_.float_to_int->set_trace(&r, stage_tids[k++]);
    chain_.rasterizer->set_trace(&r, stage_tids[k++]);
    fifo_levels_.assign(fifo_tids.size(), 0);
    for (int tid : fifo_tids) r.fifo_level(tid, 0.0, 0);
    sc_core::sc_spawn_options o;
    o.spawn_method();
    o.dont_initialize();
    auto on = [&o](const auto& f) {
      o.set_sensitivity(&f.ok_to_get());
      o.set_sensitivity(&f.ok_to_put());
    };
    on(*f_input_);
    for (const auto& f : f_units_) on(*f);
    on(*f_float_to_int_);
    on(*f_rasterizer_);
    sc_core::sc_spawn([this] { sample_fifos(); }, "sample_fifos", &o);
  }

 private:
  // lt: along the chain, each link bounded by its consumer's FIFO; the CPU's
  // writes into the input FIFO too (a full FIFO holds the bus access).
  void link_lt() {
    auto link = [](auto& producer, auto& consumer) {
      auto l = std::make_shared<LtLink>(std::max(1u, consumer.timing().params().almost_full));
      producer.set_lt_out(l);
      consumer.set_lt_in(std::move(l));
    };
    if (chain_.units.empty()) {
      link(*chain_.input, *chain_.float_to_int);
    } else {
      link(*chain_.input, *chain_.units.front());
      for (std::size_t k = 0; k + 1 < chain_.units.size(); ++k) link(*chain_.units[k], *chain_.units[k + 1]);
      link(*chain_.units.back(), *chain_.float_to_int);
    }
    link(*chain_.float_to_int, *chain_.rasterizer);
    cpu_link_ = std::make_shared<LtLink>(std::max(1u, chain_.input->timing().params().almost_full));
    chain_.input->set_lt_in(cpu_link_);
  }

  // The FIFO levels for the trace, at every change.
  void sample_fifos() {
    std::vector<int> used{f_input_->used()};
    for (const auto& f : f_units_) used.push_back(f->used());
    used.insert(used.end(), {f_float_to_int_->used(), f_rasterizer_->used()});
    const double now_us = sc_core::sc_time_stamp().to_seconds() * 1e6;
    for (std::size_t k = 0; k < fifo_levels_.size(); ++k) {
      if (used[k] == fifo_levels_[k]) continue;
      fifo_levels_[k] = used[k];
      trace_->fifo_level(fifo_tids_[k], now_us, static_cast<std::uint64_t>(std::max(0, used[k])));
    }
  }

  TimingLevel level_;
  StageChain<T> chain_;
  std::unique_ptr<Fifo<HostVertex>> f_input_;
  std::vector<std::unique_ptr<Fifo<Vertex<T>>>> f_units_;
  std::unique_ptr<Fifo<Vertex<T>>> f_float_to_int_;
  std::unique_ptr<Fifo<ScreenLine>> f_rasterizer_;
  Batch<HostVertex> input_batch_;
  std::shared_ptr<LtLink> cpu_link_;  // lt: the input FIFO's bound on the CPU's writes
  TraceRecorder* trace_ = nullptr;
  std::vector<int> fifo_tids_, fifo_levels_;
};

}  // namespace gfx::pipeline
