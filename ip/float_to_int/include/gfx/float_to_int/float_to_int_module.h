// SPDX-License-Identifier: Apache-2.0
// Block 6, float to integer, as a SystemC stage: screen-space endpoints in,
// integer lines (x: 9 bit, y: 8 bit) out to the rasterizer. The clipper
// always passes a line's two endpoints one after the other, so this stage
// pairs them back into a line.
#pragma once

#include <optional>

#include "gfx/float_to_int/float_to_int.h"
#include "gfx/numeric/float_flags.h"
#include "gfx/pipeline/kernels.h"
#include "gfx/pipeline/stage_module.h"

namespace gfx::float_to_int {

// Fixed at elaboration: the screen the coordinates saturate to.
struct FloatToIntParams {
  Resolution resolution;
};

template <class T>
class FloatToIntModule : public pipeline::StageModule<pipeline::Vertex<T>, pipeline::ScreenLine> {
  using Base = pipeline::StageModule<pipeline::Vertex<T>, pipeline::ScreenLine>;

 public:
  using Params = FloatToIntParams;
  struct Stats {
    numeric::FloatFlags flags;  // the floor's (invalid for NaN and +-inf)
    SaturationCounts saturation;
  };

  FloatToIntModule(sc_core::sc_module_name name, std::unique_ptr<pipeline::StageTiming> timing, const Params& params)
      : Base(name, std::move(timing)), params_(params) {}

  const Params& params() const { return params_; }
  const Stats& stats() const { return stats_; }

 protected:
  sc_core::sc_time on_item(const pipeline::Token<pipeline::Vertex<T>>& token, const sc_core::sc_time& start) override {
    if (!first_) {
      first_ = token.item;
    } else {
      const pipeline::Line<T> line{first_->v, token.item.v, first_->color};
      first_.reset();
      this->emit(pipeline::to_screen_line(params_.resolution, line, stats_.saturation, stats_.flags),
                 this->ready_after_latency(start));
    }
    return this->busy_ii(start);
  }

 private:
  const Params params_;
  Stats stats_;
  std::optional<pipeline::Vertex<T>> first_;
};

}  // namespace gfx::float_to_int
