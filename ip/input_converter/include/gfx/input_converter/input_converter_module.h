// Block 10, the 32-bit to 18-bit converters, as a SystemC stage: host
// float32 vertices (x, y, z, w) in, vertices in the configured number format
// out (thesis: "host floats enter as IEEE float32 and are converted").
#pragma once

#include "gfx/numeric/float_flags.h"
#include "gfx/pipeline/kernels.h"
#include "gfx/pipeline/stage_module.h"

namespace gfx::input_converter {

template <class T>
class InputConverterModule : public pipeline::StageModule<pipeline::HostVertex, pipeline::Vertex<T>> {
  using Base = pipeline::StageModule<pipeline::HostVertex, pipeline::Vertex<T>>;

 public:
  numeric::FloatFlags flags;

  InputConverterModule(sc_core::sc_module_name name, std::unique_ptr<pipeline::StageTiming> timing)
      : Base(name, std::move(timing)) {}

 protected:
  sc_core::sc_time on_item(const pipeline::Token<pipeline::HostVertex>& token, const sc_core::sc_time& start) override {
    this->emit(pipeline::convert_input<T>(token.item, flags), this->ready_after_latency(start));
    return this->busy_ii(start);
  }
};

}  // namespace gfx::input_converter
