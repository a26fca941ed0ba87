// Accelerator<T> member definitions; included by the one .cpp per number
// format that instantiates it (src/accelerator_<format>.cpp).
#pragma once

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "gfx/log/log.h"
#include "gfx/pipeline/cycle_engine.h"
#include "gfx/top/accelerator.h"
#include "gfx/top/zbt_monitor.h"

namespace gfx::top {

namespace detail {

inline sc_core::sc_time period_of(double mhz) { return sc_core::sc_time(1000.0 / mhz, sc_core::SC_NS); }

// FIFO capacity seen by the producer: at `at` the FIFO holds tokens and the
// producer stops at almost_full (pix_ready = not almost_full); at `lt` it
// holds batches, and a few are enough to keep every stage busy (the bound
// in time is the stamps' business: link_lt).
inline int fifo_capacity(pipeline::TimingLevel level, const config::StageTiming& s) {
  return level == pipeline::TimingLevel::at ? std::max(1, s.almost_full) : 4;
}

// A stage's timing parameters from the config (its clock, latency, ii, FIFO).
inline pipeline::StageParams stage_params(const config::Config& cfg, const std::string& stage) {
  const config::StageTiming& s = cfg.ip.stage(stage);
  pipeline::StageParams p;
  p.name = stage;
  p.period = period_of(cfg.platform.clocks.mhz(s.clock));
  p.latency_cycles = static_cast<unsigned>(s.latency_cycles);
  p.ii_cycles = static_cast<unsigned>(s.ii_cycles);
  p.fifo_depth = static_cast<unsigned>(s.fifo_depth);
  p.almost_full = static_cast<unsigned>(s.almost_full);
  return p;
}

// Fidelity lt: the timestamp bound of the FIFO from `producer` into
// `consumer` (the consumer's almost_full, as at `at`).
template <class P, class C>
void link_lt(P& producer, C& consumer, const config::StageTiming& s) {
  auto link = std::make_shared<pipeline::LtLink>(static_cast<unsigned>(std::max(1, s.almost_full)));
  producer.set_lt_out(link);
  consumer.set_lt_in(std::move(link));
}

}  // namespace detail

// Fidelity cycle: each stage's FIFO and clocked driver, the CPU as the bus
// master of the input FIFO, the ZBT monitor, and the engine, in the
// scheduler's order (downstream first; the monitor last, so it sees what
// the rasterizer booked at the same edge).
template <class T>
struct Accelerator<T>::CycleModel {
  template <class Item>
  using Fifo = pipeline::CycleFifo<pipeline::Token<Item>>;
  template <class In, class Out>
  using Stage = std::unique_ptr<pipeline::ModuleCycleStage<In, Out>>;

  pipeline::CycleScheduler scheduler;
  Fifo<pipeline::HostVertex> f_input;
  Fifo<Vtx> f_world, f_view, f_clipper, f_projection, f_screen, f_float_to_int;
  Fifo<pipeline::ScreenLine> f_rasterizer;
  Stage<pipeline::HostVertex, Vtx> input;
  Stage<Vtx, Vtx> world, view, clipper, projection, screen;
  Stage<Vtx, pipeline::ScreenLine> float_to_int;
  Stage<pipeline::ScreenLine, int> rasterizer;
  std::unique_ptr<pipeline::CycleSource<pipeline::Token<pipeline::HostVertex>>> cpu;
  std::unique_ptr<ZbtMonitor> zbt;
  std::unique_ptr<pipeline::CycleEngine> engine;

  template <class Item>
  static Fifo<Item> make_fifo(const config::Config& cfg, const std::string& s) {
    const auto& p = cfg.ip.stage(s);
    return Fifo<Item>(s, static_cast<unsigned>(p.fifo_depth), static_cast<unsigned>(p.almost_full));
  }

