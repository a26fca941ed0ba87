// SPDX-License-Identifier: Apache-2.0
#include "gfx/reference/reference_pipeline.h"

#include <string>
#include <tuple>

#include "gfx/pipeline/kernels.h"
#include "gfx/rasterizer/draw_line.h"
#include "object_pass.h"

namespace gfx::reference {

namespace {

using numeric::FloatFlags;
using output::RunStats;
using output::StageStats;

template <class T>
clipper::ClipVolume<T> make_volume(const program::SceneProgram& p, FloatFlags& flags) {
  using N = numeric::NumberFormat<T>;
  clipper::ClipVolume<T> v{};
  switch (p.clip) {
    case program::ClipKind::parallel: v.kind = clipper::Volume::parallel; break;
    case program::ClipKind::perspective: v.kind = clipper::Volume::perspective; break;
    case program::ClipKind::homogeneous: v.kind = clipper::Volume::homogeneous; break;
  }
  v.z_min = N::from_float(p.z_min, flags);
  return v;
}

// The 2D mode's clip window: the screen, closed at width and height (where
// float to integer puts the last pixel, uncounted).
template <class T>
clipper::ClipWindow<T> screen_window(int width, int height, FloatFlags& flags) {
  using N = numeric::NumberFormat<T>;
  return {N::zero(), N::zero(), N::from_double(width, flags), N::from_double(height, flags)};
}

template <class T>
RunStats run_format(const program::SceneProgram& p, const program::ElaborationPlan& plan, const FrameSink& sink) {
  using namespace pipeline;
  RunStats stats;
  stats.number_format = std::string(numeric::NumberFormat<T>::name);
  stats.fidelity = "reference";
  stats.timed = false;
  for (const std::string& n : plan.stages()) stats.stage(n);
  stats.modules_elaborated = plan.stages();
  StageStats none;  // the counters of a unit the plan leaves out (not reported)
  auto stage = [&](const char* n) -> StageStats& { return plan.has(n) ? stats.stage(n) : none; };
  StageStats& s_input = stats.stage("input");
  StageStats& s_world = stage("world");
  StageStats& s_view = stage("view");
  StageStats& s_clip = stage("clipper");
  StageStats& s_proj = stage("projection");
  StageStats& s_screen = stage("screen");
  StageStats& s_f2i = stats.stage("float_to_int");
  StageStats& s_rast = stats.stage("rasterizer");

  const float_to_int::Resolution res{p.width, p.height};
  frame_buffer::FrameBuffer fb(p.width, p.height);
  float_to_int::SaturationCounts sat;
  FloatFlags window_flags;  // constants: exact, raise nothing
  const clipper::ClipWindow<T> window = screen_window<T>(p.width, p.height, window_flags);

  auto draw = [&](const Line<T>& l) {
    s_f2i.items_in += 2;
    const ScreenLine sl = to_screen_line(res, l, sat, s_f2i.float_exceptions);
    ++s_f2i.items_out;  // one integer line for two endpoints
    ++s_rast.items_in;
    const std::size_t n =
        rasterizer::draw_line(sl.x0, sl.y0, sl.x1, sl.y1, [&](int x, int y) { fb.write_pixel(x, y, sl.color); });
    stats.pixels_written += n;
    ++stats.lines_drawn;
    s_rast.items_out += n;  // the rasterizer's output items are pixels
  };

  const bool strip = p.primitive == program::Primitive::line_strip;
  std::vector<detail::ObjectPass<T>> passes;
  passes.reserve(p.objects.size());
  for (const auto& ob : p.objects) passes.emplace_back(ob, strip);
  const detail::Stages st{&s_input, &s_world, &s_view, &s_clip, &s_proj, &s_screen, &s_f2i, &s_rast};

  for (std::size_t k = 0; k < p.frames.size(); ++k) {
    const program::FrameSetup& f = p.frames[k];
    fb.clear(f.background);
    if (p.has_3d()) {
      using matrix_transform::matrix_from_rows;
      detail::FrameUnits<T> u;
      u.view = matrix_transform::BatchUnit<T>(matrix_from_rows<T>(f.view, s_input.float_exceptions), false);
      u.projection = matrix_transform::BatchUnit<T>(matrix_from_rows<T>(f.projection, s_input.float_exceptions),
                                                    p.normalize_projection);
      u.screen = matrix_transform::BatchUnit<T>(matrix_from_rows<T>(f.screen, s_input.float_exceptions), false);
      // As the firmware does at each frame start: CLIP_ZMIN through the converter.
      u.volume = make_volume<T>(p, s_clip.float_exceptions);
      // A line the clipper cuts: the per-item kernels from the clipper on.
      auto draw_cut = [&](const Line<T>& line) {
        const auto c = clip(u.volume, line, s_clip.float_exceptions);
        if (!c.line) {
          stats.count_rejection(std::string(c.reject_reason));
          return;
        }
        s_clip.items_out += 2;  // the two endpoints of the accepted line
        if (c.clipped) ++stats.lines_clipped;
        Line<T> l = *c.line;
        for (auto [on, s, unit] : {std::tuple{plan.projection, &s_proj, &u.projection},
                                   std::tuple{plan.screen, &s_screen, &u.screen}}) {
          if (!on) continue;
          s->items_in += 2;
          l.p0 = transform_vertex(unit->matrix(), unit->normalize(), Vertex<T>{l.p0, l.color}, s->float_exceptions).v;
          l.p1 = transform_vertex(unit->matrix(), unit->normalize(), Vertex<T>{l.p1, l.color}, s->float_exceptions).v;
          s->items_out += 2;
        }
        draw(l);
      };
      // The objects in order, each with the world matrix and colour the
      // firmware loads for it (one load per object and frame).
      for (std::size_t o = 0; o < p.objects.size(); ++o) {
        const matrix_transform::BatchUnit<T> world(matrix_from_rows<T>(f.objects[o].world, s_input.float_exceptions),
                                                   false);
        passes[o].run(world, u, f.objects[o], plan, st, stats, sat, res, fb, draw_cut);
      }
    }
    // 2D mode: input -> window clip -> float to integer -> rasterizer; the
    // matrix units (if elaborated) pass the vertices through untouched.
    for (const program::Line2d& l2 : p.lines_2d) {
      Vertex<T> v[2];
      const float xy[2][2] = {{l2.x0, l2.y0}, {l2.x1, l2.y1}};
      for (int e = 0; e < 2; ++e) {
        ++stats.vertices_in;
        ++s_input.items_in;
        v[e] = convert_input<T>(HostVertex{xy[e][0], xy[e][1], 0.0f, 1.0f, f.color_2d}, s_input.float_exceptions);
        ++s_input.items_out;
        for (auto* st : {&s_world, &s_view}) ++st->items_in, ++st->items_out;
        if (plan.clipper) ++s_clip.items_in;
      }
      ++stats.lines_in;
      Line<T> l{v[0].v, v[1].v, f.color_2d};
      if (plan.clipper) {
        const auto c = clip_2d(window, l, s_clip.float_exceptions);
        if (!c.line) {
          stats.count_rejection(std::string(c.reject_reason));
          continue;
        }
        s_clip.items_out += 2;
        if (c.clipped) ++stats.lines_clipped;
        l = *c.line;
      }
      for (auto* st : {&s_proj, &s_screen}) st->items_in += 2, st->items_out += 2;
      draw(l);
    }
    if (sink) sink(static_cast<int>(k), fb);
  }
  stats.frames = static_cast<int>(p.frames.size());
  stats.coordinates_saturated = sat.total();
  for (const auto& st : stats.stages) stats.float_exceptions += st.float_exceptions;
  return stats;
}

}  // namespace

RunStats run_reference(const program::SceneProgram& program, numeric::Format format, const FrameSink& sink) {
  return run_reference(program, format, sink, program::ElaborationPlan{});
}

RunStats run_reference(const program::SceneProgram& program, numeric::Format format, const FrameSink& sink,
                       const program::ElaborationPlan& plan) {
  return numeric::dispatch_format(format, [&](auto tag) {
    using T = typename decltype(tag)::type;
    return run_format<T>(program, plan, sink);
  });
}

}  // namespace gfx::reference
