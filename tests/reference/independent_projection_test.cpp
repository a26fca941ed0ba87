// SPDX-License-Identifier: Apache-2.0
// The pipeline's geometry checked against an independent one: GLM's own
// glm::perspective * glm::lookAt * model and the OpenGL viewport with y
// flipped, in double. The pipeline goes a different way (Foley's N_per, the
// canonical perspective volume, M with the divide, the thesis's matrix unit
// order, float32 host inputs), so agreement is evidence that both the
// conventions and the arithmetic are right.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

#include <glm/gtc/matrix_transform.hpp>

#include "gfx/config/config.h"
#include "gfx/matrix_transform/matrices.h"
#include "gfx/pipeline/kernels.h"
#include "gfx/scene/mesh.h"
#include "scene_runner.h"

namespace gfx::test {
namespace {

using numeric::FloatFlags;

template <class T>
double max_endpoint_error(const config::Config& cfg, const scene::Mesh& mesh, int frame) {
  const program::SceneProgram p = program::build_program(cfg, mesh);
  const program::FrameSetup& f = p.frames.at(static_cast<std::size_t>(frame));
  FloatFlags flags;
  const auto world = matrix_transform::matrix_from_rows<T>(f.objects.at(0).world, flags);
  const auto view = matrix_transform::matrix_from_rows<T>(f.view, flags);
  const auto proj = matrix_transform::matrix_from_rows<T>(f.projection, flags);
  const auto screen = matrix_transform::matrix_from_rows<T>(f.screen, flags);
  clipper::ClipVolume<T> volume{};
  volume.kind = clipper::Volume::perspective;
  volume.z_min = numeric::NumberFormat<T>::from_float(p.z_min, flags);

  const auto& s = cfg.scene;
  const glm::dvec3 rot = s.transform.rotate_deg + static_cast<double>(frame) * s.animation.rotate_deg_per_frame;
  const glm::dmat4 model = matrix_transform::model_matrix(s.transform.translate, rot, s.transform.scale);
  const glm::dmat4 gl = glm::perspective(glm::radians(s.camera.fov_y_deg), double(p.width) / p.height,
                                         s.camera.near, s.camera.far) *
                        glm::lookAt(s.camera.eye, s.camera.target, s.camera.up) * model;

  double worst = 0;
  for (const auto& e : p.objects.at(0).edges) {
    pipeline::Vertex<T> v[2];
    for (int i = 0; i < 2; ++i) {
      const glm::vec3& q = p.objects.at(0).positions[e[i]];
      v[i] = pipeline::convert_input<T>(pipeline::HostVertex{q.x, q.y, q.z, 1.0f, 0}, flags);
      v[i] = pipeline::transform_vertex(world, false, v[i], flags);
      v[i] = pipeline::transform_vertex(view, false, v[i], flags);
    }
    const auto c = pipeline::clip(volume, pipeline::Line<T>{v[0].v, v[1].v, 0}, flags);
    EXPECT_TRUE(c.line.has_value() && !c.clipped) << "the scene should lie inside the view volume";
    if (!c.line) continue;
    const numeric::Vec4<T> ends[2] = {c.line->p0, c.line->p1};
    for (int i = 0; i < 2; ++i) {
      auto a = pipeline::transform_vertex(proj, true, pipeline::Vertex<T>{ends[i], 0}, flags);
      a = pipeline::transform_vertex(screen, false, a, flags);
      const glm::vec3& q = p.objects.at(0).positions[e[i]];
      const glm::dvec4 clip = gl * glm::dvec4(q.x, q.y, q.z, 1.0);
      const double sx = (clip.x / clip.w + 1.0) * 0.5 * p.width;
      const double sy = (1.0 - clip.y / clip.w) * 0.5 * p.height;
      using N = numeric::NumberFormat<T>;
      worst = std::max({worst, std::fabs(N::to_double(a.v.x) - sx), std::fabs(N::to_double(a.v.y) - sy)});
    }
  }
  EXPECT_EQ(flags.overflow + flags.invalid + flags.div_by_zero, 0u) << "a scene inside the volume";
  // float18 flushes products below 2^-14 (N_per's entries are scaled by
  // 1/far, so coordinates near zero underflow); the IEEE formats do not.
  if (!std::is_same_v<T, numeric::Float18>) {
    EXPECT_EQ(flags.underflow, 0u);
  }
  return worst;
}

TEST(IndependentProjectionTest, CubeAndBunnyMatchGlmPerspective) {
  for (const char* path : {"configs/scenes/cube.yaml", "configs/scenes/bunny.yaml"}) {
    const config::Config cfg = config::load_config(source_path(path));
    const scene::Mesh mesh = scene::load_scene_mesh(cfg);
    for (int frame = 0; frame < cfg.scene.frames; ++frame) {
      // double: only the float32 host inputs differ from GLM's double path.
      EXPECT_LT(max_endpoint_error<double>(cfg, mesh, frame), 1e-3) << path;
      EXPECT_LT(max_endpoint_error<float>(cfg, mesh, frame), 1e-2) << path;
      // float18 keeps 13 significant bits: 320 px * 2^-13 is 0.04 px a step.
      EXPECT_LT(max_endpoint_error<numeric::Float18>(cfg, mesh, frame), 1.0) << path;
    }
  }
}

}  // namespace
}  // namespace gfx::test