  explicit CycleModel(const config::Config& cfg)
      : f_input(make_fifo<pipeline::HostVertex>(cfg, "input")),
        f_world(make_fifo<Vtx>(cfg, "world")),
        f_view(make_fifo<Vtx>(cfg, "view")),
        f_clipper(make_fifo<Vtx>(cfg, "clipper")),
        f_projection(make_fifo<Vtx>(cfg, "projection")),
        f_screen(make_fifo<Vtx>(cfg, "screen")),
        f_float_to_int(make_fifo<Vtx>(cfg, "float_to_int")),
        f_rasterizer(make_fifo<pipeline::ScreenLine>(cfg, "rasterizer")) {}
};

template <class T>
pipeline::StageParams Accelerator<T>::params(const std::string& stage) const {
  return detail::stage_params(cfg_, stage);
}

template <class T>
Accelerator<T>::Accelerator(sc_core::sc_module_name name, const config::Config& cfg, pipeline::TimingLevel level,
                            const AcceleratorOptions& options)
    : sc_core::sc_module(name),
      cfg_(cfg),
      level_(level),
      zbt_("zbt",
           [&] {
             zbt::ZbtConfig z;
             z.words = cfg.ip.zbt.words;
             z.clock_period = detail::period_of(cfg.platform.clocks.zbt_mhz);
             return z;
           }()),
      f_input_("input_fifo", detail::fifo_capacity(level, cfg.ip.stage("input"))),
      f_world_("world_fifo", detail::fifo_capacity(level, cfg.ip.stage("world"))),
      f_view_("view_fifo", detail::fifo_capacity(level, cfg.ip.stage("view"))),
      f_clipper_("clipper_fifo", detail::fifo_capacity(level, cfg.ip.stage("clipper"))),
      f_projection_("projection_fifo", detail::fifo_capacity(level, cfg.ip.stage("projection"))),
      f_screen_("screen_fifo", detail::fifo_capacity(level, cfg.ip.stage("screen"))),
      f_float_to_int_("float_to_int_fifo", detail::fifo_capacity(level, cfg.ip.stage("float_to_int"))),
      f_rasterizer_("rasterizer_fifo", detail::fifo_capacity(level, cfg.ip.stage("rasterizer"))),
      input_("input", pipeline::make_stage_timing(level, params("input"))),
      float_to_int_("float_to_int", pipeline::make_stage_timing(level, params("float_to_int"))),
      rasterizer_("rasterizer", pipeline::make_stage_timing(level, params("rasterizer")), zbt_) {
  // Elaborate the units of the plan and chain them: each one's output is the
  // input FIFO of the next unit elaborated.
  const program::ElaborationPlan& plan = options.plan;
  auto matrix_unit = [&](bool on, const char* n, Fifo<Vtx>& fifo, std::unique_ptr<matrix_transform::MatrixUnitModule<T>>& u) {
    if (!on) return;
    u = std::make_unique<matrix_transform::MatrixUnitModule<T>>(n, pipeline::make_stage_timing(level, params(n)));
    u->divide_latency_cycles = static_cast<unsigned>(cfg.ip.stage(n).divide_latency_cycles);
    links_.push_back(Link{n, u.get(), &fifo});
  };
  matrix_unit(plan.world, "world", f_world_, world_);
  matrix_unit(plan.view, "view", f_view_, view_);
  if (plan.clipper) {
    clipper_ = std::make_unique<clipper::ClipperModule<T>>("clipper", pipeline::make_stage_timing(level, params("clipper")));
    links_.push_back(Link{"clipper", clipper_.get(), &f_clipper_});
  }
  matrix_unit(plan.projection, "projection", f_projection_, projection_);
  matrix_unit(plan.screen, "screen", f_screen_, screen_);
  input_.in(f_input_);
  input_.out(links_.empty() ? f_float_to_int_ : *links_.front().fifo);
  for (std::size_t k = 0; k < links_.size(); ++k) {
    links_[k].module->in(*links_[k].fifo);
    links_[k].module->out(k + 1 < links_.size() ? *links_[k + 1].fifo : f_float_to_int_);
  }
  float_to_int_.in(f_float_to_int_);
  float_to_int_.out(f_rasterizer_);
  rasterizer_.in(f_rasterizer_);
  if (level == pipeline::TimingLevel::lt) {
    // Along the elaborated chain: each link bounded by its consumer's FIFO.
    if (links_.empty()) {
      detail::link_lt(input_, float_to_int_, cfg.ip.stage("float_to_int"));
    } else {
      detail::link_lt(input_, *links_.front().module, cfg.ip.stage(links_.front().name));
      for (std::size_t k = 0; k + 1 < links_.size(); ++k)
        detail::link_lt(*links_[k].module, *links_[k + 1].module, cfg.ip.stage(links_[k + 1].name));
      detail::link_lt(*links_.back().module, float_to_int_, cfg.ip.stage("float_to_int"));
    }
    detail::link_lt(float_to_int_, rasterizer_, cfg.ip.stage("rasterizer"));
    // The CPU's writes into the input FIFO: a full FIFO holds the bus access.
    lt_cpu_link_ = std::make_shared<pipeline::LtLink>(static_cast<unsigned>(std::max(1, cfg.ip.stage("input").almost_full)));
    input_.set_lt_in(lt_cpu_link_);
  }

  float_to_int_.resolution = float_to_int::Resolution{cfg.platform.resolution.width, cfg.platform.resolution.height};
  rasterizer_.width = cfg.platform.resolution.width;
  rasterizer_.height = cfg.platform.resolution.height;
  rasterizer_.cycles_per_pixel = static_cast<unsigned>(std::max(0, cfg.ip.stage("rasterizer").cycles_per_pixel));
  const std::uint64_t buffers = cfg.display.double_buffer ? 2 : 1;
  if (buffers * rasterizer_.words_per_frame() > cfg.ip.zbt.words)
    throw cfg.error_at("ip.zbt.words", "the ZBT is too small for the frame buffer(s) at this resolution");
  rasterizer_.on_frame_done = [this] { frame_finished(); };
  rasterizer_.on_fence_done = [this] {
    drained_at_ = fence_at_;
    fence_pending_ = false;
  };

  if (cfg.display.mode == config::DisplayMode::timed) {
    dvi::DviConfig d;
    d.drive_signals = level == pipeline::TimingLevel::cycle;  // hsync_n, vsync_n, data_en at their pixel-clock edges
    d.timing.pixel_clock_hz = static_cast<std::uint64_t>(cfg.platform.clocks.vga_mhz * 1e6 + 0.5);
    d.timing.source_width = static_cast<std::uint32_t>(cfg.platform.resolution.width);
    d.timing.source_height = static_cast<std::uint32_t>(cfg.platform.resolution.height);
    // Double buffering: frame 0 is drawn into buffer 0 while the display
    // shows buffer 1 (cleared to black), until the first swap.
    if (cfg.display.double_buffer) d.base_word = rasterizer_.words_per_frame();
    if (options.on_scan_out) dvi_sink_ = std::make_unique<dvi::DviSink>(options.on_scan_out, false);
    try {
      dvi_ = std::make_unique<dvi::DviController>("dvi", zbt_, d, dvi_sink_.get());
    } catch (const std::invalid_argument& e) {
      throw cfg.error_at("display.mode", std::string("timed scan-out at 640 x 480 needs a resolution that divides it: ") +
                                             e.what());
    }
  }
  options_ = options;
  if (level_ == pipeline::TimingLevel::cycle) build_cycle_model();
  if (options_.trace) setup_trace();
}

template <class T>
Accelerator<T>::~Accelerator() = default;

template <class T>
void Accelerator<T>::build_cycle_model() {
  cycle_ = std::make_unique<CycleModel>(cfg_);
  CycleModel& m = *cycle_;
  using pipeline::make_cycle_stage;
  // The elaborated units in order, each with its cycle FIFO and driver slot.
  struct CycleLink {
    VertexStage* module;
    typename CycleModel::template Fifo<Vtx>* fifo;
    typename CycleModel::template Stage<Vtx, Vtx>* stage;
  };
  std::vector<CycleLink> chain;
  for (const Link& l : links_) {
    if (l.name == "world") chain.push_back({l.module, &m.f_world, &m.world});
    if (l.name == "view") chain.push_back({l.module, &m.f_view, &m.view});
    if (l.name == "clipper") chain.push_back({l.module, &m.f_clipper, &m.clipper});
    if (l.name == "projection") chain.push_back({l.module, &m.f_projection, &m.projection});
    if (l.name == "screen") chain.push_back({l.module, &m.f_screen, &m.screen});
  }
  auto next_fifo = [&](std::size_t k) { return k < chain.size() ? chain[k].fifo : &m.f_float_to_int; };
  m.input = make_cycle_stage(input_, m.f_input, next_fifo(0));
  for (std::size_t k = 0; k < chain.size(); ++k)
    *chain[k].stage = make_cycle_stage(*chain[k].module, *chain[k].fifo, next_fifo(k + 1));
  m.float_to_int = make_cycle_stage(float_to_int_, m.f_float_to_int, &m.f_rasterizer);
  m.rasterizer = make_cycle_stage<pipeline::ScreenLine, int>(rasterizer_, m.f_rasterizer, nullptr);
  m.cpu = std::make_unique<pipeline::CycleSource<pipeline::Token<pipeline::HostVertex>>>(
      "cpu", input_.timing().params().period.value(), m.f_input);
  m.zbt = std::make_unique<ZbtMonitor>(zbt_.clock_period().value(), zbt_.arbiter());

  m.f_input.connect(m.cpu.get(), m.input.get());
  pipeline::Clocked* producer = m.input.get();
  for (const CycleLink& l : chain) {
    l.fifo->connect(producer, l.stage->get());
    producer = l.stage->get();
  }
  m.f_float_to_int.connect(producer, m.float_to_int.get());
  m.f_rasterizer.connect(m.float_to_int.get(), m.rasterizer.get());

  m.scheduler.set_skip_idle(options_.cycle_skip_idle);
  m.scheduler.add(*m.rasterizer);
  m.scheduler.add(*m.float_to_int);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) m.scheduler.add(**it->stage);  // downstream first
  for (pipeline::Clocked* c : std::initializer_list<pipeline::Clocked*>{m.input.get(), m.cpu.get(), m.zbt.get()})
    m.scheduler.add(*c);
  m.engine = std::make_unique<pipeline::CycleEngine>("cycle_engine", m.scheduler);
  pipeline::CycleEngine* engine = m.engine.get();
  m.cpu->on_pushed = [engine](std::uint64_t) { engine->pushed(); };
}

