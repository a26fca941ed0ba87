// SPDX-License-Identifier: Apache-2.0
// Tests of the matrix builders (matrices.h): against GLM's own where they
// overlap, the Foley chain against gluPerspective + OpenGL's viewport, the
// canonical volumes' corners, and the thesis's Fig. 2.6 matrix.
#include "gfx/matrix_transform/matrices.h"

#include <cmath>
#include <random>
#include <type_traits>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "gfx/matrix_transform/matrix_unit.h"

namespace {

namespace mt = gfx::matrix_transform;
using glm::dmat4;
using glm::dvec3;
using glm::dvec4;

void expect_near(const dmat4& a, const dmat4& b, double tol) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], tol) << "row " << r << " col " << c;
}

void expect_near(dvec3 a, dvec3 b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

dvec3 apply(const dmat4& m, dvec3 p) { return dvec3(m * dvec4(p, 1.0)); }

dvec3 apply_divide(const dmat4& m, dvec3 p) {
  const dvec4 q = m * dvec4(p, 1.0);
  return dvec3(q) / q.w;
}

mt::Camera test_camera() {
  mt::Camera c;
  c.eye = {3.0, 2.0, 5.0};
  c.target = {-0.5, 0.25, -1.0};
  c.up = {0.1, 1.0, 0.0};
  c.fov_y_deg = 50.0;
  c.near = 0.5;
  c.far = 40.0;
  return c;
}

// The frustum's corner (sx, sy = +-1) at distance dist in front of the eye.
dvec3 frustum_corner(const mt::Camera& c, double aspect, double sx, double sy, double dist) {
  const dvec3 f = glm::normalize(c.target - c.eye);
  const dvec3 s = glm::normalize(glm::cross(f, c.up));
  const dvec3 u = glm::cross(s, f);
  const double t = std::tan(glm::radians(c.fov_y_deg) / 2.0);
  return c.eye + f * dist + s * (sx * aspect * t * dist) + u * (sy * t * dist);
}

TEST(Matrices, ModellingTransformationsMatchGlm) {
  const dmat4 id(1.0);
  expect_near(mt::translate({1.5, -2.0, 3.25}), glm::translate(id, dvec3(1.5, -2.0, 3.25)), 1e-15);
  expect_near(mt::scale({2.0, 0.5, -3.0}), glm::scale(id, dvec3(2.0, 0.5, -3.0)), 1e-15);
  for (double deg : {0.0, 30.0, -45.0, 90.0, 123.4, 270.0}) {
    const double a = glm::radians(deg);
    expect_near(mt::rotate_x_deg(deg), glm::rotate(id, a, dvec3(1, 0, 0)), 1e-15);
    expect_near(mt::rotate_y_deg(deg), glm::rotate(id, a, dvec3(0, 1, 0)), 1e-15);
    expect_near(mt::rotate_z_deg(deg), glm::rotate(id, a, dvec3(0, 0, 1)), 1e-15);
  }
}

TEST(Matrices, RotationsAreRightHanded) {
  expect_near(apply(mt::rotate_x_deg(90.0), {0, 1, 0}), {0, 0, 1}, 1e-15);  // y -> z
  expect_near(apply(mt::rotate_y_deg(90.0), {0, 0, 1}), {1, 0, 0}, 1e-15);  // z -> x
  expect_near(apply(mt::rotate_z_deg(90.0), {1, 0, 0}), {0, 1, 0}, 1e-15);  // x -> y
}

TEST(Matrices, ModelMatrixIsTRzRyRxS) {
  const dvec3 t(1.0, -2.0, 0.5), r(10.0, 20.0, 30.0), s(2.0, 3.0, 0.5);
  const dmat4 id(1.0);
  const dmat4 want = glm::translate(id, t) * glm::rotate(id, glm::radians(r.z), dvec3(0, 0, 1)) *
                     glm::rotate(id, glm::radians(r.y), dvec3(0, 1, 0)) *
                     glm::rotate(id, glm::radians(r.x), dvec3(1, 0, 0)) * glm::scale(id, s);
  expect_near(mt::model_matrix(t, r, s), want, 1e-14);
  // Scale first, then x before y: (0,1,0) -S-> (0,3,0) -Rx90-> (0,0,3) -Ry90-> (3,0,0).
  expect_near(apply(mt::model_matrix({0, 0, 0}, {90, 90, 0}, {1, 3, 1}), {0, 1, 0}), {3, 0, 0},
              1e-14);
  // Translate last: the translation is not scaled or rotated.
  expect_near(apply(mt::model_matrix({5, 0, 0}, {0, 0, 90}, {2, 2, 2}), {0, 0, 0}), {5, 0, 0},
              1e-15);
}

TEST(Matrices, LookAtMatchesGlmAndLooksDownMinusZ) {
  const mt::Camera c = test_camera();
  expect_near(mt::look_at(c), glm::lookAtRH(c.eye, c.target, c.up), 1e-14);
  expect_near(apply(mt::look_at(c), c.eye), {0, 0, 0}, 1e-14);
  const double dist = glm::length(c.target - c.eye);
  expect_near(apply(mt::look_at(c), c.target), {0, 0, -dist}, 1e-13);
}

TEST(Matrices, FoleyChainMatchesGluPerspectiveAndOpenGlViewport) {
  const int width = 320, height = 240;
  const double aspect = double(width) / height;
  const mt::Camera c = test_camera();
  const dmat4 n_per = mt::normalize_perspective(c, aspect);
  const dmat4 composed = mt::viewport(width, height) *
                         mt::perspective_to_parallel(mt::perspective_z_min(c)) * n_per;
  const dmat4 gl = glm::perspectiveRH_NO(glm::radians(c.fov_y_deg), aspect, c.near, c.far) *
                   glm::lookAtRH(c.eye, c.target, c.up);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.5, 1.5), depth(0.5 * c.near, 1.5 * c.far);  // inside and outside
  for (int i = 0; i < 1000; ++i) {
    const dvec3 p = frustum_corner(c, aspect, u(rng), u(rng), depth(rng));
    // Ours: N_per, then M and the divide by w, then the viewport.
    const dvec4 q = mt::perspective_to_parallel(mt::perspective_z_min(c)) * n_per * dvec4(p, 1.0);
    const dvec3 screen = apply(mt::viewport(width, height), dvec3(q) / q.w);
    // The viewport is affine, so the composed matrix with one final divide agrees.
    expect_near(apply_divide(composed, p), screen, 1e-9);
    // OpenGL: clip, divide, glViewport, then y flipped to a top-left origin.
    const dvec3 ndc = apply_divide(gl, p);
    const double gx = (ndc.x + 1.0) * width / 2.0;
    const double gy = height - (ndc.y + 1.0) * height / 2.0;
    EXPECT_NEAR(screen.x, gx, 1e-9);
    EXPECT_NEAR(screen.y, gy, 1e-9);
    // Depth: ours near -> 0, far -> -1; OpenGL near -> -1, far -> +1.
    EXPECT_NEAR(screen.z, -(ndc.z + 1.0) / 2.0, 1e-9);
  }
}

