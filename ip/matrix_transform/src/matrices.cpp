// SPDX-License-Identifier: Apache-2.0
#include "gfx/matrix_transform/matrices.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace gfx::matrix_transform {

namespace {

// Builds a GLM matrix from rows as written on paper (GLM stores m[col][row]).
glm::dmat4 from_rows(const std::array<std::array<double, 4>, 4>& r) {
  glm::dmat4 m(0.0);
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) m[col][row] = r[row][col];
  return m;
}

// The look-at basis: right (s), true up (u), forward (f).
struct ViewBasis {
  glm::dvec3 s, u, f;
};

ViewBasis view_basis(glm::dvec3 eye, glm::dvec3 target, glm::dvec3 up) {
  ViewBasis b;
  b.f = glm::normalize(target - eye);
  b.s = glm::normalize(glm::cross(b.f, up));
  b.u = glm::cross(b.s, b.f);
  return b;
}

glm::dmat4 look_at(glm::dvec3 eye, glm::dvec3 target, glm::dvec3 up) {
  const ViewBasis b = view_basis(eye, target, up);
  return from_rows({{{b.s.x, b.s.y, b.s.z, -glm::dot(b.s, eye)},
                     {b.u.x, b.u.y, b.u.z, -glm::dot(b.u, eye)},
                     {-b.f.x, -b.f.y, -b.f.z, glm::dot(b.f, eye)},
                     {0.0, 0.0, 0.0, 1.0}}});
}

}  // namespace

glm::dmat4 translate(glm::dvec3 t) {
  return from_rows({{{1.0, 0.0, 0.0, t.x},
                     {0.0, 1.0, 0.0, t.y},
                     {0.0, 0.0, 1.0, t.z},
                     {0.0, 0.0, 0.0, 1.0}}});
}

glm::dmat4 rotate_x_deg(double deg) {
  const double c = std::cos(glm::radians(deg)), s = std::sin(glm::radians(deg));
  return from_rows({{{1.0, 0.0, 0.0, 0.0},
                     {0.0, c, -s, 0.0},
                     {0.0, s, c, 0.0},
                     {0.0, 0.0, 0.0, 1.0}}});
}

glm::dmat4 rotate_y_deg(double deg) {
  const double c = std::cos(glm::radians(deg)), s = std::sin(glm::radians(deg));
  return from_rows({{{c, 0.0, s, 0.0},
                     {0.0, 1.0, 0.0, 0.0},
                     {-s, 0.0, c, 0.0},
                     {0.0, 0.0, 0.0, 1.0}}});
}

glm::dmat4 rotate_z_deg(double deg) {  // thesis eq. 3.2
  const double c = std::cos(glm::radians(deg)), s = std::sin(glm::radians(deg));
  return from_rows({{{c, -s, 0.0, 0.0},
                     {s, c, 0.0, 0.0},
                     {0.0, 0.0, 1.0, 0.0},
                     {0.0, 0.0, 0.0, 1.0}}});
}

glm::dmat4 scale(glm::dvec3 s) {
  return from_rows({{{s.x, 0.0, 0.0, 0.0},
                     {0.0, s.y, 0.0, 0.0},
                     {0.0, 0.0, s.z, 0.0},
                     {0.0, 0.0, 0.0, 1.0}}});
}

glm::dmat4 model_matrix(glm::dvec3 t, glm::dvec3 rotate_deg, glm::dvec3 s) {
  return translate(t) * rotate_z_deg(rotate_deg.z) * rotate_y_deg(rotate_deg.y) *
         rotate_x_deg(rotate_deg.x) * scale(s);
}

glm::dmat4 look_at(const Camera& c) { return look_at(c.eye, c.target, c.up); }

double perspective_z_min(const Camera& c) { return -c.near / c.far; }

glm::dmat4 normalize_perspective(const Camera& c, double aspect) {
  // S_per: the far plane to z = -1 and the side planes to |x| = -z, |y| = -z.
  const double t = std::tan(glm::radians(c.fov_y_deg) / 2.0);
  const glm::dmat4 s_per = scale({1.0 / (c.far * aspect * t), 1.0 / (c.far * t), 1.0 / c.far});
  return s_per * look_at(c);
}

glm::dmat4 perspective_to_parallel(double z_min) {
  const double k = 1.0 / (1.0 + z_min);
  return from_rows({{{1.0, 0.0, 0.0, 0.0},
                     {0.0, 1.0, 0.0, 0.0},
                     {0.0, 0.0, k, -z_min * k},
                     {0.0, 0.0, -1.0, 0.0}}});
}

glm::dmat4 normalize_parallel(const ParallelView& v) {
  // T_par: the front plane (z = -near) to z = 0; S_par: the box to the
  // canonical parallel volume, far plane to z = -1.
  const glm::dmat4 t_par = translate({0.0, 0.0, v.near});
  const glm::dmat4 s_par =
      scale({1.0 / v.half_width, 1.0 / v.half_height, 1.0 / (v.far - v.near)});
  return s_par * t_par * look_at(v.eye, v.target, v.up);
}

glm::dmat4 thesis_projection(double d, double h, double f) {
  return from_rows({{{d / h, 0.0, 0.0, 0.0},
                     {0.0, d / h, 0.0, 0.0},
                     {0.0, 0.0, f / (f - d), -d * f / (f - d)},
                     {0.0, 0.0, 1.0, 0.0}}});
}

glm::dmat4 viewport(int width, int height) {
  const double hw = width / 2.0, hh = height / 2.0;
  return from_rows({{{hw, 0.0, 0.0, hw},
                     {0.0, -hh, 0.0, hh},
                     {0.0, 0.0, 1.0, 0.0},
                     {0.0, 0.0, 0.0, 1.0}}});
}

std::array<std::array<float, 4>, 4> to_float_rows(const glm::dmat4& m) {
  std::array<std::array<float, 4>, 4> rows{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) rows[r][c] = static_cast<float>(m[c][r]);
  return rows;
}

}  // namespace gfx::matrix_transform