template <class T>
void Accelerator<T>::setup_trace() {
  pipeline::TraceRecorder& r = *options_.trace;
  std::vector<std::string> stages{"input"};
  for (const Link& l : links_) stages.push_back(l.name);
  stages.insert(stages.end(), {"float_to_int", "rasterizer"});
  std::vector<int> stage_tids;
  for (const std::string& s : stages) stage_tids.push_back(r.add_stage_track(s));
  for (const std::string& s : stages) fifo_tids_.push_back(r.add_fifo_track(s));
  r.note("fidelity", level_ == pipeline::TimingLevel::cycle ? "cycle" : "at");
  for (std::size_t k = 0; k < stages.size(); ++k) {
    const auto& p = cfg_.ip.stage(stages[k]);
    r.note(stages[k] + "_clock_mhz", std::to_string(cfg_.platform.clocks.mhz(p.clock)));
  }
  if (level_ == pipeline::TimingLevel::cycle) {
    CycleModel& m = *cycle_;
    pipeline::CycleTrace ct{&r, sc_core::sc_get_time_resolution().to_seconds() * 1e6};
    auto stage_trace = [&](auto& stage, std::size_t k) {
      using Tok = std::decay_t<decltype(stage->input().front())>;
      stage->trace_to(ct, stage_tids[k], [](const Tok& t) { return pipeline::token_kind_name(t.kind); });
      stage->input().trace_to(ct, fifo_tids_[k]);
    };
    std::size_t k = 0;
    stage_trace(m.input, k++);
    for (auto* st : {&m.world, &m.view, &m.clipper, &m.projection, &m.screen})
      if (*st) stage_trace(*st, k++);
    stage_trace(m.float_to_int, k++);
    stage_trace(m.rasterizer, k++);
    return;
  }
  if (level_ != pipeline::TimingLevel::at) return;  // lt: stamps, not a timeline
  std::size_t k = 0;
  input_.set_trace(&r, stage_tids[k++]);
  for (const Link& l : links_) l.module->set_trace(&r, stage_tids[k++]);
  float_to_int_.set_trace(&r, stage_tids[k++]);
  rasterizer_.set_trace(&r, stage_tids[k++]);
  fifo_levels_.assign(stages.size(), 0);
  for (int tid : fifo_tids_) r.fifo_level(tid, 0.0, 0);
  SC_METHOD(sample_fifos);
  sensitive << f_input_.ok_to_get() << f_input_.ok_to_put();
  for (const Link& l : links_) sensitive << l.fifo->ok_to_get() << l.fifo->ok_to_put();
  sensitive << f_float_to_int_.ok_to_get() << f_float_to_int_.ok_to_put() << f_rasterizer_.ok_to_get()
            << f_rasterizer_.ok_to_put();
  dont_initialize();
}

