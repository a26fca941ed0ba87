// SPDX-License-Identifier: Apache-2.0
// The operations of NumberFormat<T> for float18, float32 and double: add,
// sub, mul, div, lt (an ordered compare), the conversions from float (the
// input converters), from double, to double, and to_int_floor (the
// float-to-integer stage, on screen-sized values). One benchmark iteration
// runs the operation over 1024 operands or operand pairs (seeded, in
// [-100, 100], no zeros), so items/s is operations/s.
//   gfx_numeric_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "gfx/numeric/number_format.h"
#include "gfx/numeric/testing/formats.h"

namespace {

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
void BM_sub(benchmark::State& s) { run_binary<T>(s, NumberFormat<T>::sub); }
template <class T>
void BM_mul(benchmark::State& s) { run_binary<T>(s, NumberFormat<T>::mul); }
template <class T>
void BM_div(benchmark::State& s) { run_binary<T>(s, NumberFormat<T>::div); }

template <class T>
void BM_lt(benchmark::State& s) { run_binary<T>(s, NumberFormat<T>::lt); }

template <class T, class Op>
void run_unary(benchmark::State& state, const std::vector<T>& in, Op op) {
  FloatFlags flags;
  for (auto _ : state) {
    for (const T& x : in) benchmark::DoNotOptimize(op(x, flags));
  }
  benchmark::DoNotOptimize(flags);
  state.SetItemsProcessed(state.iterations() * kCount);
}

template <class T>
void BM_from_double(benchmark::State& state) {
  std::vector<double> in;
  for (float x : inputs(4)) in.push_back(static_cast<double>(x) * (1.0 + 1e-9));  // not float-exact
  run_unary<double>(state, in, NumberFormat<T>::from_double);
}

template <class T>
void BM_to_double(benchmark::State& state) {
  run_unary<T>(state, converted<T>(inputs(5)), [](T x, FloatFlags&) { return NumberFormat<T>::to_double(x); });
}

template <class T>
void BM_to_int_floor(benchmark::State& state) {
  std::vector<float> in = inputs(6);
  for (float& x : in) x *= 3.2f;  // screen coordinates, about [-320, 320]
  run_unary<T>(state, converted<T>(in), NumberFormat<T>::to_int_floor);
}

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

GFX_BENCHMARK_FORMATS(BM_add);
GFX_BENCHMARK_FORMATS(BM_sub);
GFX_BENCHMARK_FORMATS(BM_mul);
GFX_BENCHMARK_FORMATS(BM_div);
GFX_BENCHMARK_FORMATS(BM_lt);
GFX_BENCHMARK_FORMATS(BM_from_float);
GFX_BENCHMARK_FORMATS(BM_from_double);
GFX_BENCHMARK_FORMATS(BM_to_double);
GFX_BENCHMARK_FORMATS(BM_to_int_floor);

}  // namespace
