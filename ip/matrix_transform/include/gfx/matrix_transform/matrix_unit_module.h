// SPDX-License-Identifier: Apache-2.0
// A matrix transformation unit as a SystemC stage (thesis Fig. 3.3 and
// Appendix A): the world, view, projection and screen units are four
// instances. The matrix is written row by row from the register bank
// (matrix_sel, matrix_waddr, matrix_wdata); normalisation by w adds the
// divider's latency (the VHDL LATENCY generic) when it is on. In 2D mode the
// unit is bypassed.
#pragma once

#include <algorithm>
#include <array>

#include "gfx/matrix_transform/matrix_batch.h"
#include "gfx/matrix_transform/matrix_unit.h"
#include "gfx/numeric/float_flags.h"
#include "gfx/pipeline/kernels.h"
#include "gfx/pipeline/look_ahead.h"
#include "gfx/pipeline/stage_module.h"

namespace gfx::matrix_transform {

// Fixed at elaboration (no template parameter: the top and the one-unit
// bench make them from the config for every number format).
struct MatrixUnitParams {
  unsigned divide_latency_cycles = 16;  // the divider's LATENCY generic
};
// The frame mode, from CONTROL.
struct MatrixUnitMode {
  bool normalize = false;  // divide by w (CONTROL.NORM_*)
  // 2D mode (CONTROL.MODE_2D): the unit is bypassed; a vertex passes
  // untouched, one cycle through the bypass multiplexer.
  bool bypass = false;
};

template <class T>
class MatrixUnitModule : public pipeline::StageModule<pipeline::Vertex<T>, pipeline::Vertex<T>> {
  using Base = pipeline::StageModule<pipeline::Vertex<T>, pipeline::Vertex<T>>;

 public:
  using Params = MatrixUnitParams;
  using Mode = MatrixUnitMode;
  struct Stats {
    numeric::FloatFlags flags;  // what its multipliers, adders and divider raised
  };

  MatrixUnitModule(sc_core::sc_module_name name, std::unique_ptr<pipeline::StageTiming> timing, const Params& params)
      : Base(name, std::move(timing)), params_(params), divide_time_(this->timing().cycles(params.divide_latency_cycles)) {
    soft_reset();
  }

  const Params& params() const { return params_; }
  const Stats& stats() const { return stats_; }
  const Mat4<T>& matrix() const { return matrix_; }
  const Mode& mode() const { return mode_; }
  // At a frame start, and at a mode change inside a drained frame.
  void set_mode(const Mode& mode) {
    mode_ = mode;
    matrix_changed();
  }
  // CONTROL.SOFT_RESET: the identity matrix, no divide by w.
  void soft_reset() {
    matrix_ = {};
    for (int r = 0; r < 4; ++r) matrix_[r][r] = numeric::NumberFormat<T>::one();
    mode_.normalize = false;
    matrix_changed();
  }

  // One row from the host (float32), through the 32-to-18-bit converters;
  // their flags go to `conversion_flags` (the input stage's, as in reference).
  void load_row(unsigned row, const std::array<float, 4>& values, numeric::FloatFlags& conversion_flags) {
    for (int c = 0; c < 4; ++c) matrix_[row & 3u][c] = numeric::NumberFormat<T>::from_float(values[c], conversion_flags);
    matrix_changed();
  }

  // The batch through this unit in the batch kernel (matrix_batch.h), bit
  // and flag for flag what on_item computes item by item.
  bool prepares_in_batch() const override { return true; }
  bool look_ahead(const pipeline::Vertex<T>* in, std::size_t n, pipeline::Vertex<T>* out,
                  const pipeline::LookAheadIndex& index = {}) override {
    if (mode_.bypass || n == 0) {
      ahead_.reset(0);
      return Base::look_ahead(in, n, out, index);
    }
    ahead_.reset(n, index);
    this->set_prepared(&ahead_, &stats_.flags, ready_time(sc_core::SC_ZERO_TIME), this->timing().ii());
    pipeline::Vertex<T>* v = ahead_.inputs();
    pipeline::Vertex<T>* r = ahead_.outputs();
    // A vertex worked out before (memo_) is taken from there, one that
    // came earlier in these n from that one; the others go through the
    // kernel.
    using Memo = pipeline::ResultMemo<numeric::Vec4<T>, numeric::Vec4<T>>;
    misses_.clear();
    sames_.clear();
    memo_.begin();
    for (std::size_t k = 0; k < n; ++k) {
      v[k] = in[k];
      r[k].color = in[k].color;
      const typename Memo::Probe p = memo_.probe(v[k].v, static_cast<std::uint32_t>(misses_.size()));
      if (p.found == Memo::Found::hit) {
        r[k].v = *p.out;
      } else if (p.found == Memo::Found::same) {
        sames_.push_back({k, p.miss});
      } else {
        misses_.push_back({k, p.slot});
      }
    }
    const std::size_t m = misses_.size();
    if (m > 0) {
      numeric::FloatFlags sum;
      const BatchStage<T> stage{&batch_unit(), &sum};
      cols_.resize(8 * m);
      T* c = cols_.data();
      const VertexColumns<T> a{c, c + m, c + 2 * m, c + 3 * m}, b{c + 4 * m, c + 5 * m, c + 6 * m, c + 7 * m};
      for (std::size_t j = 0; j < m; ++j) {
        const numeric::Vec4<T>& x = v[misses_[j].k].v;
        a.x[j] = x.x;
        a.y[j] = x.y;
        a.z[j] = x.z;
        a.w[j] = x.w;
      }
      flagged_.clear();
      transform_batch(&stage, 1, ConstVertexColumns<T>(a), b, m, BatchPath::simd_skip, &flagged_);
      auto f = flagged_.begin();  // in index order
      for (std::size_t j = 0; j < m; ++j) {
        const std::size_t k = misses_[j].k;
        r[k].v = numeric::Vec4<T>{b.x[j], b.y[j], b.z[j], b.w[j]};
        if (f != flagged_.end() && f->index == j) {
          ahead_.set_flags(k, f->stage[0]);
          ++f;
        } else {
          memo_.fill(misses_[j].slot, static_cast<std::uint32_t>(j), r[k].v);
        }
      }
      for (const Same& d : sames_) {
        r[d.k].v = r[misses_[d.miss].k].v;
        if (flagged_.empty()) continue;
        const auto g = std::lower_bound(flagged_.begin(), flagged_.end(), std::size_t{d.miss},
                                        [](const FlaggedVertex& v, std::size_t j) { return v.index < j; });
        if (g != flagged_.end() && g->index == d.miss) ahead_.set_flags(d.k, g->stage[0]);
      }
    }
    if (out) std::copy(r, r + n, out);
    return true;
  }