template <class T>
void Accelerator<T>::sample_fifos() {
  std::vector<int> used{f_input_.used()};
  for (const Link& l : links_) used.push_back(l.fifo->used());
  used.insert(used.end(), {f_float_to_int_.used(), f_rasterizer_.used()});
  const double now_us = sc_core::sc_time_stamp().to_seconds() * 1e6;
  for (std::size_t k = 0; k < fifo_levels_.size(); ++k) {
    if (used[k] == fifo_levels_[k]) continue;
    fifo_levels_[k] = used[k];
    options_.trace->fifo_level(fifo_tids_[k], now_us, static_cast<std::uint64_t>(std::max(0, used[k])));
  }
}

template <class T>
void Accelerator<T>::end_of_run() {
  if (!cycle_) return;
  CycleModel& m = *cycle_;
  m.engine->finish();
  gfx::log::get("cycle").debug("cycle: {} activations, {} passes, {} evaluations", m.engine->activations(),
                          m.scheduler.passes(), m.scheduler.evaluations());
  const std::uint64_t end = sc_core::sc_time_stamp().value();
  for (auto* s : {m.world.get(), m.view.get(), m.clipper.get(), m.projection.get(), m.screen.get()})
    if (s) s->close_trace(end);
  m.input->close_trace(end);
  m.float_to_int->close_trace(end);
  m.rasterizer->close_trace(end);
  auto occupancy = [](auto& module, const auto& fifo) { module.timing().counters.max_fifo_occupancy = fifo.max_level(); };
  auto publish = [&](auto& stage, auto* module, const auto& fifo) {
    if (!module) return;
    pipeline::publish_counters(*stage, *module);
    occupancy(*module, fifo);
  };
  publish(m.input, &input_, m.f_input);
  publish(m.world, world_.get(), m.f_world);
  publish(m.view, view_.get(), m.f_view);
  publish(m.clipper, clipper_.get(), m.f_clipper);
  publish(m.projection, projection_.get(), m.f_projection);
  publish(m.screen, screen_.get(), m.f_screen);
  publish(m.float_to_int, &float_to_int_, m.f_float_to_int);
  publish(m.rasterizer, &rasterizer_, m.f_rasterizer);
}

