// SPDX-License-Identifier: Apache-2.0
// Accelerator<T>'s elaboration and its AcceleratorPort (what the register
// bank drives); what it shows of a run (trace, VCD, stats) is in
// accelerator_observation.h. Included by the one .cpp per number format that
// instantiates it (accelerator_<format>.cpp).
#pragma once

#include <stdexcept>

#include "gfx/top/accelerator.h"
#include "gfx/top/stage_params.h"

namespace gfx::top {

template <class T>
std::unique_ptr<pipeline::StageTiming> Accelerator<T>::timing(pipeline::TimingLevel level,
                                                              const std::string& stage) const {
  return pipeline::make_stage_timing(level, detail::stage_params(cfg_, stage));
}

template <class T>
Accelerator<T>::Accelerator(sc_core::sc_module_name name, const config::Config& cfg, pipeline::TimingLevel level,
                            const AcceleratorOptions& options)
    : sc_core::sc_module(name),
      cfg_(cfg),
      zbt_("zbt", detail::zbt_config(cfg)),
      input_("input", timing(level, "input")),
      float_to_int_("float_to_int", timing(level, "float_to_int"), detail::float_to_int_params(cfg)),
      rasterizer_("rasterizer", timing(level, "rasterizer"), zbt_, detail::rasterizer_params(cfg)) {
  // The units between the input converter and float_to_int, in pipeline
  // order (thesis Fig. 4.1); matrix < 0 is the clipper.
  struct Unit {
    const char* name;
    bool program::ElaborationPlan::*on;
    int matrix;
  };
  using register_bank::MatrixSel;
  using Plan = program::ElaborationPlan;
  static constexpr Unit kUnits[] = {{"world", &Plan::world, static_cast<int>(MatrixSel::world)},
                                    {"view", &Plan::view, static_cast<int>(MatrixSel::view)},
                                    {"clipper", &Plan::clipper, -1},
                                    {"projection", &Plan::projection, static_cast<int>(MatrixSel::projection)},
                                    {"screen", &Plan::screen, static_cast<int>(MatrixSel::screen)}};
  // Elaborate the units of the plan; the fabric chains them (each one's
  // output is the input FIFO of the next unit elaborated).
  add_stage(input_, {&input_.stats().flags, &matrix_conversion_flags_});
  for (const Unit& u : kUnits) {
    if (!(options.plan.*u.on)) continue;
    if (u.matrix < 0) {
      clipper_ =
          std::make_unique<clipper::ClipperModule<T>>(u.name, timing(level, u.name), detail::clipper_params(cfg));
      add_stage(*clipper_, {&clipper_->stats().flags});
      chain_.units.push_back(clipper_.get());
      continue;
    }
    auto& m = matrix_[static_cast<std::size_t>(u.matrix)];
    m = std::make_unique<matrix_transform::MatrixUnitModule<T>>(u.name, timing(level, u.name),
                                                                detail::matrix_unit_params(cfg, u.name));
    add_stage(*m, {&m->stats().flags});
    chain_.units.push_back(m.get());
  }
  add_stage(float_to_int_, {&float_to_int_.stats().flags});
  add_stage(rasterizer_, {});
  chain_.input = &input_;
  chain_.float_to_int = &float_to_int_;
  chain_.rasterizer = &rasterizer_;
  pipeline::FabricOptions fabric_options;
  fabric_options.cycle_skip_idle = options.cycle_skip_idle;
  fabric_ = pipeline::make_fabric<T>(level, chain_, fabric_options);
  if (fabric_->clocked()) {
    zbt_monitor_ = std::make_unique<ZbtMonitor>(zbt_.clock_period().value(), zbt_.arbiter());
    fabric_->add_observer(*zbt_monitor_);
  }

  // The frame buffer(s) fit the ZBT: config::load_config's rule between
  // ip.zbt.words, the resolution and display.double_buffer.
  rasterizer_.on_frame_done = [this] { frame_finished(); };
  rasterizer_.on_fence_done = [this] {
    drained_at_ = fence_at_;
    fence_pending_ = false;
  };

  if (cfg.display.mode == config::DisplayMode::timed) {
    dvi::DviConfig d;
    d.drive_signals = fabric_->clocked();  // hsync_n, vsync_n, data_en at their pixel-clock edges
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
  if (options_.trace) setup_trace();
}

template <class T>
Accelerator<T>::~Accelerator() = default;

template <class T>
std::vector<matrix_transform::MatrixUnitModule<T>*> Accelerator<T>::matrix_units() const {
  std::vector<matrix_transform::MatrixUnitModule<T>*> u;
  for (const auto& p : matrix_)
    if (p) u.push_back(p.get());
  return u;
}

template <class T>
void Accelerator<T>::soft_reset() {
  fabric_->settle(nullptr);
  for (auto* unit : matrix_units()) unit->soft_reset();
}

template <class T>
void Accelerator<T>::load_matrix_row(register_bank::MatrixSel matrix, unsigned row, const std::array<float, 4>& values) {
  fabric_->settle(nullptr);  // the vertices written before it use the old matrix
  // A unit that is not elaborated takes no rows (its converters are not
  // there either); the scene does not use it.
  const auto i = static_cast<std::size_t>(matrix);
  if (i < matrix_.size() && matrix_[i]) matrix_[i]->load_row(row, values, matrix_conversion_flags_);
}

// The matrix units' divide-by-w and 2D bypass, from CONTROL (at a frame
// start and at a mode change inside a drained frame alike).
template <class T>
void Accelerator<T>::set_matrix_unit_modes(const register_bank::FrameConfig& c) {
  for (std::size_t i = 0; i < matrix_.size(); ++i) {
    if (!matrix_[i]) continue;
    // normalize by MatrixSel; 2D mode bypasses the 3D units
    matrix_[i]->set_mode({c.normalize[i], c.mode_2d});
  }
}

template <class T>
void Accelerator<T>::frame_start(const register_bank::FrameConfig& c) {
  fabric_->settle(nullptr);
  set_matrix_unit_modes(c);
  if (clipper_) {
    clipper::ClipperMode m;
    m.line_strip = c.line_strip;
    m.mode_2d = c.mode_2d;
    switch (c.clip_volume) {
      case register_bank::ClipVolume::parallel: m.volume = clipper::Volume::parallel; break;
      case register_bank::ClipVolume::perspective: m.volume = clipper::Volume::perspective; break;
      case register_bank::ClipVolume::homogeneous: m.volume = clipper::Volume::homogeneous; break;
    }
    m.z_min = c.clip_zmin;
    clipper_->set_frame_mode(m);
  }
  const bool back = cfg_.display.double_buffer && (frames_done_ % 2 == 1);
  rasterizer_.set_frame_base(back ? rasterizer_.words_per_frame() : 0);
  // A timed double-buffered display: the frame may not be drawn into the
  // buffer still on the screen, so FRAME_START waits (the bus access
  // stalls) until the display has swapped to the last finished frame, which
  // it does as its next frame begins (vsync): the frame rate is then capped
  // by the display's.
  if (dvi_ && cfg_.display.double_buffer) {
    while (dvi_->scan_base() == rasterizer_.frame_base_word()) {
      sc_core::wait(dvi_->vsync_event());
      while (dvi_->scan_base() == rasterizer_.frame_base_word()) {  // the swap latches at the first row fetch
        sc_core::wait(sc_core::sc_time(1, sc_core::SC_US));
      }
    }
  }
  background_ = c.background;
  frame_open_ = true;
  drained_at_ = vertices_in_;  // no vertex of this frame in flight yet
  fence_pending_ = false;
  drawing_ = true;
  sc_core::sc_time no_delay = sc_core::SC_ZERO_TIME;
  cpu_write(pipeline::marker<pipeline::HostVertex>(pipeline::TokenKind::frame_start, {}, c.background_word()), false,
            no_delay);
}

template <class T>
void Accelerator<T>::cpu_write(pipeline::Token<pipeline::HostVertex>&& token, bool end_transfer,
                               sc_core::sc_time& delay) {
  fabric_->cpu_write(std::move(token), end_transfer, delay);
}

template <class T>
void Accelerator<T>::push_vertex(const register_bank::HostVertex& v, sc_core::sc_time& delay) {
  ++vertices_in_;
  pipeline::Token<pipeline::HostVertex> tok;
  tok.item = pipeline::HostVertex{v.x, v.y, v.z, v.w, v.color};
  cpu_write(std::move(tok), false, delay);
}

template <class T>
void Accelerator<T>::put_marker(pipeline::TokenKind kind, bool end_transfer, sc_core::sc_time& delay) {
  cpu_write(pipeline::marker<pipeline::HostVertex>(kind, {}), end_transfer, delay);
}

template <class T>
void Accelerator<T>::check_idle(sc_core::sc_time& delay) {
  fabric_->settle(&delay);
  if (!frame_open_ || fence_pending_ || drained_at_ == vertices_in_) return;
  fence_pending_ = true;
  fence_at_ = vertices_in_;
  ++fences_;
  put_marker(pipeline::TokenKind::fence, true, delay);  // the fence goes at once, not with a batch
}

template <class T>
void Accelerator<T>::set_frame_mode(const register_bank::FrameConfig& c) {
  fabric_->settle(nullptr);
  set_matrix_unit_modes(c);
  if (clipper_) clipper_->set_mode_in_frame(c.line_strip, c.mode_2d);
}

template <class T>
void Accelerator<T>::strip_restart(sc_core::sc_time& delay) {
  ++strip_restarts_;
  put_marker(pipeline::TokenKind::strip_restart, false, delay);
}

template <class T>
void Accelerator<T>::frame_end(sc_core::sc_time& delay) {
  frame_open_ = false;
  put_marker(pipeline::TokenKind::frame_end, true, delay);
}

template <class T>
void Accelerator<T>::frame_finished() {
  DrawnFrame f;
  f.width = rasterizer_.params().width;
  f.height = rasterizer_.params().height;
  f.rgb666.resize(static_cast<std::size_t>(f.width) * f.height);
  const std::uint32_t base = rasterizer_.frame_base_word();
  for (std::size_t i = 0; i < f.rgb666.size(); ++i) {
    const std::uint64_t word = zbt_.storage().read_word(base + i / 2);
    f.rgb666[i] = (i % 2 == 0) ? zbt::even_pixel(word) : zbt::odd_pixel(word);
  }
  ++frames_done_;
  drawing_ = false;
  if (dvi_) dvi_->set_scan_base(base);  // shown from the next frame of scan-out
  if (on_frame_drawn) on_frame_drawn(f);
  if (on_frame_done) on_frame_done();
}

template <class T>
register_bank::Status Accelerator<T>::status() const {
  fabric_->settle(nullptr);
  register_bank::Status s;
  s.busy = drawing_;
  s.idle = frame_open_ && drained_at_ == vertices_in_;
  const pipeline::InputFifoState f = fabric_->input_fifo();
  s.fifo_level = f.level;
  s.fifo_full = f.full;
  return s;
}

template <class T>
register_bank::Counters Accelerator<T>::counters() const {
  fabric_->settle(nullptr);
  register_bank::Counters c;
  c.vertices_in = vertices_in_;
  const clipper::ClipperCounters l = line_counts();
  c.lines_in = l.lines_in;
  c.lines_drawn = l.lines_drawn;
  c.lines_clipped = l.lines_clipped;
  for (const auto& [reason, n] : l.rejected_by_reason) c.lines_rejected += n;
  c.pixels_written = rasterizer_.stats().pixels_written;
  numeric::FloatFlags all;
  for (const StageRow& st : stages_) all += st.float_exceptions();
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
  fabric_->settle(&delay);
  const sc_core::sc_time at = sc_core::sc_time_stamp() + delay;
  std::uint64_t data = 0;
  const sc_core::sc_time done = zbt_.cpu_read(addr, data, at);
  if (done > at) delay += done - at;
  return data;
}

template <class T>
void Accelerator<T>::zbt_write(std::uint32_t addr, std::uint64_t data, unsigned lanes, sc_core::sc_time& delay) {
  fabric_->settle(&delay);
  const sc_core::sc_time at = sc_core::sc_time_stamp() + delay;
  const sc_core::sc_time done = zbt_.cpu_write(addr, data, lanes, at);
  if (done > at) delay += done - at;
}

template <class T>
clipper::ClipperCounters Accelerator<T>::line_counts() const {
  if (clipper_) return clipper_->stats().lines;
  // No clipper: every line the input forms is drawn as it is (the plan
  // elaborates none only where no line can leave the volume).
  clipper::ClipperCounters l;
  l.lines_in = l.lines_drawn = float_to_int_.counters().items_out;
  return l;
}

}  // namespace gfx::top
