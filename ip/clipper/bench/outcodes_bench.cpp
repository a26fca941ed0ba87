// SPDX-License-Identifier: Apache-2.0
// The batch outcodes (outcode.h: outcodes(), float32 four at a time in
// outcode_lanes.h) against outcode() vertex by vertex (float18: on order
// keys, four lanes at once) and against the comparisons one by one
// (outcode_by_compares), per number format, on
// 4096 seeded vertices around the canonical perspective volume (z_min =
// -0.1), a third of them outside. items/s is vertices/s.
//   gfx_outcodes_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>
#include <vector>

#include "gfx/clipper/outcode.h"
#include "gfx/numeric/testing/formats.h"

namespace {

constexpr int kCount = 4096;
namespace cl = gfx::clipper;
using gfx::numeric::FloatFlags;
using gfx::numeric::NumberFormat;

template <class T>
struct Columns {
  std::vector<T> c[4];
  std::vector<gfx::numeric::Vec4<T>> p;  // the same vertices as the clipper's tokens hold them
  cl::ClipVolume<T> vol;
  Columns() {
    using N = NumberFormat<T>;
    FloatFlags f;
    vol = cl::perspective_volume(N::from_double(-0.1, f));
    std::mt19937 rng(0x0C0DE);
    std::uniform_real_distribution<double> u(-1.0, 1.0), uz(-1.2, -0.05);
    for (int i = 0; i < kCount; ++i) {
      const double z = uz(rng);
      c[0].push_back(N::from_double(-z * 1.3 * u(rng), f));
      c[1].push_back(N::from_double(-z * 1.3 * u(rng), f));
      c[2].push_back(N::from_double(z, f));
      c[3].push_back(N::one());
      p.push_back({c[0].back(), c[1].back(), c[2].back(), c[3].back()});
    }
  }
};

template <class T>
void BM_outcodes_batch(benchmark::State& state) {
  const Columns<T> cols;
  std::vector<std::uint8_t> code(kCount);
  for (auto _ : state) {
    cl::outcodes(cols.c[0].data(), cols.c[1].data(), cols.c[2].data(), cols.c[3].data(), kCount, cols.vol, code.data());
    benchmark::ClobberMemory();
  }
  benchmark::DoNotOptimize(code.data());
  state.SetItemsProcessed(state.iterations() * kCount);
}

// One outcode a vertex, through `outcode_of` (the vertices as the clipper's
// tokens hold them).
template <class T, class OutcodeOf>
void run_per_vertex(benchmark::State& state, OutcodeOf&& outcode_of) {
  const Columns<T> cols;
  std::vector<std::uint8_t> code(kCount);
  FloatFlags f;
  for (auto _ : state) {
    for (int i = 0; i < kCount; ++i)
      code[i] = outcode_of(cols.p[i], cols.vol, f);
    benchmark::ClobberMemory();
  }
  benchmark::DoNotOptimize(code.data());
  benchmark::DoNotOptimize(f);
  state.SetItemsProcessed(state.iterations() * kCount);
}

template <class T>
void BM_outcode_per_vertex(benchmark::State& state) {
  run_per_vertex<T>(state, [](const auto& p, const auto& v, FloatFlags& f) { return cl::outcode(p, v, f); });
}

// The six NumberFormat<T> comparisons one by one: outcode() in float32 and
// double, and what float18's on order keys replaces.
template <class T>
void BM_outcode_by_compares(benchmark::State& state) {
  run_per_vertex<T>(state,
                    [](const auto& p, const auto& v, FloatFlags& f) { return cl::detail::outcode_by_compares(p, v, f); });
}

GFX_BENCHMARK_FORMATS(BM_outcodes_batch);
GFX_BENCHMARK_FORMATS(BM_outcode_per_vertex);
GFX_BENCHMARK_FORMATS(BM_outcode_by_compares);

}  // namespace