template <class T>
void Accelerator<T>::trace_vcd(sc_core::sc_trace_file* tf) {
  if (!cycle_) throw std::logic_error("VCD tracing needs fidelity cycle");
  CycleModel& m = *cycle_;
  m.scheduler.set_skip_idle(false);  // the signals as they are at every edge
  auto stage = [&](const auto& st, const auto& fifo, const std::string& n) {
    sc_core::sc_trace(tf, fifo.probe().level, n + ".fifo_level");
    sc_core::sc_trace(tf, fifo.probe().ready, n + ".in_ready");
    sc_core::sc_trace(tf, st->probe().valid, n + ".out_valid");
    sc_core::sc_trace(tf, st->probe().busy, n + ".busy");
    sc_core::sc_trace(tf, st->probe().stall_out, n + ".stall_out");
  };
  stage(m.input, m.f_input, "input");
  if (m.world) stage(m.world, m.f_world, "world");
  if (m.view) stage(m.view, m.f_view, "view");
  if (m.clipper) stage(m.clipper, m.f_clipper, "clipper");
  if (m.projection) stage(m.projection, m.f_projection, "projection");
  if (m.screen) stage(m.screen, m.f_screen, "screen");
  stage(m.float_to_int, m.f_float_to_int, "float_to_int");
  stage(m.rasterizer, m.f_rasterizer, "rasterizer");
  sc_core::sc_trace(tf, m.cpu->pending_flag(), "cpu.pix_valid");
  sc_core::sc_trace(tf, m.zbt->granted(), "zbt.granted");
  for (zbt::Port p : zbt::kAllPorts)
    sc_core::sc_trace(tf, m.zbt->accesses()[static_cast<std::size_t>(p)], std::string("zbt.") + zbt::to_string(p) + "_accesses");
  if (dvi_) {
    sc_core::sc_trace(tf, dvi_->hsync_n, "dvi.hsync_n");
    sc_core::sc_trace(tf, dvi_->vsync_n, "dvi.vsync_n");
    sc_core::sc_trace(tf, dvi_->data_en, "dvi.data_en");
  }
}

template <class T>
std::vector<matrix_transform::MatrixUnitModule<T>*> Accelerator<T>::matrix_units() const {
  std::vector<matrix_transform::MatrixUnitModule<T>*> u;
  for (auto* p : {world_.get(), view_.get(), projection_.get(), screen_.get()})
    if (p) u.push_back(p);
  return u;
}

template <class T>
void Accelerator<T>::soft_reset() {
  for (auto* unit : matrix_units()) {
    unit->matrix = {};
    for (int r = 0; r < 4; ++r) unit->matrix[r][r] = numeric::NumberFormat<T>::one();
    unit->normalize = false;
  }
}

template <class T>
void Accelerator<T>::load_matrix_row(register_bank::MatrixSel matrix, unsigned row, const std::array<float, 4>& values) {
  // A unit that is not elaborated takes no rows (its converters are not
  // there either); the scene does not use it.
  matrix_transform::MatrixUnitModule<T>* unit = nullptr;
  switch (matrix) {
    case register_bank::MatrixSel::world: unit = world_.get(); break;
    case register_bank::MatrixSel::view: unit = view_.get(); break;
    case register_bank::MatrixSel::projection: unit = projection_.get(); break;
    case register_bank::MatrixSel::screen: unit = screen_.get(); break;
  }
  if (unit) unit->load_row(row, values, matrix_conversion_flags_);
}

// The matrix units' divide-by-w and 2D bypass, from CONTROL (at a frame
// start and at a mode change inside a drained frame alike).
template <class T>
void Accelerator<T>::set_matrix_unit_modes(const register_bank::FrameConfig& c) {
  using register_bank::MatrixSel;
  const std::pair<matrix_transform::MatrixUnitModule<T>*, MatrixSel> units[] = {
      {world_.get(), MatrixSel::world},
      {view_.get(), MatrixSel::view},
      {projection_.get(), MatrixSel::projection},
      {screen_.get(), MatrixSel::screen}};
  for (const auto& [unit, sel] : units) {
    if (!unit) continue;
    unit->normalize = c.normalize[static_cast<unsigned>(sel)];
    unit->bypass = c.mode_2d;  // 2D mode bypasses the 3D units
  }
}

