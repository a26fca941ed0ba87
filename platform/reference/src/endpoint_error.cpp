// SPDX-License-Identifier: Apache-2.0
#include "gfx/reference/endpoint_error.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "gfx/pipeline/kernels.h"

namespace gfx::reference {

namespace {

struct ScreenEnds {
  double x0, y0, x1, y1;
};

// Screen-space endpoints of every edge of frame k (all objects, in order),
// or nothing where rejected.
template <class T>
std::vector<std::optional<ScreenEnds>> screen_endpoints(const program::SceneProgram& p, std::size_t k) {
  using N = numeric::NumberFormat<T>;
  numeric::FloatFlags f;
  const program::FrameSetup& fs = p.frames[k];
  const auto view = matrix_transform::matrix_from_rows<T>(fs.view, f);
  const auto proj = matrix_transform::matrix_from_rows<T>(fs.projection, f);
  const auto screen = matrix_transform::matrix_from_rows<T>(fs.screen, f);
  clipper::ClipVolume<T> volume{};
  volume.kind = p.clip == program::ClipKind::parallel      ? clipper::Volume::parallel
                : p.clip == program::ClipKind::perspective ? clipper::Volume::perspective
                                                           : clipper::Volume::homogeneous;
  volume.z_min = N::from_float(p.z_min, f);
  std::vector<std::optional<ScreenEnds>> out;
  out.reserve(p.edges());
  for (std::size_t o = 0; o < p.objects.size(); ++o) {
    const auto world = matrix_transform::matrix_from_rows<T>(fs.objects[o].world, f);
    for (const auto& e : p.objects[o].edges) {
      pipeline::Vertex<T> v[2];
      for (int i = 0; i < 2; ++i) {
        const glm::vec3& q = p.objects[o].positions[e[i]];
        v[i] = pipeline::convert_input<T>(pipeline::HostVertex{q.x, q.y, q.z, 1.0f, 0}, f);
        v[i] = pipeline::transform_vertex(world, false, v[i], f);
        v[i] = pipeline::transform_vertex(view, false, v[i], f);
      }
      const auto c = pipeline::clip(volume, pipeline::Line<T>{v[0].v, v[1].v, 0}, f);
      if (!c.line) {
        out.emplace_back();
        continue;
      }
      numeric::Vec4<T> ends[2] = {c.line->p0, c.line->p1};
      for (auto& end : ends) {
        end = pipeline::transform_vertex(proj, p.normalize_projection, pipeline::Vertex<T>{end, 0}, f).v;
        end = pipeline::transform_vertex(screen, false, pipeline::Vertex<T>{end, 0}, f).v;
      }
      out.push_back(ScreenEnds{N::to_double(ends[0].x), N::to_double(ends[0].y), N::to_double(ends[1].x),
                               N::to_double(ends[1].y)});
    }
  }
  return out;
}

}  // namespace

EndpointError endpoint_error_vs_double(const program::SceneProgram& p, numeric::Format format) {
  EndpointError err;
  for (std::size_t k = 0; k < p.frames.size(); ++k) {
    const auto gold = screen_endpoints<double>(p, k);
    const auto got = numeric::dispatch_format(format, [&](auto tag) {
      return screen_endpoints<typename decltype(tag)::type>(p, k);
    });
    for (std::size_t i = 0; i < gold.size(); ++i) {
      if (gold[i].has_value() != got[i].has_value()) {
        ++err.lines_disagreeing;
        continue;
      }
      if (!gold[i]) continue;
      ++err.lines_compared;
      const ScreenEnds& a = *gold[i];
      const ScreenEnds& b = *got[i];
      for (double d : {a.x0 - b.x0, a.y0 - b.y0, a.x1 - b.x1, a.y1 - b.y1})
        err.max_px = std::max(err.max_px, std::isfinite(d) ? std::fabs(d) : INFINITY);
    }
  }
  return err;
}

}  // namespace gfx::reference
