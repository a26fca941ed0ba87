// SPDX-License-Identifier: Apache-2.0
// Matrix builders for the four matrix transformation units (world, view,
// projection, screen), in double on GLM. The host computes them and sends
// them row by row as float32 (to_float_rows); the units convert to their
// number format.
//
// GLM is column-major: m[col][row]. Every matrix here acts on column
// vectors, p' = M * p, as in the thesis's equations 3.1-3.3.
//
// Conventions (docs/design.md): right-handed world space; the camera looks
// from eye to target with up, fov_y_deg / near / far as in gluPerspective.
// The platform's default pipeline is Foley and van Dam's chain:
//
//   world      = model_matrix(translate, rotate_deg, scale)   (T Rz Ry Rx S)
//   view       = normalize_perspective(camera, aspect)        (N_per)
//   clip         in the canonical perspective volume (thesis Table 3.2):
//                |x| <= -z, |y| <= -z, -1 <= z <= z_min, z_min = -near/far
//   projection = perspective_to_parallel(z_min)               (M, divide by w)
//                onto the canonical parallel volume (thesis Table 3.1):
//                -1 <= x, y <= 1, -1 <= z <= 0 (near -> 0, far -> -1)
//   screen     = viewport(width, height)
//
// For a parallel projection, view = normalize_parallel(...) and the clip
// volume is the canonical parallel one directly (no projection divide).
//
// thesis_projection(d, h, f) is the matrix of thesis Fig. 2.6. It is the
// left-handed, w = z_v form (camera looks down +z, d = near, f = far, h =
// half-height of the window at distance d): after the divide by w it maps
// the frustum to -1 <= x, y <= 1, 0 <= z <= 1 (near -> 0, far -> 1). With
// D = diag(1, 1, -1, 1) (the flip between the two handednesses) and a square
// window (aspect 1, h = near * tan(fov_y / 2)):
//
//   perspective_to_parallel(z_min) * normalize_perspective(c, 1)
//     = (1 / far) * D * thesis_projection(near, h, far) * D * look_at(c)
//
// i.e. the thesis's matrix is Foley's M * S_per up to the homogeneous factor
// 1/far (which the divide by w cancels) and the z flip.
#pragma once

#include <array>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace gfx::matrix_transform {

// Modelling transformations (thesis eq. 3.1-3.3); angles in degrees,
// right-handed (counter-clockwise looking down the axis towards the origin).
glm::dmat4 translate(glm::dvec3 t);
glm::dmat4 rotate_x_deg(double deg);
glm::dmat4 rotate_y_deg(double deg);
glm::dmat4 rotate_z_deg(double deg);
glm::dmat4 scale(glm::dvec3 s);

// T(translate) * Rz * Ry * Rx * S(scale): scale first, then rotate about x,
// y, z, then translate.
glm::dmat4 model_matrix(glm::dvec3 translate, glm::dvec3 rotate_deg, glm::dvec3 scale);

// A perspective camera with gluPerspective's parameters.
struct Camera {
  glm::dvec3 eye{0.0, 0.0, 0.0};
  glm::dvec3 target{0.0, 0.0, -1.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  double fov_y_deg = 60.0;
  double near = 0.1;
  double far = 100.0;
};

// World to view space (gluLookAt): eye at the origin, looking down -z, up +y.
glm::dmat4 look_at(const Camera& c);

// z_min of the canonical perspective volume: -near / far.
double perspective_z_min(const Camera& c);

// Foley's N_per: look_at followed by S_per, which takes the frustum (aspect =
// width / height) to |x| <= -z, |y| <= -z, -1 <= z <= z_min.
glm::dmat4 normalize_perspective(const Camera& c, double aspect);

// Foley's M: rows (1,0,0,0), (0,1,0,0), (0,0,1/(1+z_min),-z_min/(1+z_min)),
// (0,0,-1,0). After the divide by w it takes the canonical perspective
// volume onto the canonical parallel volume.
glm::dmat4 perspective_to_parallel(double z_min);

// A parallel (orthographic) view: a box half_width x half_height around the
// line of sight, from near to far in front of the eye.
struct ParallelView {
  glm::dvec3 eye{0.0, 0.0, 0.0};
  glm::dvec3 target{0.0, 0.0, -1.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  double half_width = 1.0;
  double half_height = 1.0;
  double near = 0.0;
  double far = 1.0;
};

// Foley's N_par: look-at, then T_par and S_par onto -1 <= x, y <= 1,
// -1 <= z <= 0 (near -> 0, far -> -1).
glm::dmat4 normalize_parallel(const ParallelView& v);

// Thesis Fig. 2.6: rows (d/h,0,0,0), (0,d/h,0,0), (0,0,f/(f-d),-df/(f-d)),
// (0,0,1,0). See the note at the top for how it relates to M * N_per.
glm::dmat4 thesis_projection(double d, double h, double f);

// The screen matrix: NDC x = -1 -> 0, x = +1 -> width (pixel edges);
// y = +1 -> 0, y = -1 -> height (origin top left, y down); z passes through.
glm::dmat4 viewport(int width, int height);

// Row-major float32 rows as the host sends them: row r = m[0][r], m[1][r],
// m[2][r], m[3][r].
std::array<std::array<float, 4>, 4> to_float_rows(const glm::dmat4& m);

}  // namespace gfx::matrix_transform