template <class T>
void Accelerator<T>::frame_start(const register_bank::FrameConfig& c) {
  using N = numeric::NumberFormat<T>;
  set_matrix_unit_modes(c);
  if (clipper_) {
    clipper_->line_strip = c.line_strip;
    clipper_->mode_2d = c.mode_2d;
    numeric::FloatFlags window_flags;  // exact constants
    clipper_->window = {N::zero(), N::zero(), N::from_double(cfg_.platform.resolution.width, window_flags),
                        N::from_double(cfg_.platform.resolution.height, window_flags)};
    switch (c.clip_volume) {
      case register_bank::ClipVolume::parallel: clipper_->volume.kind = clipper::Volume::parallel; break;
      case register_bank::ClipVolume::perspective: clipper_->volume.kind = clipper::Volume::perspective; break;
      case register_bank::ClipVolume::homogeneous: clipper_->volume.kind = clipper::Volume::homogeneous; break;
    }
    clipper_->volume.z_min = N::from_float(c.clip_zmin, clipper_->flags);
  }
  const bool back = cfg_.display.double_buffer && (frames_done_ % 2 == 1);
  rasterizer_.frame_base_word = back ? rasterizer_.words_per_frame() : 0;
  // A timed double-buffered display: the frame may not be drawn into the
  // buffer still on the screen, so FRAME_START waits (the bus access
  // stalls) until the display has swapped to the last finished frame, which
  // it does as its next frame begins (vsync): the frame rate is then capped
  // by the display's.
  if (dvi_ && cfg_.display.double_buffer) {
    while (dvi_->scan_base() == rasterizer_.frame_base_word) {
      sc_core::wait(dvi_->vsync_event());
      while (dvi_->scan_base() == rasterizer_.frame_base_word) {  // the swap latches at the first row fetch
        sc_core::wait(sc_core::sc_time(1, sc_core::SC_US));
      }
    }
  }
  background_ = c.background;
  frame_open_ = true;
  drained_at_ = vertices_in_;  // no vertex of this frame in flight yet
  fence_pending_ = false;
  drawing_ = true;
  const sc_core::sc_time t = sc_core::sc_time_stamp();
  put_input(pipeline::marker<pipeline::HostVertex>(pipeline::TokenKind::frame_start, t, c.background_word()), false);
}

template <class T>
sc_core::sc_time Accelerator<T>::put_input(pipeline::Token<pipeline::HostVertex> token, bool flush) {
  if (cycle_) {  // a bus write: waits for pix_ready at the input's clock edges
    const sc_core::sc_time at = token.t;
    cycle_->engine->post_and_wait(*cycle_->cpu, std::move(token), at);
    return at;
  }
  if (lt_cpu_link_) {  // lt: the write enters once the input stage took the token almost_full before it
    const std::uint64_t n = lt_cpu_link_->next();
    if (!lt_cpu_link_->room_known(n)) {
      if (!input_batch_.empty()) {
        f_input_.put(input_batch_);
        input_batch_.clear();
      }
      lt_cpu_link_->wait_for_room(n);  // zero simulated time
    }
    token.t = std::max(token.t, lt_cpu_link_->room_at(n));
    lt_cpu_link_->put(token.t);
  }
  const sc_core::sc_time entered = token.t;
  input_batch_.push_back(std::move(token));
  const std::size_t limit = level_ == pipeline::TimingLevel::at ? 1 : 512;
  if (flush || input_batch_.size() >= limit) {
    f_input_.put(input_batch_);  // blocks when the FIFO is full: the bus access stalls
    input_batch_.clear();
  }
  return entered;
}

template <class T>
void Accelerator<T>::push_vertex(const register_bank::HostVertex& v, sc_core::sc_time& delay) {
  ++vertices_in_;
  pipeline::Token<pipeline::HostVertex> tok;
  tok.item = pipeline::HostVertex{v.x, v.y, v.z, v.w, v.color};
  const sc_core::sc_time before = sc_core::sc_time_stamp();
  tok.t = before + delay;
  const sc_core::sc_time entered = put_input(std::move(tok), false);
  // at: time spent blocked on a full FIFO is part of the bus access.
  const sc_core::sc_time after = sc_core::sc_time_stamp();
  if (after > before) delay = std::max(sc_core::SC_ZERO_TIME, delay - (after - before));
  // lt: so is the wait for room in the stamps (the CPU's local time moves on).
  if (lt_cpu_link_ && entered > after + delay) delay = entered - after;
}

