// SPDX-License-Identifier: Apache-2.0
// Block 7, the rasterizer, as a SystemC stage (thesis Table 4.1): integer
// lines in, pixels out into the ZBT frame buffer through the ZBT's rasterizer
// port. A line costs `latency_cycles` of set-up (thesis: 10) and then
// `cycles_per_pixel` a pixel, or longer when the ZBT makes it wait. At a
// frame start it clears the frame to the background colour (two pixels a
// 36-bit word, through the ZBT's clear port); at a frame end it reports the
// frame done once its last pixel has landed.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "gfx/pipeline/items.h"
#include "gfx/pipeline/stage_module.h"
#include "gfx/rasterizer/line_indices.h"
#include "gfx/zbt/zbt.h"

namespace gfx::rasterizer {

class RasterizerModule : public pipeline::StageModule<pipeline::ScreenLine, int> {
  using Base = pipeline::StageModule<pipeline::ScreenLine, int>;

 public:
  // Fixed at elaboration: the frame's size and the pixel rate.
  struct Params {
    int width = 320;
    int height = 240;
    unsigned cycles_per_pixel = 1;
  };
  // What it drew, for stats.json and the STATUS counters.
  struct Stats {
    std::uint64_t pixels_written = 0;
    std::uint64_t lines_drawn = 0;
  };

  // Set once by the owner after construction, as it binds the ports: they
  // are where the rasterizer reports to it, not how it draws.
  // Called at the simulated time the frame's last pixel landed.
  std::function<void()> on_frame_done;
  // Called at the simulated time a fence arrives, i.e. every line sent before
  // it is in the frame buffer (the pipeline is drained up to the fence).
  std::function<void()> on_fence_done;

  RasterizerModule(sc_core::sc_module_name name, std::unique_ptr<pipeline::StageTiming> timing, zbt::Zbt& zbt,
                   const Params& params)
      : Base(name, std::move(timing)), params_(params), zbt_(zbt) {}

  const Params& params() const { return params_; }
  const Stats& stats() const { return stats_; }
  std::uint32_t words_per_frame() const {
    return static_cast<std::uint32_t>((static_cast<std::uint64_t>(params_.width) * params_.height + 1) / 2);
  }
  // The frame mode: where the next frame (its clear at frame start, its
  // pixels) starts in the ZBT; 0, or words_per_frame() for the second buffer.
  void set_frame_base(std::uint32_t word) { frame_base_word_ = word; }
  std::uint32_t frame_base_word() const { return frame_base_word_; }

 protected:
  sc_core::sc_time on_item(const pipeline::Token<pipeline::ScreenLine>& token, const sc_core::sc_time& start) override {
    const pipeline::ScreenLine& l = token.item;
    // The buffer only grows: a line is written over the previous one's
    // pixels, with no allocation or per-pixel size check.
    const std::size_t n = static_cast<std::size_t>(line_pixel_count(l.x0, l.y0, l.x1, l.y1));
    if (pixels_.size() < n) pixels_.resize(n);
    zbt::PixelWrite* out = pixels_.data();
    draw_line_indices(l.x0, l.y0, l.x1, l.y1, frame_base_word_ * 2, static_cast<std::uint32_t>(params_.width),
                      [&](std::uint32_t index) { *out++ = zbt::PixelWrite{index, l.color}; });
    ++stats_.lines_drawn;
    stats_.pixels_written += n;
    this->timing().counters.items_out += n;
    const sc_core::sc_time setup_done = this->ready_after_latency(start);
    const sc_core::sc_time drawn =
        setup_done + this->timing().cycles(static_cast<std::uint64_t>(n) * params_.cycles_per_pixel);
    const sc_core::sc_time landed = zbt_.write_pixels(zbt::Port::rasterizer, pixels_.data(), n, setup_done);
    return std::max(drawn, landed);
  }
  sc_core::sc_time on_frame_start(const pipeline::Token<pipeline::ScreenLine>& token,
                                  const sc_core::sc_time& start) override {
    return zbt_.clear(token.background_word, words_per_frame(), start, frame_base_word_);
  }
  sc_core::sc_time on_frame_end(const pipeline::Token<pipeline::ScreenLine>&, const sc_core::sc_time& start) override {
    if (on_frame_done) this->timing().call_at(start, on_frame_done);  // at the frame's end in simulated time
    return start;
  }
  sc_core::sc_time on_fence(const pipeline::Token<pipeline::ScreenLine>&, const sc_core::sc_time& start) override {
    if (on_fence_done) this->timing().call_at(start, on_fence_done);  // at the drain in simulated time
    return start;
  }

 private:
  const Params params_;
  Stats stats_;
  std::uint32_t frame_base_word_ = 0;
  zbt::Zbt& zbt_;
  std::vector<zbt::PixelWrite> pixels_;
};

}  // namespace gfx::rasterizer
