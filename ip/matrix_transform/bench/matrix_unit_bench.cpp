// SPDX-License-Identifier: Apache-2.0
// The matrix transformation unit's arithmetic per number format (float18,
// float32, double), on the platform's own matrices (default camera: eye
// (0, 0, 4), fov 45, near 1, far 10; 320 x 240) and 1024 seeded model-space
// vertices in the unit cube. One iteration transforms all 1024, so items/s
// is vertices/s:
//   multiply            world matrix, 16 mul + 12 add (world, view, screen)
//   transform_normalize projection matrix and the divide by w (projection)
//   chain               world, view, projection (with divide), screen: the
//                       four units one vertex goes through (no clipping)
//   gfx_matrix_transform_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "gfx/matrix_transform/matrices.h"
#include "gfx/matrix_transform/matrix_unit.h"

namespace {

namespace mt = gfx::matrix_transform;
using gfx::numeric::Float18;
using gfx::numeric::FloatFlags;
using gfx::numeric::Vec4;

constexpr int kCount = 1024;

template <class T>
struct Unit {
  mt::Mat4<T> world, view, projection, screen;
  std::vector<Vec4<T>> vertices;

  Unit() {
    mt::Camera cam;
    cam.eye = {0.0, 0.0, 4.0};
    cam.target = {0.0, 0.0, 0.0};
    cam.fov_y_deg = 45.0;
    cam.near = 1.0;
    cam.far = 10.0;
    FloatFlags f;
    world = mt::matrix_from_rows<T>(
        mt::to_float_rows(mt::model_matrix({0.0, -0.2, 0.0}, {20.0, 30.0, 0.0}, {0.8, 0.8, 0.8})), f);
    view = mt::matrix_from_rows<T>(mt::to_float_rows(mt::normalize_perspective(cam, 320.0 / 240.0)), f);
    projection =
        mt::matrix_from_rows<T>(mt::to_float_rows(mt::perspective_to_parallel(mt::perspective_z_min(cam))), f);
    screen = mt::matrix_from_rows<T>(mt::to_float_rows(mt::viewport(320, 240)), f);
    std::mt19937 rng(0x3A7);
    std::uniform_real_distribution<float> d(-1.0f, 1.0f);
    for (int i = 0; i < kCount; ++i) vertices.push_back(mt::vertex_from_float<T>(d(rng), d(rng), d(rng), 1.0f, f));
  }
};

template <class T>
void BM_multiply(benchmark::State& state) {
  const Unit<T> u;
  FloatFlags flags;
  for (auto _ : state) {
    for (const auto& v : u.vertices) benchmark::DoNotOptimize(mt::multiply(u.world, v, flags));
  }
  benchmark::DoNotOptimize(flags);
  state.SetItemsProcessed(state.iterations() * kCount);
}

template <class T>
void BM_transform_normalize(benchmark::State& state) {
  const Unit<T> u;
  std::vector<Vec4<T>> in;  // view-space vertices, so w is the projection's
  FloatFlags flags;
  for (const auto& v : u.vertices) in.push_back(mt::multiply(u.view, mt::multiply(u.world, v, flags), flags));
  for (auto _ : state) {
    for (const auto& v : in) benchmark::DoNotOptimize(mt::transform(u.projection, v, true, flags));
  }
  benchmark::DoNotOptimize(flags);
  state.SetItemsProcessed(state.iterations() * kCount);
}

template <class T>
void BM_chain(benchmark::State& state) {
  const Unit<T> u;
  FloatFlags flags;
  for (auto _ : state) {
    for (const auto& v : u.vertices) {
      const Vec4<T> world = mt::transform(u.world, v, false, flags);
      const Vec4<T> view = mt::transform(u.view, world, false, flags);
      const Vec4<T> proj = mt::transform(u.projection, view, true, flags);
      benchmark::DoNotOptimize(mt::transform(u.screen, proj, false, flags));
    }
  }
  benchmark::DoNotOptimize(flags);
  state.SetItemsProcessed(state.iterations() * kCount);
}

#define GFX_FORMATS(bm)                                  \
  BENCHMARK_TEMPLATE(bm, Float18)->Name(#bm "/float18"); \
  BENCHMARK_TEMPLATE(bm, float)->Name(#bm "/float32");   \
  BENCHMARK_TEMPLATE(bm, double)->Name(#bm "/double")

GFX_FORMATS(BM_multiply);
GFX_FORMATS(BM_transform_normalize);
GFX_FORMATS(BM_chain);

}  // namespace