template <class T>
void Accelerator<T>::put_marker(pipeline::TokenKind kind, bool flush, sc_core::sc_time& delay) {
  const sc_core::sc_time before = sc_core::sc_time_stamp();
  const sc_core::sc_time entered = put_input(pipeline::marker<pipeline::HostVertex>(kind, before + delay), flush);
  const sc_core::sc_time after = sc_core::sc_time_stamp();
  if (after > before) delay = std::max(sc_core::SC_ZERO_TIME, delay - (after - before));
  if (lt_cpu_link_ && entered > after + delay) delay = entered - after;  // lt: held by a full input FIFO
}

template <class T>
void Accelerator<T>::check_idle(sc_core::sc_time& delay) {
  if (!frame_open_ || fence_pending_ || drained_at_ == vertices_in_) return;
  fence_pending_ = true;
  fence_at_ = vertices_in_;
  ++fences_;
  put_marker(pipeline::TokenKind::fence, true, delay);  // the fence goes at once, not with a batch
}

template <class T>
void Accelerator<T>::set_frame_mode(const register_bank::FrameConfig& c) {
  set_matrix_unit_modes(c);
  if (clipper_) {
    clipper_->set_line_strip_now(c.line_strip);
    clipper_->mode_2d = c.mode_2d;
  }
}

template <class T>
void Accelerator<T>::strip_restart(sc_core::sc_time& delay) {
  ++strip_restarts_;
  put_marker(pipeline::TokenKind::strip_restart, false, delay);
}

template <class T>
void Accelerator<T>::frame_end(sc_core::sc_time& delay) {
  frame_open_ = false;
  const sc_core::sc_time before = sc_core::sc_time_stamp();
  const sc_core::sc_time entered =
      put_input(pipeline::marker<pipeline::HostVertex>(pipeline::TokenKind::frame_end, before + delay), true);
  // cycle: the write waited for its edge, which is the end of the bus access.
  const sc_core::sc_time after = sc_core::sc_time_stamp();
  if (cycle_ && after > before) delay = std::max(sc_core::SC_ZERO_TIME, delay - (after - before));
  if (lt_cpu_link_ && entered > after + delay) delay = entered - after;
}

template <class T>
void Accelerator<T>::frame_finished() {
  CapturedFrame f;
  f.width = rasterizer_.width;
  f.height = rasterizer_.height;
  f.rgb666.resize(static_cast<std::size_t>(f.width) * f.height);
  const std::uint32_t base = rasterizer_.frame_base_word;
  for (std::size_t i = 0; i < f.rgb666.size(); ++i) {
    const std::uint64_t word = zbt_.storage().read_word(base + i / 2);
    f.rgb666[i] = (i % 2 == 0) ? zbt::even_pixel(word) : zbt::odd_pixel(word);
  }
  ++frames_done_;
  drawing_ = false;
  if (dvi_) dvi_->set_scan_base(base);  // shown from the next frame of scan-out
  if (on_frame_captured) on_frame_captured(f);
  if (on_frame_done) on_frame_done();
}

template <class T>
register_bank::Status Accelerator<T>::status() const {
  register_bank::Status s;
  s.busy = drawing_;
  s.idle = frame_open_ && drained_at_ == vertices_in_;
  if (cycle_) {
    s.fifo_level = static_cast<unsigned>(cycle_->f_input.level());
    s.fifo_full = !cycle_->f_input.ready();
    return s;
  }
  s.fifo_level = static_cast<unsigned>(std::max(0, f_input_.used()));
  s.fifo_full = f_input_.used() >= f_input_.size();
  return s;
}

template <class T>
register_bank::Counters Accelerator<T>::counters() const {
  register_bank::Counters c;
  c.vertices_in = vertices_in_;
  const clipper::ClipperCounters l = line_counts();
  c.lines_in = l.lines_in;
  c.lines_drawn = l.lines_drawn;
  c.lines_clipped = l.lines_clipped;
  for (const auto& [reason, n] : l.rejected_by_reason) c.lines_rejected += n;
  c.pixels_written = rasterizer_.pixels_written;
  numeric::FloatFlags all = matrix_conversion_flags_;
  all += input_.flags;
  for (auto* u : matrix_units()) all += u->flags;
  if (clipper_) all += clipper_->flags;
  all += float_to_int_.flags;
  c.float_overflow = all.overflow;
  c.float_underflow = all.underflow;
  c.float_invalid = all.invalid;
  c.float_div_by_zero = all.div_by_zero;
  return c;
}

template <class T>
std::uint32_t Accelerator<T>::zbt_words() const {
  return static_cast<std::uint32_t>(zbt_.storage().words());
}