TEST(Matrices, FrustumCornersMapToTheCanonicalVolumes) {
  const double aspect = 4.0 / 3.0;
  const mt::Camera c = test_camera();
  const double z_min = mt::perspective_z_min(c);
  EXPECT_DOUBLE_EQ(z_min, -c.near / c.far);
  const dmat4 n_per = mt::normalize_perspective(c, aspect);
  const dmat4 m = mt::perspective_to_parallel(z_min);
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) {
      const dvec3 near_corner = frustum_corner(c, aspect, sx, sy, c.near);
      const dvec3 far_corner = frustum_corner(c, aspect, sx, sy, c.far);
      // Canonical perspective volume: |x| = -z, |y| = -z at z = z_min and z = -1.
      expect_near(apply(n_per, near_corner), {-sx * z_min, -sy * z_min, z_min}, 1e-12);
      expect_near(apply(n_per, far_corner), {sx, sy, -1.0}, 1e-12);
      // Canonical parallel volume after M and the divide.
      expect_near(apply_divide(m * n_per, near_corner), {sx, sy, 0.0}, 1e-12);
      expect_near(apply_divide(m * n_per, far_corner), {sx, sy, -1.0}, 1e-12);
    }
}

TEST(Matrices, PerspectiveToParallelHasFoleysRows) {
  const double z_min = -0.125;
  const dmat4 m = mt::perspective_to_parallel(z_min);
  const double k = 1.0 / (1.0 + z_min);
  const dmat4 want(1, 0, 0, 0,  // GLM takes columns
                   0, 1, 0, 0,  //
                   0, 0, k, -1,  //
                   0, 0, -z_min * k, 0);
  expect_near(m, want, 1e-15);
}

TEST(Matrices, NormalizeParallelMapsTheBoxCornersToTheCanonicalVolume) {
  mt::ParallelView v;
  v.eye = {1.0, 4.0, -2.0};
  v.target = {0.0, 0.0, 0.0};
  v.up = {0.0, 1.0, 0.0};
  v.half_width = 3.0;
  v.half_height = 2.0;
  v.near = 1.0;
  v.far = 9.0;
  const dmat4 n_par = mt::normalize_parallel(v);
  const dvec3 f = glm::normalize(v.target - v.eye);
  const dvec3 s = glm::normalize(glm::cross(f, v.up));
  const dvec3 u = glm::cross(s, f);
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) {
      const dvec3 side = s * (sx * v.half_width) + u * (sy * v.half_height);
      expect_near(apply(n_par, v.eye + f * v.near + side), {sx, sy, 0.0}, 1e-12);
      expect_near(apply(n_par, v.eye + f * v.far + side), {sx, sy, -1.0}, 1e-12);
    }
  // Agrees with glm::orthoRH_NO in x and y (its z runs near -1 .. far +1).
  const dmat4 gl = glm::orthoRH_NO(-v.half_width, v.half_width, -v.half_height, v.half_height,
                                   v.near, v.far) *
                   glm::lookAtRH(v.eye, v.target, v.up);
  const dvec3 p(0.3, -0.7, 1.1);
  expect_near(apply(n_par, p), {apply(gl, p).x, apply(gl, p).y, -(apply(gl, p).z + 1.0) / 2.0},
              1e-12);
}

