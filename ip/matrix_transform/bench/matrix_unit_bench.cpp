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

#include "gfx/matrix_transform/matrix_unit.h"
#include "gfx/matrix_transform/testing/default_chain.h"
#include "gfx/numeric/testing/formats.h"

namespace {

namespace mt = gfx::matrix_transform;
using gfx::numeric::FloatFlags;
using gfx::numeric::Vec4;

constexpr int kCount = 1024;

template <class T>
struct Unit {
  mt::Mat4<T> world, view, projection, screen;
  std::vector<Vec4<T>> vertices;

  Unit() {
    FloatFlags f;
    const mt::testing::Chain c = mt::testing::default_chain(mt::testing::turned_model());
    world = mt::testing::in_format<T>(c.world, f);
    view = mt::testing::in_format<T>(c.view, f);
    projection = mt::testing::in_format<T>(c.projection, f);
    screen = mt::testing::in_format<T>(c.screen, f);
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

GFX_BENCHMARK_FORMATS(BM_multiply);
GFX_BENCHMARK_FORMATS(BM_transform_normalize);
GFX_BENCHMARK_FORMATS(BM_chain);

}  // namespace