template <class T>
std::uint64_t Accelerator<T>::zbt_read(std::uint32_t addr, sc_core::sc_time& delay) {
  const sc_core::sc_time at = sc_core::sc_time_stamp() + delay;
  std::uint64_t data = 0;
  const sc_core::sc_time done = zbt_.cpu_read(addr, data, at);
  if (done > at) delay += done - at;
  return data;
}

template <class T>
void Accelerator<T>::zbt_write(std::uint32_t addr, std::uint64_t data, unsigned lanes, sc_core::sc_time& delay) {
  const sc_core::sc_time at = sc_core::sc_time_stamp() + delay;
  const sc_core::sc_time done = zbt_.cpu_write(addr, data, lanes, at);
  if (done > at) delay += done - at;
}

template <class T>
clipper::ClipperCounters Accelerator<T>::line_counts() const {
  if (clipper_) return clipper_->lines;
  // No clipper: every line the input forms is drawn as it is (the plan
  // elaborates none only where no line can leave the volume).
  clipper::ClipperCounters l;
  l.lines_in = l.lines_drawn = float_to_int_.counters().items_out;
  return l;
}

template <class T>
std::vector<std::string> Accelerator<T>::modules() const {
  std::vector<std::string> m{"input"};
  for (const Link& l : links_) m.push_back(l.name);
  m.insert(m.end(), {"float_to_int", "rasterizer", "zbt"});
  if (dvi_) m.push_back("dvi");
  return m;
}

template <class T>
void Accelerator<T>::fill_stats(output::RunStats& s) const {
  auto stage = [&](const std::string& name, const pipeline::StageCounters& c, const numeric::FloatFlags& flags) {
    output::StageStats& st = s.stage(name);
    st.items_in = c.items_in;
    st.items_out = c.items_out;
    st.busy_cycles = c.busy_cycles;
    st.stall_in_cycles = c.stall_in_cycles;
    st.stall_out_cycles = c.stall_out_cycles;
    st.max_fifo_occupancy = c.max_fifo_occupancy;
    st.float_exceptions = flags;
  };
  numeric::FloatFlags input_flags = input_.flags;
  input_flags += matrix_conversion_flags_;  // the 32-to-18-bit converters of the matrix rows too
  stage("input", input_.counters(), input_flags);
  for (auto* u : {world_.get(), view_.get()})
    if (u) stage(u->basename(), u->counters(), u->flags);
  if (clipper_) stage("clipper", clipper_->counters(), clipper_->flags);
  for (auto* u : {projection_.get(), screen_.get()})
    if (u) stage(u->basename(), u->counters(), u->flags);
  stage("float_to_int", float_to_int_.counters(), float_to_int_.flags);
  stage("rasterizer", rasterizer_.counters(), numeric::FloatFlags{});
  s.vertices_in = vertices_in_;
  const clipper::ClipperCounters l = line_counts();
  s.lines_in = l.lines_in;
  s.lines_drawn = l.lines_drawn;
  s.lines_clipped = l.lines_clipped;
  for (const auto& [reason, n] : l.rejected_by_reason) s.count_rejection(reason, n);
  s.pixels_written = rasterizer_.pixels_written;
  s.coordinates_saturated = float_to_int_.saturation.total();
  if (l.vertices_unpaired) s.extra["vertices_unpaired"] = l.vertices_unpaired;
  if (fences_) s.extra["drain_checks"] = fences_;
  if (strip_restarts_) s.extra["strip_restarts"] = strip_restarts_;
  s.float_exceptions = {};
  for (const auto& st : s.stages) s.float_exceptions += st.float_exceptions;
  const zbt::ZbtStats z = zbt_.stats();
  s.zbt = output::ZbtStats{z.reads, z.writes, z.conflict_cycles};
  // Storage is allocated on first touch (ip/zbt): what the run used of the
  // modelled SRAM.
  const zbt::ZbtStorage& st = zbt_.storage();
  s.extra["zbt_storage"] = {{"words", st.words()},
                            {"page_words", st.page_words()},
                            {"pages_allocated", st.pages_allocated()},
                            {"bytes_allocated", st.bytes_allocated()},
                            {"bytes_if_allocated_whole", st.words() * sizeof(std::uint64_t)}};
  s.modules_elaborated = modules();
  if (dvi_) {
    const dvi::DviStats d = dvi_->stats();
    s.dvi = output::DviStats{d.frames, d.underruns};
  }
  if (cycle_) {
    s.extra["cycle"] = {{"zbt_granted_cycles", cycle_->zbt->busy_cycles()},
                        {"cpu_write_stall_cycles", cycle_->cpu->stall_cycles()}};
  }
}

}  // namespace gfx::top
