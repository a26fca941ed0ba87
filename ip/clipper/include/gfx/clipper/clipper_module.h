// SPDX-License-Identifier: Apache-2.0
// Block 3, the clipper, as a SystemC stage: it takes the vertex stream
// (thesis Fig. 4.10: x_in, y_in, z_in, color_in), pairs it into lines (line
// list or line strip; a strip restart token starts a new strip), clips each line (clip_line.h) and passes the two
// endpoints of every accepted line on. Each vertex accepted costs the
// stage's initiation interval (thesis: 30 cycles, 176/30 = 5.87 M vertices/s).
// Every line in is counted drawn, or rejected under its reason. In 2D mode
// the same stage clips x, y against the screen window (clip_line_2d.h).
#pragma once

#include <map>
#include <string>

#include "gfx/clipper/clip_line.h"
#include "gfx/clipper/clip_line_2d.h"
#include "gfx/numeric/float_flags.h"
#include "gfx/pipeline/kernels.h"
#include "gfx/pipeline/stage_module.h"

namespace gfx::clipper {

struct ClipperCounters {
  std::uint64_t lines_in = 0;
  std::uint64_t lines_drawn = 0;    // accepted, clipped or not
  std::uint64_t lines_clipped = 0;  // of those, clipped
  std::map<std::string, std::uint64_t> rejected_by_reason;
  std::uint64_t vertices_unpaired = 0;  // a line-list frame that ended on half a line
};

// Fixed at elaboration: the screen, the window of the 2D clipper.
struct ClipperParams {
  int width = 320;
  int height = 240;
};
// The frame mode, from CONTROL, CLIP_VOLUME and CLIP_ZMIN at a frame start.
struct ClipperMode {
  bool line_strip = false;
  // 2D mode (CONTROL.MODE_2D): lines clipped against the screen window
  // with the 2D Cohen-Sutherland clipper instead of the volume.
  bool mode_2d = false;
  Volume volume = Volume::perspective;
  float z_min = 0.0f;  // the host's float32, through the 32-to-18-bit converter
};

template <class T>
class ClipperModule : public pipeline::StageModule<pipeline::Vertex<T>, pipeline::Vertex<T>> {
  using Base = pipeline::StageModule<pipeline::Vertex<T>, pipeline::Vertex<T>>;
  using N = numeric::NumberFormat<T>;

 public:
  using Params = ClipperParams;
  using Mode = ClipperMode;
  struct Stats {
    numeric::FloatFlags flags;  // the clip arithmetic's and CLIP_ZMIN's conversion
    ClipperCounters lines;
  };

  ClipperModule(sc_core::sc_module_name name, std::unique_ptr<pipeline::StageTiming> timing, const Params& params)
      : Base(name, std::move(timing)), params_(params) {
    numeric::FloatFlags exact;  // small integers: no flag
    window_ = {N::zero(), N::zero(), N::from_double(params.width, exact), N::from_double(params.height, exact)};
  }

  const Params& params() const { return params_; }
  const Stats& stats() const { return stats_; }

  // The next frame's mode (before its frame start reaches the clipper).
  void set_frame_mode(const Mode& m) {
    line_strip_ = m.line_strip;
    mode_2d_ = m.mode_2d;
    volume_.kind = m.volume;
    volume_.z_min = N::from_float(m.z_min, stats_.flags);
  }
  // CONTROL written inside a frame while the pipeline is drained (no vertex
  // in flight): the frame goes on in the new primitive and 2D modes; the
  // volume stays the frame's.
  void set_mode_in_frame(bool line_strip, bool mode_2d) {
    if (assembler_.pending()) ++stats_.lines.vertices_unpaired;
    line_strip_ = line_strip;
    assembler_ = pipeline::LineAssembler<T>(line_strip);
    mode_2d_ = mode_2d;
  }

 protected:
  sc_core::sc_time on_item(const pipeline::Token<pipeline::Vertex<T>>& token, const sc_core::sc_time& start) override {
    const auto line = assembler_.push(token.item);
    if (line) {
      ClipperCounters& lines = stats_.lines;
      ++lines.lines_in;
      const auto c =
          mode_2d_ ? pipeline::clip_2d(window_, *line, stats_.flags) : pipeline::clip(volume_, *line, stats_.flags);
      if (c.line) {
        ++lines.lines_drawn;
        if (c.clipped) ++lines.lines_clipped;
        const sc_core::sc_time ready = this->ready_after_latency(start);
        this->emit(pipeline::Vertex<T>{c.line->p0, c.line->color}, ready);
        this->emit(pipeline::Vertex<T>{c.line->p1, c.line->color}, ready);
      } else {
        ++lines.rejected_by_reason[std::string(c.reject_reason)];
      }
    }
    return this->busy_ii(start);
  }
  sc_core::sc_time on_frame_start(const pipeline::Token<pipeline::Vertex<T>>& token,
                                  const sc_core::sc_time& start) override {
    assembler_ = pipeline::LineAssembler<T>(line_strip_);
    return Base::on_frame_start(token, start);
  }
  // STRIP_RESTART: the next vertex starts a new strip; not passed on.
  sc_core::sc_time on_strip_restart(const pipeline::Token<pipeline::Vertex<T>>&,
                                    const sc_core::sc_time& start) override {
    assembler_.reset();
    return start;
  }
  sc_core::sc_time on_frame_end(const pipeline::Token<pipeline::Vertex<T>>& token,
                                const sc_core::sc_time& start) override {
    if (assembler_.pending()) ++stats_.lines.vertices_unpaired;
    assembler_.reset();
    return Base::on_frame_end(token, start);
  }

 private:
  const Params params_;
  Stats stats_;
  ClipWindow<T> window_{};
  ClipVolume<T> volume_{Volume::perspective, N::zero()};
  bool line_strip_ = false;
  bool mode_2d_ = false;
  pipeline::LineAssembler<T> assembler_{false};
};

}  // namespace gfx::clipper
