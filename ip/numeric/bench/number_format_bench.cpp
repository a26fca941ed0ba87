// add, mul, div and from_float through NumberFormat<T> for float18, float32
// and double: one benchmark iteration runs the operation over 1024 operand
// pairs (seeded, in [-100, 100], no zeros), so items/s is operations/s.
//   gfx_numeric_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "gfx/numeric/number_format.h"

namespace {

using gfx::numeric::Float18;
using gfx::numeric::FloatFlags;
using gfx::numeric::NumberFormat;

constexpr int kCount = 1024;

std::vector<float> inputs(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> d(0.01f, 100.0f);
  std::vector<float> v(kCount);
  for (float& x : v) x = (rng() & 1) ? d(rng) : -d(rng);
  return v;
}

template <class T>
std::vector<T> converted(const std::vector<float>& in) {
  std::vector<T> v;
  FloatFlags f;
  for (float x : in) v.push_back(NumberFormat<T>::from_float(x, f));
  return v;
}

template <class T, class Op>
void run_binary(benchmark::State& state, Op op) {
  const std::vector<T> a = converted<T>(inputs(1)), b = converted<T>(inputs(2));
  FloatFlags flags;
  for (auto _ : state) {
    for (int i = 0; i < kCount; ++i) benchmark::DoNotOptimize(op(a[i], b[i], flags));
  }
  benchmark::DoNotOptimize(flags);
  state.SetItemsProcessed(state.iterations() * kCount);
}

template <class T>
void BM_add(benchmark::State& s) { run_binary<T>(s, NumberFormat<T>::add); }
template <class T>
void BM_mul(benchmark::State& s) { run_binary<T>(s, NumberFormat<T>::mul); }
template <class T>
void BM_div(benchmark::State& s) { run_binary<T>(s, NumberFormat<T>::div); }

template <class T>
void BM_from_float(benchmark::State& state) {
  const std::vector<float> in = inputs(3);
  FloatFlags flags;
  for (auto _ : state) {
    for (float x : in) benchmark::DoNotOptimize(NumberFormat<T>::from_float(x, flags));
  }
  benchmark::DoNotOptimize(flags);
  state.SetItemsProcessed(state.iterations() * kCount);
}

#define GFX_FORMATS(bm) \
  BENCHMARK_TEMPLATE(bm, Float18)->Name(#bm "/float18"); \
  BENCHMARK_TEMPLATE(bm, float)->Name(#bm "/float32");   \
  BENCHMARK_TEMPLATE(bm, double)->Name(#bm "/double")

GFX_FORMATS(BM_add);
GFX_FORMATS(BM_mul);
GFX_FORMATS(BM_div);
GFX_FORMATS(BM_from_float);

}  // namespace
