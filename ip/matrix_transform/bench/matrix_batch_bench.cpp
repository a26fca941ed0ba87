// SPDX-License-Identifier: Apache-2.0
// The batch matrix unit (matrix_batch.h): ns a vertex through the four units
// (world, view, projection with the divide by w, screen) on the platform's
// own matrices (the sphere70k camera: eye (0, 0, 4), fov 45, near 1, far 10,
// 320 x 240; the model rotated 20 degrees about x) and 4096 seeded vertices on
// the unit sphere, per number format, path (scalar, simd, simd_skip) and SIMD
// target. One iteration transforms all 4096, so items/s is vertices/s and
// the time an item is ns a vertex.
//   gfx_matrix_batch_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// four_units/F/PATH/TARGET  all four units as one chain (registers hold the
//                           vertex from world to screen)
// two_and_two/F/PATH/TARGET world+view, then projection+screen: how the
//                           pipeline calls them, with the clipper between
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "gfx/matrix_transform/matrix_batch.h"
#include "gfx/matrix_transform/testing/default_chain.h"

namespace {

namespace mt = gfx::matrix_transform;
using gfx::numeric::Float18;
using gfx::numeric::FloatFlags;
using gfx::numeric::NumberFormat;

constexpr std::size_t kCount = 4096;

template <class T>
struct Setup {
  mt::BatchUnit<T> world, view, projection, screen;
  std::vector<T> x, y, z, w;

  Setup() {
    FloatFlags f;
    const mt::testing::Chain c =
        mt::testing::default_chain(mt::model_matrix({0.0, 0.0, 0.0}, {20.0, 0.0, 0.0}, {1.0, 1.0, 1.0}));
    world = mt::BatchUnit<T>(mt::testing::in_format<T>(c.world, f), false);
    view = mt::BatchUnit<T>(mt::testing::in_format<T>(c.view, f), false);
    projection = mt::BatchUnit<T>(mt::testing::in_format<T>(c.projection, f), true);
    screen = mt::BatchUnit<T>(mt::testing::in_format<T>(c.screen, f), false);
    std::mt19937 rng(0x3A7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (std::size_t i = 0; i < kCount; ++i) {
      double p[3], n2 = 0;
      do {
        n2 = 0;
        for (double& c : p) {
          c = u(rng);
          n2 += c * c;
        }
      } while (n2 < 1e-6 || n2 > 1);
      const double s = 1.0 / std::sqrt(n2);
      x.push_back(NumberFormat<T>::from_float(static_cast<float>(p[0] * s), f));
      y.push_back(NumberFormat<T>::from_float(static_cast<float>(p[1] * s), f));
      z.push_back(NumberFormat<T>::from_float(static_cast<float>(p[2] * s), f));
      w.push_back(NumberFormat<T>::one());
    }
  }
};

template <class T>
void run(benchmark::State& state, mt::BatchPath path, std::int64_t target, bool split) {
  mt::pin_simd_target(target);
  const Setup<T> s;
  std::vector<T> ox(kCount), oy(kCount), oz(kCount), ow(kCount);
  FloatFlags fw, fv, fp, fs;
  const mt::BatchStage<T> all[] = {{&s.world, &fw}, {&s.view, &fv}, {&s.projection, &fp}, {&s.screen, &fs}};
  const mt::ConstVertexColumns<T> in(s.x.data(), s.y.data(), s.z.data(), s.w.data());
  const mt::VertexColumns<T> out{ox.data(), oy.data(), oz.data(), ow.data()};
  for (auto _ : state) {
    if (split) {
      mt::transform_batch(all, 2, in, out, kCount, path);
      mt::transform_batch(all + 2, 2, mt::ConstVertexColumns<T>(out), out, kCount, path);
    } else {
      mt::transform_batch(all, 4, in, out, kCount, path);
    }
    benchmark::DoNotOptimize(ox.data());
    benchmark::ClobberMemory();
  }
  benchmark::DoNotOptimize(fw.total() + fv.total() + fp.total() + fs.total());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kCount));
  state.counters["ns_a_vertex"] = benchmark::Counter(static_cast<double>(state.iterations() * kCount),
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  mt::pin_simd_target(0);
}

template <class T>
void register_format(const char* format) {
  for (bool split : {false, true}) {
    const std::string kind = split ? "two_and_two/" : "four_units/";
    benchmark::RegisterBenchmark((kind + format + "/scalar").c_str(), [split](benchmark::State& st) {
      run<T>(st, mt::BatchPath::scalar, 0, split);
    });
    for (const auto& t : mt::simd_targets())
      for (mt::BatchPath path : {mt::BatchPath::simd, mt::BatchPath::simd_skip}) {
        const std::string name = kind + format + "/" + mt::batch_path_name(path) + "/" + t.name;
        const std::int64_t id = t.id;
        benchmark::RegisterBenchmark(name.c_str(), [path, id, split](benchmark::State& st) {
          run<T>(st, path, id, split);
        });
      }
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_format<Float18>("float18");
  register_format<float>("float32");
  register_format<double>("double");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
