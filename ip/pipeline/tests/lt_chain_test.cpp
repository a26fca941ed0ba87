// SPDX-License-Identifier: Apache-2.0
// The lt chain (lt_chain.h, each token carried depth first) against the
// stamp chain (stamp_chain.h, every stage stepped while any can move) on
// the same stream: toy stages that emit none, one or two results per token
// with ready and busy times that depend on the item, FIFOs as shallow as
// one token, frame markers and fences between the items. Both solve the
// same equations, so every stage's counters, every rasterizer start and
// every time the input FIFO made room must be the same.
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gfx/pipeline/lt_chain.h"
#include "gfx/pipeline/stamp_chain.h"
#include "gfx/pipeline/testing/stage_bench.h"

namespace gfx::pipeline {
namespace {

using testing::ns;
using sc_core::sc_time;
using Vtx = Vertex<double>;

// What a toy does with item code c = v.x: extra ready and busy cycles, and
// how many results it emits (units only).
int code(const Vtx& v) { return static_cast<int>(v.v.x); }

class ToyInput : public StageModule<HostVertex, Vtx> {
 public:
  using StageModule::StageModule;

 protected:
  sc_time on_item(const Token<HostVertex>& t, const sc_time& start) override {
    Vtx v;
    v.v.x = t.item.x;
    emit(v, ready_after_latency(start));
    return busy_ii(start);
  }
};

class ToyUnit : public StageModule<Vtx, Vtx> {
 public:
  ToyUnit(sc_core::sc_module_name name, std::unique_ptr<StageTiming> timing, int salt)
      : StageModule(name, std::move(timing)), salt_(salt) {}

 protected:
  sc_time on_item(const Token<Vtx>& t, const sc_time& start) override {
    const int c = code(t.item) + salt_;
    const int results = c % 5 == 0 ? 0 : c % 3 == 0 ? 2 : 1;  // a clipper drops or doubles
    for (int k = 0; k < results; ++k) emit(t.item, ready_after_latency(start) + timing().cycles((c + k) % 3));
    return busy_ii(start) + timing().cycles(c % 2);
  }

 private:
  int salt_;
};

class ToyPairs : public StageModule<Vtx, ScreenLine> {
 public:
  using StageModule::StageModule;

 protected:
  sc_time on_item(const Token<Vtx>& t, const sc_time& start) override {
    if ((first_ = !first_)) return busy_ii(start);
    ScreenLine l;
    l.x0 = code(t.item);
    emit(l, ready_after_latency(start));
    return busy_ii(start);
  }

 private:
  bool first_ = false;
};

class ToyRaster : public StageModule<ScreenLine, int> {
 public:
  using StageModule::StageModule;
  std::vector<sc_time> starts;

 protected:
  sc_time on_item(const Token<ScreenLine>& t, const sc_time& start) override {
    starts.push_back(start);
    return ready_after_latency(start) + timing().cycles(static_cast<std::uint64_t>(t.item.x0 % 7));
  }
};

struct Params {
  int period_ps, latency, ii, almost_full;
};

// One set of modules (each chain needs its own: the modules keep state).
struct Modules {
  ToyInput input;
  std::vector<std::unique_ptr<ToyUnit>> units;
  ToyPairs pairs;
  ToyRaster raster;
  StageChain<double> chain;

  static std::unique_ptr<StageTiming> timing(const std::string& name, const Params& p) {
    StageParams s = testing::stage_params(name, sc_time(p.period_ps, sc_core::SC_PS), static_cast<unsigned>(p.latency),
                                          static_cast<unsigned>(p.ii));
    s.almost_full = static_cast<unsigned>(p.almost_full);
    return make_stage_timing(TimingLevel::lt, s);
  }
  Modules(const std::string& prefix, const std::vector<Params>& p)
      : input((prefix + "_input").c_str(), timing("input", p[0])),
        pairs((prefix + "_pairs").c_str(), timing("pairs", p[p.size() - 2])),
        raster((prefix + "_raster").c_str(), timing("raster", p.back())) {
    for (std::size_t k = 1; k + 2 < p.size(); ++k)
      units.push_back(std::make_unique<ToyUnit>((prefix + "_unit" + std::to_string(k)).c_str(),
                                                timing("unit", p[k]), static_cast<int>(k)));
    chain.input = &input;
    for (auto& u : units) chain.units.push_back(u.get());
    chain.float_to_int = &pairs;
    chain.rasterizer = &raster;
  }
};

template <class M>
void expect_same_counters(const M& a, const M& b, const std::string& what) {
  const StageCounters &x = a.counters(), &y = b.counters();
  EXPECT_EQ(x.items_in, y.items_in) << what;
  EXPECT_EQ(x.items_out, y.items_out) << what;
  EXPECT_EQ(x.busy_cycles, y.busy_cycles) << what;
  EXPECT_EQ(x.stall_in_cycles, y.stall_in_cycles) << what;
  EXPECT_EQ(x.stall_out_cycles, y.stall_out_cycles) << what;
  EXPECT_EQ(x.max_fifo_occupancy, y.max_fifo_occupancy) << what;
}

TEST(LtChain, SolvesWhatTheStampChainSolves) {
  std::mt19937 rng(7);
  for (int round = 0; round < 12; ++round) {
    const int units = round % 4;  // none to three units
    std::vector<Params> p;
    for (int k = 0; k < units + 3; ++k) {
      const int latency = 1 + static_cast<int>(rng() % 6);
      p.push_back(Params{1000 + static_cast<int>(rng() % 5000), latency, 1 + static_cast<int>(rng() % latency),
                         1 + static_cast<int>(rng() % (round < 4 ? 2 : 5))});
    }
    Modules ms("s" + std::to_string(round), p), ml("l" + std::to_string(round), p);
    StampChain<double> stamp(ms.chain);
    LtChain<double> lt(ml.chain);
    const auto always = [](const sc_time&) { return true; };
    sc_time t = sc_core::SC_ZERO_TIME;
    for (int n = 0; n < 400; ++n) {
      Token<HostVertex> tok;
      const unsigned r = rng() % 40;
      tok.kind = n == 0 ? TokenKind::frame_start : r == 0 ? TokenKind::fence : r == 1 ? TokenKind::frame_end
                                                                             : TokenKind::item;
      tok.item.x = static_cast<float>(rng() % 30);
      t += sc_time(static_cast<double>(rng() % 3 == 0 ? rng() % 200000 : rng() % 3000), sc_core::SC_PS);
      Token<HostVertex> a = tok, b = tok;
      a.t = std::max(t, stamp.input.in.room());
      b.t = std::max(t, lt.input.room());
      ASSERT_EQ(a.t, b.t) << "round " << round << ", token " << n << ": the input's room";
      stamp.input.in.put(a.t);
      stamp.enter(a);
      stamp.advance(always);
      lt.enter(b);
    }
    stamp.publish();
    lt.publish();
    const std::string what = "round " + std::to_string(round);
    expect_same_counters(ms.input, ml.input, what + " input");
    for (std::size_t k = 0; k < ms.units.size(); ++k) expect_same_counters(*ms.units[k], *ml.units[k], what + " unit");
    expect_same_counters(ms.pairs, ml.pairs, what + " pairs");
    expect_same_counters(ms.raster, ml.raster, what + " raster");
    EXPECT_EQ(ms.raster.starts, ml.raster.starts) << what;
    EXPECT_GT(ml.raster.starts.size(), 20u) << what << ": lines reach the end";
  }
}

}  // namespace
}  // namespace gfx::pipeline