 protected:
  sc_core::sc_time on_item(const pipeline::Token<pipeline::Vertex<T>>& token, const sc_core::sc_time& start) override {
    if (mode_.bypass) {
      const sc_core::sc_time next = start + this->timing().cycles(1);
      this->emit(token.item, next);
      return next;
    }
    const sc_core::sc_time ready = ready_time(start);
    if (const pipeline::Vertex<T>* r = ahead_.find(token.item, token.seq, stats_.flags)) {
      this->emit(*r, ready);
    } else {
      this->emit(transform_one(token.item), ready);
    }
    return this->busy_ii(start);
  }

 private:
  // When a vertex started at `start` leaves the unit: its latency, and the
  // divider's when normalising by w.
  sc_core::sc_time ready_time(const sc_core::sc_time& start) const {
    sc_core::sc_time ready = this->ready_after_latency(start);
    if (mode_.normalize) ready += divide_time_;
    return ready;
  }

  // One vertex in the batch kernel (matrix_batch.h: bit for bit and flag
  // for flag transform_vertex's result, at a fraction of its cost in
  // float18), through the unit prepared once a matrix or mode.
  const BatchUnit<T>& batch_unit() {
    if (!unit_ready_) {
      unit_ = BatchUnit<T>(matrix_, mode_.normalize);
      unit_ready_ = true;
    }
    return unit_;
  }
  // Out of line: the items found among the prepared ones (most, at lt) keep
  // on_item's frame small.
  __attribute__((noinline)) pipeline::Vertex<T> transform_one(const pipeline::Vertex<T>& item) {
    const BatchStage<T> stage{&batch_unit(), &stats_.flags};
    T x = item.v.x, y = item.v.y, z = item.v.z, w = item.v.w;
    const VertexColumns<T> c{&x, &y, &z, &w};
    transform_batch(&stage, 1, ConstVertexColumns<T>(c), c, 1, BatchPath::simd_skip);
    return pipeline::Vertex<T>{numeric::Vec4<T>{x, y, z, w}, item.color};
  }

  // What the kernel was prepared for and what was looked ahead were for
  // the matrix and mode before.
  void matrix_changed() {
    unit_ready_ = false;
    ahead_.reset(0);
    memo_.clear();
  }

  const Params params_;
  const sc_core::sc_time divide_time_;  // the divider's latency, in the unit's cycles
  Stats stats_;
  Mat4<T> matrix_{};
  Mode mode_;
  BatchUnit<T> unit_;  // matrix_ and mode_.normalize prepared for the kernel, if unit_ready_
  bool unit_ready_ = false;
  pipeline::LookAhead<pipeline::Vertex<T>, pipeline::Vertex<T>> ahead_;  // what take_prepared() finds
  pipeline::ResultMemo<numeric::Vec4<T>, numeric::Vec4<T>> memo_{11};  // results that raised no flag
  struct Miss {
    std::size_t k;     // item k of the look-ahead, not in memo_: to the kernel
    std::size_t slot;  // its slot in memo_
  };
  std::vector<Miss> misses_;
  struct Same {
    std::size_t k;       // item k of the look-ahead ...
    std::uint32_t miss;  // ... is the same vertex as item misses_[miss].k
  };
  std::vector<Same> sames_;
  std::vector<T> cols_;
  std::vector<FlaggedVertex> flagged_;
};

}  // namespace gfx::matrix_transform
