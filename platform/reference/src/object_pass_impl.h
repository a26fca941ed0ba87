// SPDX-License-Identifier: Apache-2.0
// ObjectPass's members (object_pass.h says what they compute and why it is
// the per-vertex result).
#pragma once

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include "gfx/clipper/outcode.h"

namespace gfx::reference::detail {

template <class T>
const std::vector<std::uint32_t>& ObjectPass<T>::sends() {
  if (sends_.size() == ob_.positions.size()) return sends_;
  sends_.assign(ob_.positions.size(), 0);
  for_each_line_end([this](std::uint32_t p) { ++sends_[p]; });
  return sends_;
}

template <class T>
void ObjectPass<T>::view_space(const matrix_transform::BatchUnit<T>& world, const FrameUnits<T>& u,
                               const program::ElaborationPlan& plan, const Stages& st) {
  using N = numeric::NumberFormat<T>;
  const std::size_t n = ob_.positions.size();
  x_.resize(n);
  y_.resize(n);
  z_.resize(n);
  w_.resize(n);
  // Block 10, the input converters: host (x, y, z, 1) to T.
  FloatFlags ignored;
  const T one = N::from_float(1.0f, ignored);  // exact
  for (std::size_t p = 0; p < n; ++p) {
    const glm::vec3& pos = ob_.positions[p];
    FloatFlags f;
    x_[p] = N::from_float(pos.x, f);
    y_[p] = N::from_float(pos.y, f);
    z_[p] = N::from_float(pos.z, f);
    w_[p] = one;
    if (f.any()) add_times(st.input->float_exceptions, f, sends()[p]);
  }
  // Blocks 1 and 2: world, view.
  matrix_transform::BatchStage<T> chain[2];
  FloatFlags scratch[2];
  StageStats* stage[2] = {};
  int k = 0;
  if (plan.world) stage[k] = st.world, chain[k] = {&world, &scratch[k]}, ++k;
  if (plan.view) stage[k] = st.view, chain[k] = {&u.view, &scratch[k]}, ++k;
  if (k == 0) return;
  flagged_.clear();
  const Cols c{x_.data(), y_.data(), z_.data(), w_.data()};
  matrix_transform::transform_batch(chain, k, matrix_transform::ConstVertexColumns<T>(c), c, n,
                                    matrix_transform::BatchPath::simd_skip, &flagged_);
  for (const auto& fv : flagged_)
    for (int j = 0; j < k; ++j) add_times(stage[j]->float_exceptions, fv.stage[j], sends()[fv.index]);
}

template <class T>
void ObjectPass<T>::screen_space(const FrameUnits<T>& u, const program::ElaborationPlan& plan,
                                 const float_to_int::Resolution& res) {
  const std::size_t n = ob_.positions.size();
  auto is_slot = [&](std::size_t p) { return !plan.clipper || code_[p] == 0; };
  any_code_ = false;
  if (plan.clipper)
    for (std::size_t p = 0; p < n; ++p) any_code_ = any_code_ || code_[p] != 0;
  slots_are_positions_ = true;
  for (std::size_t p = 0; p < n && slots_are_positions_; ++p) slots_are_positions_ = is_slot(p);
  slot_position_.clear();
  Cols c{x_.data(), y_.data(), z_.data(), w_.data()};
  std::size_t m = n;
  if (!slots_are_positions_) {
    for (std::size_t p = 0; p < n; ++p)
      if (is_slot(p)) slot_position_.push_back(static_cast<std::uint32_t>(p));
    m = slot_position_.size();
    sx_.resize(m);
    sy_.resize(m);
    sz_.resize(m);
    sw_.resize(m);
    for (std::size_t s = 0; s < m; ++s) {
      const std::uint32_t p = slot_position_[s];
      sx_[s] = x_[p];
      sy_[s] = y_[p];
      sz_[s] = z_[p];
      sw_[s] = w_[p];
    }
    c = Cols{sx_.data(), sy_.data(), sz_.data(), sw_.data()};
  }
  // Blocks 4 and 5: projection (with the divide by w), screen.
  matrix_transform::BatchStage<T> chain[2];
  FloatFlags scratch[2];
  screen_stages_ = 0;
  if (plan.projection) chain[screen_stages_] = {&u.projection, &scratch[0]}, ++screen_stages_;
  if (plan.screen) chain[screen_stages_] = {&u.screen, &scratch[1]}, ++screen_stages_;
  screen_flagged_.clear();
  if (screen_stages_ > 0)
    matrix_transform::transform_batch(chain, screen_stages_, matrix_transform::ConstVertexColumns<T>(c), c, m,
                                      matrix_transform::BatchPath::simd_skip, &screen_flagged_);
  // Block 6: float to integer, into the pixels by position.
  pixel_.resize(n);
  f2i_extra_.clear();
  for (std::size_t s = 0; s < m; ++s) {
    float_to_int::ScreenPoint& px = pixel_[slot_position(s)];
    if (float_to_int::to_pixel_inside(c.x[s], c.y[s], res, px)) continue;
    SlotExtra e{static_cast<std::uint32_t>(s), {}, {}};
    px = float_to_int::to_pixel(c.x[s], c.y[s], res, e.sat, e.f2i);
    if (e.f2i.any() || e.sat.total() != 0) f2i_extra_.push_back(e);
  }
}

template <class T>
template <class End>
void ObjectPass<T>::for_each_line_end(End&& end) const {
  if (strip_) {
    for (const auto& s : ob_.strips)
      for (std::uint32_t p : s) end(p);
  } else {
    for (const auto& e : ob_.edges) end(e[0]), end(e[1]);
  }
}

template <class T>
template <class Line>
void ObjectPass<T>::for_each_line(Line&& line) const {
  if (strip_) {
    for (const auto& s : ob_.strips)
      for (std::size_t i = 1; i < s.size(); ++i) line(s[i - 1], s[i]);
  } else {
    for (const auto& e : ob_.edges) line(e[0], e[1]);
  }
}

template <class T>
template <class DrawCut>
void ObjectPass<T>::run(const matrix_transform::BatchUnit<T>& world, const FrameUnits<T>& u,
                        const program::ObjectSetup& setup, const program::ElaborationPlan& plan, const Stages& st,
                        output::RunStats& stats, float_to_int::SaturationCounts& sat,
                        const float_to_int::Resolution& res, frame_buffer::FrameBuffer& fb, DrawCut&& draw_cut) {
  if (res.width != fb.width() || res.height != fb.height())
    throw std::logic_error("reference: the frame buffer is not the resolution float to integer saturates to");
  view_space(world, u, plan, st);
  const std::size_t n = ob_.positions.size();
  code_.assign(n, 0);
  // Block 3's outcodes (finite vertices compare no NaN: no flag).
  if (plan.clipper) clipper::outcodes(x_.data(), y_.data(), z_.data(), w_.data(), n, u.volume, code_.data());
  screen_space(u, plan, res);

  stats.vertices_in += sent_;
  st.input->items_in += sent_;
  st.input->items_out += sent_;
  for (StageStats* s : {plan.world ? st.world : nullptr, plan.view ? st.view : nullptr})
    if (s) s->items_in += sent_, s->items_out += sent_;
  if (plan.clipper) st.clip->items_in += sent_;
  stats.lines_in += lines_;

  // Every pixel float to integer gives is inside the frame buffer (it
  // saturates to the resolution checked above).
  const std::uint32_t color = setup.color;
  const std::ptrdiff_t stride = fb.width();
  auto plot = [&fb, color](std::size_t i) { fb.write_pixel_at(i, color); };
  used_.assign(n, 0);
  // Local copies (a byte store could otherwise be any member, to be reread).
  const float_to_int::ScreenPoint* const pix = pixel_.data();
  std::uint8_t* const used = used_.data();
  std::uint64_t non_finite = 0, outside = 0, whole = 0, pixels = 0;
  // A line drawn whole: its endpoints marked, its pixels counted, and, if it
  // has an interior (most are one or two pixels long), queued, without a
  // branch; the queue is drawn every kQueue lines and at the end.
  constexpr int kQueue = 512;
  std::uint32_t queue[kQueue][2];
  int queued = 0, seen = 0;
  auto draw_queue = [&] {
    for (int q = 0; q < queued; ++q) {
      const float_to_int::ScreenPoint pa = pix[queue[q][0]], pb = pix[queue[q][1]];
      rasterizer::draw_line_interior(pa.x, pa.y, pb.x, pb.y, stride, plot);
    }
    queued = seen = 0;
  };
  auto draw_whole = [&](std::uint32_t a, std::uint32_t b) {
    ++whole;
    used[a] = 1;
    used[b] = 1;
    const float_to_int::ScreenPoint pa = pix[a], pb = pix[b];
    const int dm = std::max(std::abs(pb.x - pa.x), std::abs(pb.y - pa.y));
    pixels += static_cast<std::uint64_t>(dm) + 1;  // draw_line's count
    queue[queued][0] = a;
    queue[queued][1] = b;
    queued += dm >= 2 ? 1 : 0;
    if (++seen == kQueue) draw_queue();
  };
  if (!any_code_) {
    for_each_line(draw_whole);
  } else {
    for_each_line([&](std::uint32_t a, std::uint32_t b) {
      const std::uint8_t ca = code_[a], cb = code_[b];
      if ((ca | cb) == 0) return draw_whole(a, b);
      if ((ca | cb) & clipper::kNonFiniteCode) ++non_finite;  // rejected before any arithmetic
      else if ((ca & cb) != 0) ++outside;                     // trivially rejected
      else draw_cut(pipeline::Line<T>{{x_[a], y_[a], z_[a], w_[a]}, {x_[b], y_[b], z_[b], w_[b]}, color});
    });
  }
  draw_queue();
  // The endpoints of the lines drawn whole, once each.
  for (std::size_t p = 0; p < n; ++p)
    if (used[p]) plot(static_cast<std::size_t>(pix[p].y) * static_cast<std::size_t>(stride) +
                      static_cast<std::size_t>(pix[p].x));
  fb.add_pixels_written(pixels);
  stats.pixels_written += pixels;
  st.raster->items_out += pixels;

  if (non_finite) stats.count_rejection(std::string(clipper::reason_name(clipper::ClipStatus::rejected_non_finite)), non_finite);
  if (outside) stats.count_rejection(std::string(clipper::reason_name(clipper::ClipStatus::rejected_outside)), outside);
  // The lines accepted whole: two endpoints each through the clipper's
  // output, projection, screen and float to integer; one line into the
  // rasterizer.
  if (plan.clipper) st.clip->items_out += 2 * whole;
  for (StageStats* s : {plan.projection ? st.projection : nullptr, plan.screen ? st.screen : nullptr})
    if (s) s->items_in += 2 * whole, s->items_out += 2 * whole;
  st.f2i->items_in += 2 * whole;
  st.f2i->items_out += whole;
  st.raster->items_in += whole;
  stats.lines_drawn += whole;
  if (screen_flagged_.empty() && f2i_extra_.empty()) return;
  // What a flagged slot raised counts once per endpoint of a line drawn whole.
  uses_.assign(n, 0);
  for_each_line([&](std::uint32_t a, std::uint32_t b) {
    if ((code_[a] | code_[b]) == 0) ++uses_[a], ++uses_[b];
  });
  StageStats* screen_stage[2] = {};
  int k = 0;
  if (plan.projection) screen_stage[k++] = st.projection;
  if (plan.screen) screen_stage[k++] = st.screen;
  for (const auto& fv : screen_flagged_)
    for (int j = 0; j < k; ++j) add_times(screen_stage[j]->float_exceptions, fv.stage[j], uses_[slot_position(fv.index)]);
  for (const auto& e : f2i_extra_) {
    const std::uint32_t uses = uses_[slot_position(e.slot)];
    add_times(st.f2i->float_exceptions, e.f2i, uses);
    add_times(sat, e.sat, uses);
  }
}

}  // namespace gfx::reference::detail
