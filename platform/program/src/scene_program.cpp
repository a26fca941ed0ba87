// SPDX-License-Identifier: Apache-2.0
#include "gfx/program/scene_program.h"

#include <cmath>
#include <algorithm>
#include <functional>
#include <utility>

#include <glm/glm.hpp>

#include "gfx/config/config.h"
#include "gfx/frame_buffer/rgb666.h"
#include "gfx/matrix_transform/matrices.h"
#include "gfx/scene/mesh.h"

namespace gfx::program {

namespace {

std::uint32_t rgb666(const config::Rgb& c) {
  return frame_buffer::rgb666_from_rgb888(static_cast<std::uint8_t>(c.r), static_cast<std::uint8_t>(c.g),
                                          static_cast<std::uint8_t>(c.b));
}

matrix_transform::Camera camera_of(const config::Camera& c) {
  matrix_transform::Camera m;
  m.eye = c.eye;
  m.target = c.target;
  m.up = c.up;
  m.fov_y_deg = c.fov_y_deg;
  m.near = c.near;
  m.far = c.far;
  return m;
}

// The camera at frame k: on its path (linear between the keys around k).
matrix_transform::Camera camera_at(const config::Camera& c, int k) {
  matrix_transform::Camera m = camera_of(c);
  const auto& path = c.path;
  if (path.empty()) return m;
  if (k <= path.front().frame) {
    m.eye = path.front().eye;
    m.target = path.front().target;
    return m;
  }
  if (k >= path.back().frame) {
    m.eye = path.back().eye;
    m.target = path.back().target;
    return m;
  }
  std::size_t i = 0;
  while (path[i + 1].frame < k) ++i;
  const double t = static_cast<double>(k - path[i].frame) / static_cast<double>(path[i + 1].frame - path[i].frame);
  m.eye = path[i].eye + t * (path[i + 1].eye - path[i].eye);
  m.target = path[i].target + t * (path[i + 1].target - path[i].target);
  return m;
}

}  // namespace

std::uint64_t SceneObject::strip_vertices() const {
  std::uint64_t n = 0;
  for (const auto& s : strips) n += s.size();
  return n;
}

std::uint64_t SceneProgram::edges() const {
  std::uint64_t n = 0;
  for (const auto& o : objects) n += o.edges.size();
  return n;
}

std::uint64_t SceneProgram::vertices_per_frame() const {
  std::uint64_t n = 2 * lines_2d.size();
  for (const auto& o : objects) n += primitive == Primitive::line_strip ? o.strip_vertices() : 2 * o.edges.size();
  return n;
}

std::vector<std::vector<std::uint32_t>> strips_from_edges(std::size_t vertex_count,
                                                          const std::vector<std::array<std::uint32_t, 2>>& edges) {
  // Outgoing edges per vertex (a -> b as stored), lowest target first.
  std::vector<std::vector<std::uint32_t>> out(vertex_count);
  std::vector<std::int64_t> balance(vertex_count, 0);  // remaining out - remaining in
  for (const auto& e : edges) {
    out[e[0]].push_back(e[1]);
    ++balance[e[0]];
    --balance[e[1]];
  }
  for (auto& o : out) std::sort(o.begin(), o.end(), std::greater<>());  // pop_back takes the lowest
  std::vector<std::vector<std::uint32_t>> strips;
  // A walk only ends where no outgoing edge is left, so it never makes a
  // vertex a start (balance > 0): both scans only move forward.
  std::size_t source_scan = 0, any_scan = 0;
  for (std::size_t left = edges.size(); left > 0;) {
    while (source_scan < vertex_count && balance[source_scan] <= 0) ++source_scan;
    std::size_t start = source_scan;
    if (start == vertex_count) {
      while (out[any_scan].empty()) ++any_scan;
      start = any_scan;
    }
    std::vector<std::uint32_t> strip{static_cast<std::uint32_t>(start)};
    for (std::size_t v = start; !out[v].empty();) {
      const std::uint32_t w = out[v].back();
      out[v].pop_back();
      --balance[v];
      ++balance[w];
      --left;
      strip.push_back(w);
      v = w;
    }
    strips.push_back(std::move(strip));
  }
  return strips;
}

SceneProgram build_program(const config::Config& cfg, std::vector<scene::Mesh>&& meshes) {
  namespace mt = matrix_transform;
  const auto& s = cfg.scene;
  const std::vector<config::Object> objects = s.objects();
  SceneProgram p;
  p.primitive = s.primitive == config::Primitive::line_strip ? Primitive::line_strip : Primitive::line_list;
  for (std::size_t o = 0; o < meshes.size() && o < objects.size(); ++o) {
    SceneObject obj;
    obj.positions = std::move(meshes[o].positions);  // moved: the sphere's edges are 0.8 MB
    obj.edges = std::move(meshes[o].edges);
    if (p.primitive == Primitive::line_strip) obj.strips = strips_from_edges(obj.positions.size(), obj.edges);
    p.objects.push_back(std::move(obj));
  }
  p.width = cfg.platform.resolution.width;
  p.height = cfg.platform.resolution.height;
  p.clip = ClipKind::perspective;
  p.normalize_projection = true;

  const double aspect = static_cast<double>(p.width) / static_cast<double>(p.height);
  const double z_min = mt::perspective_z_min(camera_of(s.camera));
  p.z_min = static_cast<float>(z_min);
  FloatRows projection = mt::to_float_rows(mt::perspective_to_parallel(z_min));
  const bool parallel = s.camera.projection == config::Projection::parallel;
  if (parallel) {
    projection = mt::to_float_rows(glm::dmat4(1.0));
    p.clip = ClipKind::parallel;
    p.normalize_projection = false;
  }
  // The view of frame k: the camera on its path, perspective or parallel.
  const auto view_at = [&](int k) {
    const mt::Camera cam = camera_at(s.camera, k);
    if (!parallel) return mt::to_float_rows(mt::normalize_perspective(cam, aspect));
    // The frustum's cross-section at the target, from near to far.
    mt::ParallelView pv;
    pv.eye = cam.eye;
    pv.target = cam.target;
    pv.up = cam.up;
    pv.half_height = glm::length(cam.target - cam.eye) * std::tan(glm::radians(cam.fov_y_deg) / 2.0);
    pv.half_width = aspect * pv.half_height;
    pv.near = cam.near;
    pv.far = cam.far;
    return mt::to_float_rows(mt::normalize_parallel(pv));
  };
  const FloatRows screen = mt::to_float_rows(mt::viewport(p.width, p.height));

  for (int k = 0; k < s.frames; ++k) {
    FrameSetup f;
    f.view = view_at(k);
    f.projection = projection;
    f.screen = screen;
    f.background = rgb666(s.background);
    f.color_2d = rgb666(s.color_2d);
    for (std::size_t o = 0; o < p.objects.size(); ++o) {
      const config::Object& ob = objects[o];
      const double kd = static_cast<double>(k);
      const glm::dvec3 rot = ob.transform.rotate_deg + kd * ob.animation.rotate_deg_per_frame;
      const glm::dvec3 at = ob.transform.translate + kd * ob.animation.translate_per_frame;
      ObjectSetup os;
      os.world = mt::to_float_rows(mt::model_matrix(at, rot, ob.transform.scale));
      os.color = rgb666(ob.color);
      f.objects.push_back(os);
    }
    p.frames.push_back(std::move(f));
  }
  for (const auto& l : s.lines_2d)
    p.lines_2d.push_back(Line2d{static_cast<float>(l[0]), static_cast<float>(l[1]), static_cast<float>(l[2]),
                                static_cast<float>(l[3])});
  return p;
}

SceneProgram build_program(const config::Config& cfg, const std::vector<scene::Mesh>& meshes) {
  return build_program(cfg, std::vector<scene::Mesh>(meshes));
}

SceneProgram build_program(const config::Config& cfg, const scene::Mesh& mesh) {
  return build_program(cfg, std::vector<scene::Mesh>{mesh});
}

SceneProgram build_scene_program(const config::Config& cfg) { return build_program(cfg, scene::load_scene_meshes(cfg)); }

}  // namespace gfx::program
