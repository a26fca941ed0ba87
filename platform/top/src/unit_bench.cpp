// SPDX-License-Identifier: Apache-2.0
// measure_unit_alone: one stage module behind its clocked driver, fed back
// to back by a source at its clock, its results taken at once (see
// unit_bench.h).
#include "gfx/top/unit_bench.h"

#include <algorithm>
#include <functional>
#include <memory>

#include "gfx/log/log.h"
#include "gfx/pipeline/cycle_engine.h"
#include "gfx/top/accelerator.h"
#include "gfx/top/stage_params.h"

namespace gfx::top {

namespace {

using pipeline::HostVertex;
using pipeline::ScreenLine;
using pipeline::Token;
using pipeline::Vertex;

template <class Item>
Token<Item> item_token(const Item& v) {
  Token<Item> t;
  t.item = v;
  return t;
}

// Runs `module` alone on `items` tokens from make(k); fills the timing part.
template <class In, class Out>
UnitThroughput run_alone(pipeline::StageModule<In, Out>& module, const config::Config& cfg, const std::string& stage,
                         std::size_t items, const std::function<Token<In>(std::size_t)>& make) {
  const pipeline::StageParams p = detail::stage_params(cfg, stage);
  tlm::tlm_fifo<pipeline::Batch<In>> unused("unused_fifo", 1);  // the shell's port, idle at cycle level
  module.in(unused);
  pipeline::CycleFifo<Token<In>> fifo(stage, p.fifo_depth, p.almost_full);
  auto driver = pipeline::make_cycle_stage<In, Out>(module, fifo, nullptr);
  pipeline::CycleSource<Token<In>> source("source", p.period.value(), fifo);
  fifo.connect(&source, driver.get());
  pipeline::CycleScheduler scheduler;
  scheduler.add(*driver);
  scheduler.add(source);
  pipeline::CycleEngine engine("unit_engine", scheduler);
  std::size_t k = 0;
  source.feed([&](Token<In>& t) {
    if (k == items) return false;
    t = make(k++);
    return true;
  });
  gfx::log::take_systemc_reports();  // SystemC's info reports at level info of module systemc
  sc_core::sc_start();
  engine.finish();

  const pipeline::CycleCounters& c = driver->counters();
  UnitThroughput u;
  u.stage = stage;
  u.clock = cfg.ip.stage(stage).clock;
  u.clock_mhz = cfg.platform.clocks.mhz(u.clock);
  u.items = items;
  u.results = c.sent;
  u.cycles = c.first_accept_cycle == pipeline::kNever ? 0 : c.done_cycle - c.first_accept_cycle;
  u.sim_seconds = static_cast<double>(u.cycles) * p.period.to_seconds();
  return u;
}

template <class T>
UnitThroughput measure(const config::Config& cfg, const std::string& stage, std::size_t items, int line_pixels) {
  using F = numeric::NumberFormat<T>;
  const auto timing = [&] { return pipeline::make_stage_timing(pipeline::TimingLevel::cycle, detail::stage_params(cfg, stage)); };
  numeric::FloatFlags flags;
  auto vertex = [&](float x, float y, float z) {
    return item_token(Vertex<T>{{F::from_float(x, flags), F::from_float(y, flags), F::from_float(z, flags), F::one()}, 0x3ffffu});
  };

  if (stage == "input") {
    input_converter::InputConverterModule<T> m("input", timing());
    return run_alone<HostVertex, Vertex<T>>(m, cfg, stage, items, [](std::size_t k) {
      return item_token(HostVertex{0.25f * static_cast<float>(k % 4), 0.5f, -0.5f, 1.0f, 0x3ffffu});
    });
  }
  if (stage == "world" || stage == "view" || stage == "projection" || stage == "screen") {
    // identity, no divide
    matrix_transform::MatrixUnitModule<T> m(stage.c_str(), timing(), detail::matrix_unit_params(cfg, stage));
    return run_alone<Vertex<T>, Vertex<T>>(m, cfg, stage, items, [&](std::size_t k) {
      return vertex(0.1f * static_cast<float>(k % 8), -0.2f, -0.5f);
    });
  }
  if (stage == "clipper") {
    // perspective volume: |x|, |y| <= -z, -1 <= z <= 0
    clipper::ClipperModule<T> m("clipper", timing(), detail::clipper_params(cfg));
    return run_alone<Vertex<T>, Vertex<T>>(m, cfg, stage, items, [&](std::size_t k) {
      return vertex(k % 2 == 0 ? -0.2f : 0.2f, 0.1f, -0.5f);
    });
  }
  if (stage == "float_to_int") {
    float_to_int::FloatToIntModule<T> m("float_to_int", timing(), detail::float_to_int_params(cfg));
    return run_alone<Vertex<T>, ScreenLine>(m, cfg, stage, items, [&](std::size_t k) {
      return vertex(static_cast<float>(k % 300), static_cast<float>(k % 200), 0.5f);
    });
  }
  // The rasterizer, writing through the ZBT's rasterizer port.
  zbt::Zbt ram("zbt", detail::zbt_config(cfg));
  rasterizer::RasterizerModule m("rasterizer", timing(), ram, detail::rasterizer_params(cfg));
  const int w = m.params().width, h = m.params().height;
  UnitThroughput u = run_alone<ScreenLine, int>(m, cfg, stage, items, [&](std::size_t k) {
    const int y = static_cast<int>(k % static_cast<std::size_t>(h));
    const int x = line_pixels == 1 ? static_cast<int>(k % static_cast<std::size_t>(w)) : 0;
    return item_token(ScreenLine{x, y, x + line_pixels - 1, y, 0x3ffffu});
  });
  u.pixels = m.stats().pixels_written;
  return u;
}

}  // namespace

UnitThroughput measure_unit_alone(const config::Config& cfg, const std::string& stage, std::size_t items,
                                  int line_pixels) {
  const auto& names = config::stage_names();
  if (std::find(names.begin(), names.end(), stage) == names.end())
    throw config::InputError("--stage", 0, stage, "no such stage (input, world, view, clipper, projection, screen, "
                                                  "float_to_int, rasterizer)");
  if (items == 0) throw config::InputError("--items", 0, "", "must be at least 1");
  if (line_pixels < 1 || line_pixels > cfg.platform.resolution.width)
    throw config::InputError("--line-pixels", 0, "",
                             "must be between 1 and the frame width (" + std::to_string(cfg.platform.resolution.width) +
                                 ")");
  return numeric::dispatch_format(cfg.platform.number_format, [&](auto tag) {
    using T = typename decltype(tag)::type;
    return measure<T>(cfg, stage, items, line_pixels);
  });
}

}  // namespace gfx::top
