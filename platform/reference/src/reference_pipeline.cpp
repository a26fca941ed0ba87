#include "gfx/reference/reference_pipeline.h"

#include <string>

#include "gfx/pipeline/kernels.h"
#include "gfx/rasterizer/draw_line.h"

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

template <class T>
RunStats run_format(const program::SceneProgram& p, const FrameSink& sink) {
  using namespace pipeline;
  RunStats stats;
  stats.number_format = std::string(numeric::NumberFormat<T>::name);
  stats.fidelity = "reference";
  stats.timed = false;
  const char* names[] = {"input", "world", "view", "clipper", "projection", "screen", "float_to_int", "rasterizer"};
  for (const char* n : names) stats.stage(n);
  StageStats& s_input = stats.stage("input");
  StageStats& s_world = stats.stage("world");
  StageStats& s_view = stats.stage("view");
  StageStats& s_clip = stats.stage("clipper");
  StageStats& s_proj = stats.stage("projection");
  StageStats& s_screen = stats.stage("screen");
  StageStats& s_f2i = stats.stage("float_to_int");
  StageStats& s_rast = stats.stage("rasterizer");

  const float_to_int::Resolution res{p.width, p.height};
  frame_buffer::FrameBuffer fb(p.width, p.height);
  float_to_int::SaturationCounts sat;

  for (std::size_t k = 0; k < p.frames.size(); ++k) {
    const program::FrameSetup& f = p.frames[k];
    const auto world = matrix_transform::matrix_from_rows<T>(f.world, s_input.float_exceptions);
    const auto view = matrix_transform::matrix_from_rows<T>(f.view, s_input.float_exceptions);
    const auto proj = matrix_transform::matrix_from_rows<T>(f.projection, s_input.float_exceptions);
    const auto screen = matrix_transform::matrix_from_rows<T>(f.screen, s_input.float_exceptions);
    // As the firmware does at each frame start: CLIP_ZMIN through the converter.
    const auto volume = make_volume<T>(p, s_clip.float_exceptions);
    fb.clear(f.background);
    LineAssembler<T> assembler(false);

    auto feed = [&](const glm::vec3& pos) {
      ++stats.vertices_in;
      ++s_input.items_in;
      const Vertex<T> v0 = convert_input<T>(HostVertex{pos.x, pos.y, pos.z, 1.0f, f.color}, s_input.float_exceptions);
      ++s_input.items_out;
      ++s_world.items_in;
      const Vertex<T> v1 = transform_vertex(world, false, v0, s_world.float_exceptions);
      ++s_world.items_out;
      ++s_view.items_in;
      const Vertex<T> v2 = transform_vertex(view, false, v1, s_view.float_exceptions);
      ++s_view.items_out;
      ++s_clip.items_in;
      const auto line = assembler.push(v2);
      if (!line) return;
      ++stats.lines_in;
      const auto c = clip(volume, *line, s_clip.float_exceptions);
      if (!c.line) {
        stats.count_rejection(std::string(c.reject_reason));
        return;
      }
      s_clip.items_out += 2;  // the two endpoints of the accepted line
      if (c.clipped) ++stats.lines_clipped;
      Line<T> l = *c.line;
      s_proj.items_in += 2;
      l.p0 = transform_vertex(proj, p.normalize_projection, Vertex<T>{l.p0, l.color}, s_proj.float_exceptions).v;
      l.p1 = transform_vertex(proj, p.normalize_projection, Vertex<T>{l.p1, l.color}, s_proj.float_exceptions).v;
      s_proj.items_out += 2;
      s_screen.items_in += 2;
      l.p0 = transform_vertex(screen, false, Vertex<T>{l.p0, l.color}, s_screen.float_exceptions).v;
      l.p1 = transform_vertex(screen, false, Vertex<T>{l.p1, l.color}, s_screen.float_exceptions).v;
      s_screen.items_out += 2;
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

    for (const auto& e : p.edges) {  // line list: both endpoints of every edge
      feed(p.positions[e[0]]);
      feed(p.positions[e[1]]);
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
  return numeric::dispatch_format(format, [&](auto tag) {
    using T = typename decltype(tag)::type;
    return run_format<T>(program, sink);
  });
}

}  // namespace gfx::reference
