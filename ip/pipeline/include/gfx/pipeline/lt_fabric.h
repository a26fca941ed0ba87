// SPDX-License-Identifier: Apache-2.0
// Fidelity lt: the stages have no thread and the FIFOs carry nothing. The
// CPU's writes are gathered into a batch (StageParams::lt_batch_tokens), and
// the batch is carried through the chain token by token in the timestamp
// algebra (lt_chain.h), every stage ungated: a token goes down the whole
// chain before the next one enters, so the take that makes room for a token
// is always known when it is put, and batches stay whole (they are cut only
// by a marker that must go now, by the batch size, and by any CPU access
// that is not a vertex write: settle()).
//
// The CPU is the first producer: its write n enters the input FIFO at
// max(the first input-clock edge after the access, the room for n). Its time runs ahead in the quantum keeper;
// the wait for room is a lag that the fabric gives back to the CPU's next
// access that carries a batch or settles. Callbacks that must happen at a
// simulated time (frame done, fence done) are scheduled for it.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <deque>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include <systemc>

#include "gfx/pipeline/fabric.h"
#include "gfx/pipeline/lt_chain.h"

namespace gfx::pipeline {

template <class T>
class LtFabric final : public sc_core::sc_module, public Fabric<T> {
  using Vtx = Vertex<T>;
  using sc_time = sc_core::sc_time;

 public:
  SC_HAS_PROCESS(LtFabric);
  LtFabric(sc_core::sc_module_name name, const StageChain<T>& chain)
      : sc_core::sc_module(name),
        batch_tokens_(std::max<std::size_t>(1, chain.input->timing().params().lt_batch_tokens)),
        input_period_(chain.input->timing().params().period),
        chain_(chain) {
    batch_.reserve(batch_tokens_);
    table_.assign(ring_slots(2 * batch_tokens_), 0u);
    // The rasterizer's frame done and fence done, at their simulated time.
    chain.rasterizer->timing().set_scheduler([this](const sc_time& t, std::function<void()> fn) {
      if (calls_.empty()) due_.notify(t > sc_core::sc_time_stamp() ? t - sc_core::sc_time_stamp() : sc_core::SC_ZERO_TIME);
      calls_.emplace_back(t, std::move(fn));
    });
    SC_METHOD(run_due_calls);
    sensitive << due_;
    dont_initialize();
  }

  TimingLevel level() const override { return TimingLevel::lt; }
  bool temporally_decoupled() const override { return true; }
  const char* no_timeline() const override {
    return "--trace needs fidelity at or cycle (lt moves batches in the stamps, not a timeline)";
  }

  void cpu_write(Token<HostVertex> token, bool end_transfer, sc_time& delay) override {
    token.t = sc_core::sc_get_curr_simcontext()->time_stamp() + delay;  // inline: a write each
    batch_.push_back(std::move(token));
    if (end_transfer || batch_.size() >= batch_tokens_) settle(&delay);
  }

  void settle(sc_time* delay) override {
    if (!batch_.empty()) carry_batch();
    if (delay) {
      *delay += lag_;
      lag_ = sc_core::SC_ZERO_TIME;
    }
  }

  // The FIFO holds nothing between batches (every token carried is through);
  // it shows the batch not yet carried.
  InputFifoState input_fifo() const override {
    const unsigned cap = chain_.input.capacity();
    const unsigned level = static_cast<unsigned>(std::min<std::size_t>(batch_.size(), cap));
    return InputFifoState{level, level >= cap};
  }

  void trace_to(TraceRecorder&, const std::vector<int>&, const std::vector<int>&) override {}

  void end_of_run() override { chain_.publish(); }

 private:
  // The batch's vertices through the stages that can work them out ahead
  // (look_ahead.h): the input converters and the matrix units in batch
  // kernels, each stage from what the one before it expects to emit, each
  // distinct vertex once (a mesh sends a position once per edge it is in).
  void look_ahead() {
    hosts_.clear();
    slot_.clear();
    std::fill(table_.begin(), table_.end(), 0u);
    const std::size_t mask = table_.size() - 1;
    for (Token<HostVertex>& tok : batch_)
      if (tok.kind == TokenKind::item) {
        tok.seq = static_cast<std::uint32_t>(slot_.size());
        std::size_t h = hash(tok.item) & mask;
        while (table_[h] != 0 && std::memcmp(&hosts_[table_[h] - 1], &tok.item, sizeof(HostVertex)) != 0)
          h = (h + 1) & mask;
        if (table_[h] == 0) {
          hosts_.push_back(tok.item);
          table_[h] = static_cast<std::uint32_t>(hosts_.size());
        }
        slot_.push_back(table_[h] - 1);
      }
    const std::size_t n = hosts_.size();
    const LookAheadIndex index{slot_.data(), slot_.size()};
    ahead_[0].resize(n);
    ahead_[1].resize(n);
    if (!chain_.input.module->look_ahead(hosts_.data(), n, ahead_[0].data(), index)) return;
    int a = 0;
    for (auto& u : chain_.units) {
      if (!u.module->look_ahead(ahead_[a].data(), n, ahead_[1 - a].data(), index)) return;
      a = 1 - a;
    }
  }

  static std::size_t hash(const HostVertex& v) {
    static_assert(sizeof(HostVertex) == 5 * sizeof(std::uint32_t), "no padding: compared by its bits");
    std::uint32_t w[5];
    std::memcpy(w, &v, sizeof w);
    std::uint64_t h = 0;
    for (std::uint32_t x : w) h = (h ^ x) * 0x9E3779B97F4A7C15ull;
    return static_cast<std::size_t>(h >> 32);
  }

  // What was prepared is forgotten once the batch is through (a matrix or a
  // mode may change next).
  void forget_look_ahead() {
    chain_.input.module->look_ahead(nullptr, 0, nullptr);
    for (auto& u : chain_.units) u.module->look_ahead(nullptr, 0, nullptr);
  }

  void carry_batch() {
    look_ahead();
    for (Token<HostVertex>& tok : batch_) {
      // The CPU's write enters once the input stage took the token
      // almost_full before it; until then the bus access is held.
      const sc_time nominal = tok.t;
      tok.t = std::max(edge_after(nominal + lag_, input_period_), chain_.input.room());
      lag_ = tok.t - nominal;
      chain_.enter(tok);
    }
    batch_.clear();
    forget_look_ahead();
  }

  void run_due_calls() {
    const sc_time now = sc_core::sc_time_stamp();
    while (!calls_.empty() && calls_.front().first <= now) {
      std::function<void()> fn = std::move(calls_.front().second);
      calls_.pop_front();
      fn();
    }
    if (!calls_.empty()) due_.notify(calls_.front().first - now);
  }

  std::size_t batch_tokens_;
  Batch<HostVertex> batch_;
  std::vector<HostVertex> hosts_;     // the batch's distinct vertex items
  std::vector<std::uint32_t> slot_;   // by seq: which of them
  std::vector<std::uint32_t> table_;  // hash table of hosts_ (index + 1; 0: empty)
  std::vector<Vtx> ahead_[2];         // what one stage expects to emit, the next one's input
  sc_time lag_ = sc_core::SC_ZERO_TIME;  // how far the input held the CPU beyond its own time
  sc_time input_period_;
  LtChain<T> chain_;
  std::deque<std::pair<sc_time, std::function<void()>>> calls_;
  sc_core::sc_event due_;
};

}  // namespace gfx::pipeline
