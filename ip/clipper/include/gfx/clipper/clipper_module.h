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

template <class T>
class ClipperModule : public pipeline::StageModule<pipeline::Vertex<T>, pipeline::Vertex<T>> {
  using Base = pipeline::StageModule<pipeline::Vertex<T>, pipeline::Vertex<T>>;

 public:
  numeric::FloatFlags flags;
  ClipVolume<T> volume{Volume::perspective, numeric::NumberFormat<T>::zero()};
  bool line_strip = false;
  // 2D mode (CONTROL.MODE_2D): lines clipped against `window` (the screen)
  // with the 2D Cohen-Sutherland clipper instead of the volume.
  bool mode_2d = false;
  ClipWindow<T> window{};
  ClipperCounters lines;

  ClipperModule(sc_core::sc_module_name name, std::unique_ptr<pipeline::StageTiming> timing)
      : Base(name, std::move(timing)) {}

  // CONTROL.LINE_STRIP written inside a frame while the pipeline is drained
  // (no vertex in flight): the frame goes on in the new primitive mode.
  void set_line_strip_now(bool strip) {
    if (assembler_.pending()) ++lines.vertices_unpaired;
    line_strip = strip;
    assembler_ = pipeline::LineAssembler<T>(strip);
  }

 protected:
  sc_core::sc_time on_item(const pipeline::Token<pipeline::Vertex<T>>& token, const sc_core::sc_time& start) override {
    const auto line = assembler_.push(token.item);
    if (line) {
      ++lines.lines_in;
      const auto c = mode_2d ? pipeline::clip_2d(window, *line, flags) : pipeline::clip(volume, *line, flags);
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
    assembler_ = pipeline::LineAssembler<T>(line_strip);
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
    if (assembler_.pending()) ++lines.vertices_unpaired;
    assembler_.reset();
    return Base::on_frame_end(token, start);
  }

 private:
  pipeline::LineAssembler<T> assembler_{false};
};

}  // namespace gfx::clipper
