// SPDX-License-Identifier: Apache-2.0
// The platform's four matrix units (world, view, projection, screen) as the
// default scene sets them up, for the tests and Google Benchmarks of the
// units, their batch forms and the stages after them: the default camera
// (eye (0, 0, 4) looking at the origin, fov 45, near 1, far 10, as in
// config::Camera) on the 320 x 240 frame, after a model matrix. Not used by
// the platform itself.
#pragma once

#include <glm/mat4x4.hpp>

#include "gfx/matrix_transform/matrices.h"
#include "gfx/matrix_transform/matrix_unit.h"

namespace gfx::matrix_transform::testing {

inline Camera default_camera() {
  Camera cam;
  cam.eye = {0.0, 0.0, 4.0};
  cam.target = {0.0, 0.0, 0.0};
  cam.fov_y_deg = 45.0;
  cam.near = 1.0;
  cam.far = 10.0;
  return cam;
}

// A model turned 20 degrees about x and 30 about y, scaled by 0.8 and moved
// down by 0.2: every matrix entry off 0 and 1.
inline glm::dmat4 turned_model() { return model_matrix({0.0, -0.2, 0.0}, {20.0, 30.0, 0.0}, {0.8, 0.8, 0.8}); }

// The four units' matrices in pipeline order; the projection is the unit
// that divides by w.
struct Chain {
  glm::dmat4 world, view, projection, screen;
};

inline Chain default_chain(const glm::dmat4& world) {
  const Camera cam = default_camera();
  return {world, normalize_perspective(cam, 320.0 / 240.0), perspective_to_parallel(perspective_z_min(cam)),
          viewport(320, 240)};
}

// m in the number format T as the platform gives it to a unit (its rows as
// float32, converted to T); conversion flags in f.
template <class T>
Mat4<T> in_format(const glm::dmat4& m, FloatFlags& f) {
  return matrix_from_rows<T>(to_float_rows(m), f);
}

}  // namespace gfx::matrix_transform::testing