TEST(Matrices, ThesisProjectionIsTheLeftHandedFormOfFoleysMTimesSper) {
  const double d = 0.5, f = 20.0, h = 0.375;
  const dmat4 p = mt::thesis_projection(d, h, f);
  // Left-handed view space, w = z_v: near -> z 0, far -> z 1, window edge -> 1.
  expect_near(apply_divide(p, {h, -h, d}), {1.0, -1.0, 0.0}, 1e-14);
  expect_near(apply_divide(p, {h * f / d, h * f / d, f}), {1.0, 1.0, 1.0}, 1e-13);
  EXPECT_DOUBLE_EQ((p * dvec4(1, 2, 3, 1)).w, 3.0);
  // M * N_per = (1/far) * D * P * D * look_at, D = diag(1, 1, -1, 1), aspect 1.
  mt::Camera c = test_camera();
  c.near = d;
  c.far = f;
  c.fov_y_deg = glm::degrees(2.0 * std::atan(h / d));
  const dmat4 flip = mt::scale({1.0, 1.0, -1.0});
  const dmat4 foley = mt::perspective_to_parallel(mt::perspective_z_min(c)) *
                      mt::normalize_perspective(c, 1.0);
  expect_near(foley, (1.0 / f) * flip * p * flip * mt::look_at(c), 1e-13);
}

TEST(Matrices, ViewportMapsNdcToPixelEdgesTopLeftOrigin) {
  const dmat4 vp = mt::viewport(320, 240);
  expect_near(apply(vp, {-1.0, 1.0, 0.25}), {0.0, 0.0, 0.25}, 1e-15);
  expect_near(apply(vp, {1.0, -1.0, -0.5}), {320.0, 240.0, -0.5}, 1e-15);
  expect_near(apply(vp, {0.0, 0.0, 0.0}), {160.0, 120.0, 0.0}, 1e-15);
  expect_near(apply(vp, {1.0, 1.0, 0.0}), {320.0, 0.0, 0.0}, 1e-15);
}

TEST(Matrices, FloatRowsAreRowMajor) {
  const auto rows = mt::to_float_rows(mt::translate({1.0, 2.0, 3.0}) * mt::scale({4.0, 5.0, 6.0}));
  const std::array<std::array<float, 4>, 4> want{
      {{4, 0, 0, 1}, {0, 5, 0, 2}, {0, 0, 6, 3}, {0, 0, 0, 1}}};
  EXPECT_EQ(rows, want);
}

// The host's float32 rows through the unit in each format agree with double.
template <class T>
class MatricesThroughUnitTest : public ::testing::Test {};
using NumberTypes = ::testing::Types<gfx::numeric::Float18, float, double>;
TYPED_TEST_SUITE(MatricesThroughUnitTest, NumberTypes);

TYPED_TEST(MatricesThroughUnitTest, ProjectionChainAgreesWithDouble) {
  using T = TypeParam;
  using N = gfx::numeric::NumberFormat<T>;
  const mt::Camera c = test_camera();
  const double aspect = 4.0 / 3.0;
  const dmat4 n_per = mt::normalize_perspective(c, aspect);
  const dmat4 m = mt::perspective_to_parallel(mt::perspective_z_min(c));
  gfx::numeric::FloatFlags fl;
  const auto view = mt::matrix_from_rows<T>(mt::to_float_rows(n_per), fl);
  const auto proj = mt::matrix_from_rows<T>(mt::to_float_rows(m), fl);
  // float18 keeps 13 significant bits: allow a few ulps of 2^-12 on |v| <= 1.
  const double tol = std::is_same_v<T, gfx::numeric::Float18> ? 4e-3 : 1e-5;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.9, 0.9), depth(2.0, 30.0);
  for (int i = 0; i < 200; ++i) {
    const dvec3 p = frustum_corner(c, aspect, u(rng), u(rng), depth(rng));
    const auto v = mt::vertex_from_float<T>(float(p.x), float(p.y), float(p.z), 1.0f, fl);
    const auto r = mt::transform(proj, mt::transform(view, v, false, fl), true, fl);
    const dvec3 want = apply_divide(m * n_per, p);
    EXPECT_NEAR(N::to_double(r.x), want.x, tol);
    EXPECT_NEAR(N::to_double(r.y), want.y, tol);
    EXPECT_NEAR(N::to_double(r.z), want.z, tol);
    EXPECT_EQ(r.w, N::one());
  }
  EXPECT_EQ(fl.overflow, 0u);
  EXPECT_EQ(fl.invalid, 0u);
  EXPECT_EQ(fl.div_by_zero, 0u);
  // float18's smallest normal is 2^-14: N_per's entries (scaled by 1/far)
  // times a coordinate near zero give products that flush to zero.
  if (!std::is_same_v<T, gfx::numeric::Float18>) {
    EXPECT_EQ(fl.underflow, 0u);
  }
}

}  // namespace
