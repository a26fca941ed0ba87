// SPDX-License-Identifier: Apache-2.0
// One object of one frame at fidelity `reference`: what streaming its
// vertices one by one through the stage kernels gives (the same frame buffer
// writes in the same order, the same counts, the same flags per stage),
// computed per distinct position.
//
// Every unit up to float to integer is a pure function of its input: the
// input converters of the host vertex, world and view of the converted
// vertex, the clipper's outcodes of the view-space vertex, projection, screen
// and float to integer of an endpoint the clipper accepted unchanged. So each
// distinct position goes through them once per frame (the matrix units in
// SIMD batches, matrix_batch.h), and what a vertex raises is counted as often
// as the vertex is sent (input .. clipper's input) or drawn as an endpoint of
// a line the clipper accepted whole (projection .. float to integer). Only
// the vertices that raise a flag carry their own flags (FlaggedVertex); the
// rest raise none. A line the clipper must cut (outcodes neither both zero
// nor sharing a bit) takes the per-item kernels from the clipper on, at its
// place in the stream, as before.
//
// The pixels: an object's lines all have its colour, so the frame is the
// union of their pixels, in whatever order they are written. Each line
// drawn whole writes its interior pixels (draw_line_interior) and each
// vertex at the end of such a line is written once, after the lines,
// instead of once for every line that ends there; the pixel counts are
// draw_line's, line by line, as before.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gfx/frame_buffer/frame_buffer.h"
#include "gfx/matrix_transform/matrix_batch.h"
#include "gfx/output/stats.h"
#include "gfx/pipeline/kernels.h"
#include "gfx/program/elaboration_plan.h"
#include "gfx/program/scene_program.h"
#include "gfx/rasterizer/line_interior.h"

namespace gfx::reference::detail {

using numeric::FloatFlags;
using output::StageStats;

inline void add_times(FloatFlags& to, const FloatFlags& f, std::uint64_t n) {
  to.overflow += f.overflow * n;
  to.underflow += f.underflow * n;
  to.invalid += f.invalid * n;
  to.div_by_zero += f.div_by_zero * n;
}

inline void add_times(float_to_int::SaturationCounts& to, const float_to_int::SaturationCounts& s, std::uint64_t n) {
  to.x_low += s.x_low * n;
  to.x_high += s.x_high * n;
  to.y_low += s.y_low * n;
  to.y_high += s.y_high * n;
  to.non_finite += s.non_finite * n;
}

// The stages a run reports (a unit the plan leaves out points at a dummy).
struct Stages {
  StageStats *input, *world, *view, *clip, *projection, *screen, *f2i, *raster;
};

// A frame's view, projection and screen units, prepared for batches, and
// its clip volume.
template <class T>
struct FrameUnits {
  matrix_transform::BatchUnit<T> view, projection, screen;
  clipper::ClipVolume<T> volume{};
};

// Per object: how many vertices and lines a frame sends (constant over the
// frames), how often each position is sent (counted when a flag needs it),
// and the per-frame scratch, kept to save allocations.
template <class T>
class ObjectPass {
 public:
  ObjectPass(const program::SceneObject& ob, bool strip) : ob_(ob), strip_(strip) {
    if (strip) {
      for (const auto& st : ob.strips) sent_ += st.size(), lines_ += st.empty() ? 0 : st.size() - 1;
    } else {
      sent_ = 2 * ob.edges.size();
      lines_ = ob.edges.size();
    }
  }

  // The object's lines of this frame, drawn into fb in stream order, counted
  // into stats, st and sat. draw_cut(line) takes a view-space line the
  // clipper must cut through the per-item kernels (clipper, projection,
  // screen, float to integer, rasterizer), counting as it goes.
  template <class DrawCut>
  void run(const matrix_transform::BatchUnit<T>& world, const FrameUnits<T>& u, const program::ObjectSetup& setup,
           const program::ElaborationPlan& plan, const Stages& st, output::RunStats& stats,
           float_to_int::SaturationCounts& sat, const float_to_int::Resolution& res, frame_buffer::FrameBuffer& fb,
           DrawCut&& draw_cut);

 private:
  using Cols = matrix_transform::VertexColumns<T>;
  void view_space(const matrix_transform::BatchUnit<T>& world, const FrameUnits<T>& u,
                  const program::ElaborationPlan& plan, const Stages& st);
  void screen_space(const FrameUnits<T>& u, const program::ElaborationPlan& plan, const float_to_int::Resolution& res);
  // How often each position is sent a frame (counted at the first call).
  const std::vector<std::uint32_t>& sends();
  // line(a, b) for each line of the object, in stream order.
  template <class Line>
  void for_each_line(Line&& line) const;
  // end(p) for each vertex a frame sends, in stream order.
  template <class End>
  void for_each_line_end(End&& end) const;

  const program::SceneObject& ob_;
  bool strip_;
  std::vector<std::uint32_t> sends_;  // by position, once sends() is called
  std::uint64_t sent_ = 0;
  std::uint64_t lines_ = 0;  // lines a frame sends (edges, or strip segments)
  // Per frame, by position: view space, outcodes, the pixel (of a slot), and
  // whether a line drawn whole ends there.
  std::vector<T> x_, y_, z_, w_;
  std::vector<std::uint8_t> code_;
  bool any_code_ = false;  // some outcode is not 0: a line may be rejected or cut
  std::vector<float_to_int::ScreenPoint> pixel_;
  std::vector<std::uint8_t> used_;
  // Slots: the positions an accepted line can reach (every outcode 0; a
  // position no line sends may be one: what it raises counts 0 times). When
  // every position is one, slot s is position s and the screen
  // space is computed in place in x_ .. w_ (no line is cut, so none needs the
  // view space again); otherwise slot_position_ lists them and sx_ .. sw_
  // hold them.
  bool slots_are_positions_ = false;
  std::vector<std::uint32_t> slot_position_;
  std::vector<T> sx_, sy_, sz_, sw_;
  std::vector<matrix_transform::FlaggedVertex> flagged_;
  struct SlotExtra {
    std::uint32_t slot;
    FloatFlags f2i;
    float_to_int::SaturationCounts sat;
  };
  std::vector<SlotExtra> f2i_extra_;
  std::vector<matrix_transform::FlaggedVertex> screen_flagged_;
  std::vector<std::uint32_t> uses_;  // by position, counted only when a slot carries flags
  int screen_stages_ = 0;

  std::uint32_t slot_position(std::size_t s) const {
    return slots_are_positions_ ? static_cast<std::uint32_t>(s) : slot_position_[s];
  }
};

}  // namespace gfx::reference::detail

#include "object_pass_impl.h"
