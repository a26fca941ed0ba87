// SPDX-License-Identifier: Apache-2.0
// Stage kernels: what each pipeline stage does to one item, in the configured
// number format, by calling the blocks' algorithm cores. The reference
// pipeline calls these in a loop; the SystemC stage modules call the same
// functions and add time, so every fidelity level draws the same pixels.
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string_view>

#include "gfx/clipper/clip_line.h"
#include "gfx/clipper/clip_line_2d.h"
#include "gfx/float_to_int/float_to_int.h"
#include "gfx/matrix_transform/matrix_batch.h"
#include "gfx/matrix_transform/matrix_unit.h"
#include "gfx/numeric/float_flags.h"
#include "gfx/numeric/number_format.h"
#include "gfx/pipeline/items.h"

namespace gfx::pipeline {

// Block 10: the 32-bit to 18-bit converters (float32 to T).
template <class T>
Vertex<T> convert_input(const HostVertex& h, numeric::FloatFlags& flags) {
  return {matrix_transform::vertex_from_float<T>(h.x, h.y, h.z, h.w, flags), h.color};
}

// Blocks 1, 2, 4, 5: a matrix transformation unit (world, view, projection,
// screen), with or without the normalisation by w.
template <class T>
Vertex<T> transform_vertex(const matrix_transform::Mat4<T>& m, bool normalize, const Vertex<T>& in,
                           numeric::FloatFlags& flags) {
  return {matrix_transform::transform(m, in.v, normalize, flags), in.color};
}

// Blocks 1, 2, 4, 5 over a batch: in[0 .. n) through stages[0 .. count)
// (1 to 4 units, each with its stage's flags; matrix_batch.h) into out (may
// be in), colours passed on. Bit for bit and flag for flag the same as
// transform_vertex on each vertex, unit after unit.
template <class T>
void transform_vertices(const matrix_transform::BatchStage<T>* stages, int count, const Vertex<T>* in,
                        Vertex<T>* out, std::size_t n,
                        matrix_transform::BatchPath path = matrix_transform::BatchPath::simd_skip) {
  constexpr std::size_t kChunk = 128;
  T c[4][kChunk];
  for (std::size_t i = 0; i < n; i += kChunk) {
    const std::size_t m = std::min(kChunk, n - i);
    for (std::size_t j = 0; j < m; ++j) {
      c[0][j] = in[i + j].v.x;
      c[1][j] = in[i + j].v.y;
      c[2][j] = in[i + j].v.z;
      c[3][j] = in[i + j].v.w;
    }
    const matrix_transform::VertexColumns<T> cols{c[0], c[1], c[2], c[3]};
    matrix_transform::transform_batch(stages, count, matrix_transform::ConstVertexColumns<T>(cols), cols, m, path);
    for (std::size_t j = 0; j < m; ++j) {
      out[i + j].v = {c[0][j], c[1][j], c[2][j], c[3][j]};
      out[i + j].color = in[i + j].color;
    }
  }
}

// Pairs vertices into lines: line list (v0 v1, v2 v3, ...) or line strip
// (v0 v1, v1 v2, ...). The clipper's input side.
template <class T>
class LineAssembler {
 public:
  explicit LineAssembler(bool strip = false) : strip_(strip) {}
  void reset() { have_ = false; }
  std::optional<Line<T>> push(const Vertex<T>& v) {
    if (!have_) {
      first_ = v;
      have_ = true;
      return std::nullopt;
    }
    Line<T> l{first_.v, v.v, v.color};
    if (strip_) first_ = v;
    else have_ = false;
    return l;
  }
  bool pending() const { return have_ && !strip_; }  // a dangling list vertex

 private:
  bool strip_;
  bool have_ = false;
  Vertex<T> first_{};
};

// Block 3: the clipper. Returns the accepted (possibly clipped) line, or
// nothing with the rejection reason set.
template <class T>
struct ClipOutcome {
  std::optional<Line<T>> line;
  bool clipped = false;
  std::string_view reject_reason;
};

template <class T>
ClipOutcome<T> clip(const clipper::ClipVolume<T>& volume, const Line<T>& in, numeric::FloatFlags& flags) {
  const auto r = clipper::clip_line(in.p0, in.p1, volume, flags);
  ClipOutcome<T> out;
  if (clipper::is_drawn(r.status)) {
    out.line = Line<T>{r.p0, r.p1, in.color};
    out.clipped = r.status == clipper::ClipStatus::clipped;
  } else {
    out.reject_reason = clipper::reason_name(r.status);
  }
  return out;
}

// Block 3 in 2D mode (CONTROL.MODE_2D): the line's x, y clipped against the
// screen window; z and w pass through (0 and 1 as the host sent them).
template <class T>
ClipOutcome<T> clip_2d(const clipper::ClipWindow<T>& window, const Line<T>& in, numeric::FloatFlags& flags) {
  const auto r = clipper::clip_line_2d(clipper::Vec2<T>{in.p0.x, in.p0.y}, clipper::Vec2<T>{in.p1.x, in.p1.y}, window,
                                       flags);
  ClipOutcome<T> out;
  if (clipper::is_drawn(r.status)) {
    Line<T> l = in;
    l.p0.x = r.p0.x;
    l.p0.y = r.p0.y;
    l.p1.x = r.p1.x;
    l.p1.y = r.p1.y;
    out.line = l;
    out.clipped = r.status == clipper::ClipStatus::clipped;
  } else {
    out.reject_reason = clipper::reason_name(r.status);
  }
  return out;
}

// Block 6: float to integer (x: 9 bit, y: 8 bit by default).
template <class T>
ScreenLine to_screen_line(const float_to_int::Resolution& res, const Line<T>& in,
                          float_to_int::SaturationCounts& sat, numeric::FloatFlags& flags) {
  const auto a = float_to_int::to_pixel(in.p0.x, in.p0.y, res, sat, flags);
  const auto b = float_to_int::to_pixel(in.p1.x, in.p1.y, res, sat, flags);
  return {a.x, a.y, b.x, b.y, in.color};
}

}  // namespace gfx::pipeline
