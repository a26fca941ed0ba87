// A matrix transformation unit as a SystemC stage (thesis Fig. 3.3 and
// Appendix A): the world, view, projection and screen units are four
// instances. The matrix is written row by row from the register bank
// (matrix_sel, matrix_waddr, matrix_wdata); normalisation by w adds the
// divider's latency (the VHDL LATENCY generic) when it is on. In 2D mode the
// unit is bypassed.
#pragma once

#include <array>

#include "gfx/matrix_transform/matrix_unit.h"
#include "gfx/numeric/float_flags.h"
#include "gfx/pipeline/kernels.h"
#include "gfx/pipeline/stage_module.h"

namespace gfx::matrix_transform {

template <class T>
class MatrixUnitModule : public pipeline::StageModule<pipeline::Vertex<T>, pipeline::Vertex<T>> {
  using Base = pipeline::StageModule<pipeline::Vertex<T>, pipeline::Vertex<T>>;

 public:
  numeric::FloatFlags flags;
  Mat4<T> matrix{};
  bool normalize = false;
  unsigned divide_latency_cycles = 16;
  // 2D mode (CONTROL.MODE_2D): the unit is bypassed; a vertex passes
  // untouched, one cycle through the bypass multiplexer.
  bool bypass = false;

  MatrixUnitModule(sc_core::sc_module_name name, std::unique_ptr<pipeline::StageTiming> timing)
      : Base(name, std::move(timing)) {
    for (int r = 0; r < 4; ++r) matrix[r][r] = numeric::NumberFormat<T>::one();
  }

  // One row from the host (float32), through the 32-to-18-bit converters;
  // their flags go to `conversion_flags` (the input stage's, as in reference).
  void load_row(unsigned row, const std::array<float, 4>& values, numeric::FloatFlags& conversion_flags) {
    for (int c = 0; c < 4; ++c) matrix[row & 3u][c] = numeric::NumberFormat<T>::from_float(values[c], conversion_flags);
  }

 protected:
  sc_core::sc_time on_item(const pipeline::Token<pipeline::Vertex<T>>& token, const sc_core::sc_time& start) override {
    if (bypass) {
      const sc_core::sc_time next = start + this->timing().cycles(1);
      this->emit(token.item, next);
      return next;
    }
    const unsigned extra = normalize ? divide_latency_cycles : 0;
    this->emit(pipeline::transform_vertex(matrix, normalize, token.item, flags),
               this->ready_after_latency(start) + this->timing().cycles(extra));
    return this->busy_ii(start);
  }
};

}  // namespace gfx::matrix_transform
