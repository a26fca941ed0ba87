#include "gfx/program/scene_program.h"

#include <cmath>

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

}  // namespace

SceneProgram build_program(const config::Config& cfg, const scene::Mesh& mesh) {
  namespace mt = matrix_transform;
  SceneProgram p;
  p.positions = mesh.positions;
  p.edges = mesh.edges;
  p.width = cfg.platform.resolution.width;
  p.height = cfg.platform.resolution.height;
  p.clip = ClipKind::perspective;
  p.normalize_projection = true;

  const auto& s = cfg.scene;
  const mt::Camera cam = camera_of(s.camera);
  const double aspect = static_cast<double>(p.width) / static_cast<double>(p.height);
  const double z_min = mt::perspective_z_min(cam);
  p.z_min = static_cast<float>(z_min);
  FloatRows view = mt::to_float_rows(mt::normalize_perspective(cam, aspect));
  FloatRows projection = mt::to_float_rows(mt::perspective_to_parallel(z_min));
  if (s.camera.projection == config::Projection::parallel) {
    // The frustum's cross-section at the target, from near to far.
    mt::ParallelView pv;
    pv.eye = cam.eye;
    pv.target = cam.target;
    pv.up = cam.up;
    pv.half_height = glm::length(cam.target - cam.eye) * std::tan(glm::radians(cam.fov_y_deg) / 2.0);
    pv.half_width = aspect * pv.half_height;
    pv.near = cam.near;
    pv.far = cam.far;
    view = mt::to_float_rows(mt::normalize_parallel(pv));
    projection = mt::to_float_rows(glm::dmat4(1.0));
    p.clip = ClipKind::parallel;
    p.normalize_projection = false;
  }
  const FloatRows screen = mt::to_float_rows(mt::viewport(p.width, p.height));

  for (int k = 0; k < s.frames; ++k) {
    FrameSetup f;
    const glm::dvec3 rot = s.transform.rotate_deg + static_cast<double>(k) * s.animation.rotate_deg_per_frame;
    f.world = mt::to_float_rows(mt::model_matrix(s.transform.translate, rot, s.transform.scale));
    f.view = view;
    f.projection = projection;
    f.screen = screen;
    f.color = rgb666(s.color);
    f.background = rgb666(s.background);
    f.color_2d = rgb666(s.color_2d);
    p.frames.push_back(f);
  }
  for (const auto& l : s.lines_2d)
    p.lines_2d.push_back(Line2d{static_cast<float>(l[0]), static_cast<float>(l[1]), static_cast<float>(l[2]),
                                static_cast<float>(l[3])});
  return p;
}

}  // namespace gfx::program
