// SPDX-License-Identifier: Apache-2.0
// Block 10, the 32-bit to 18-bit converters, as a SystemC stage: host
// float32 vertices (x, y, z, w) in, vertices in the configured number format
// out (thesis: "host floats enter as IEEE float32 and are converted").
#pragma once

#include "gfx/numeric/float_flags.h"
#include "gfx/pipeline/kernels.h"
#include "gfx/pipeline/look_ahead.h"
#include "gfx/pipeline/stage_module.h"

namespace gfx::input_converter {

template <class T>
class InputConverterModule : public pipeline::StageModule<pipeline::HostVertex, pipeline::Vertex<T>> {
  using Base = pipeline::StageModule<pipeline::HostVertex, pipeline::Vertex<T>>;

 public:
  struct Stats {
    numeric::FloatFlags flags;  // the 32-to-18-bit converters'
  };

  InputConverterModule(sc_core::sc_module_name name, std::unique_ptr<pipeline::StageTiming> timing)
      : Base(name, std::move(timing)) {}

  const Stats& stats() const { return stats_; }

  // lt: the batch converted ahead, so that the matrix units can prepare
  // theirs from it (look_ahead.h).
  bool look_ahead(const pipeline::HostVertex* in, std::size_t n, pipeline::Vertex<T>* out,
                  const pipeline::LookAheadIndex& index = {}) override {
    ahead_.reset(n, index);
    this->set_prepared(&ahead_, &stats_.flags, this->timing().latency(), this->timing().ii());
    for (std::size_t k = 0; k < n; ++k) {
      numeric::FloatFlags f;
      ahead_.inputs()[k] = in[k];
      out[k] = pipeline::convert_input<T>(in[k], f);
      ahead_.outputs()[k] = out[k];
      if (f.any()) ahead_.set_flags(k, f);
    }
    return n > 0;
  }

 protected:
  sc_core::sc_time on_item(const pipeline::Token<pipeline::HostVertex>& token, const sc_core::sc_time& start) override {
    if (const pipeline::Vertex<T>* r = ahead_.find(token.item, token.seq, stats_.flags)) {
      this->emit(*r, this->ready_after_latency(start));
    } else {
      this->emit(pipeline::convert_input<T>(token.item, stats_.flags), this->ready_after_latency(start));
    }
    return this->busy_ii(start);
  }

 private:
  Stats stats_;
  pipeline::LookAhead<pipeline::HostVertex, pipeline::Vertex<T>> ahead_;
};

}  // namespace gfx::input_converter
