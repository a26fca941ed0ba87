// SPDX-License-Identifier: Apache-2.0
// The rasterizer's Bresenham loop on 1024 seeded lines inside the 320 x 240
// frame, plotting into a frame-sized array, for three length mixes:
//   short  1 to 4 pixels long (the 70,000-triangle sphere averages about 2)
//   long   100 to 320 pixels (the fill-rate case)
//   mix    lengths log-uniform from 1 to 320
// in all eight octants. The drawing itself is integer arithmetic, the same in
// every number format; draw_line/<mix> measures it alone, and
// to_pixel_draw/<format>/<mix> adds the float-to-integer stage in front of
// it (screen coordinates in T, floor and saturate, then draw), which is what
// differs by format. items/s is pixels/s; the lines/s counter is lines/s.
// draw_line_interior/<mix> is the reference level's form: the pixels but the
// endpoints, by index (the same lines and count). to_pixel/<format> and
// to_pixel_inside/<format> time float to integer alone on the 2048
// endpoints (items/s: endpoints/s), the second its inside-the-viewport path
// the reference level tries first.
//   gfx_rasterizer_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "gfx/float_to_int/float_to_int.h"
#include "gfx/numeric/testing/formats.h"
#include "gfx/rasterizer/draw_line.h"
#include "gfx/rasterizer/line_interior.h"

namespace {

namespace f2i = gfx::float_to_int;
using gfx::numeric::FloatFlags;
using gfx::numeric::NumberFormat;
using gfx::rasterizer::draw_line;
using gfx::rasterizer::draw_line_interior;

constexpr int kCount = 1024;
constexpr int kWidth = 320, kHeight = 240;
constexpr double kPi = 3.14159265358979323846;

enum Mix { short_lines, long_lines, mixed };

struct ScreenSegment {
  double x0, y0, x1, y1;  // screen coordinates, inside the frame
};

std::vector<ScreenSegment> segments(Mix mix) {
  std::mt19937 rng(0xB5E + static_cast<unsigned>(mix));
  auto u = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  std::vector<ScreenSegment> v;
  while (static_cast<int>(v.size()) < kCount) {
    double len = 0.0;
    switch (mix) {
      case short_lines: len = u(1.0, 4.0); break;
      case long_lines: len = u(100.0, 320.0); break;
      case mixed: len = std::exp(u(0.0, std::log(320.0))); break;
    }
    const double a = u(0.0, 2.0 * kPi);
    const double x0 = u(0.0, kWidth), y0 = u(0.0, kHeight);
    const double x1 = x0 + len * std::cos(a), y1 = y0 + len * std::sin(a);
    if (x1 < 0.0 || x1 >= kWidth || y1 < 0.0 || y1 >= kHeight) continue;  // keep it in the frame
    v.push_back({x0, y0, x1, y1});
  }
  return v;
}

// draw_line, or (interior) draw_line_interior by pixel index.
template <Mix mix, bool interior = false>
void BM_draw_line(benchmark::State& state) {
  std::vector<int> ends;
  for (const auto& s : segments(mix))
    for (double c : {s.x0, s.y0, s.x1, s.y1}) ends.push_back(static_cast<int>(c));
  std::vector<std::uint32_t> frame(kWidth * kHeight);
  std::size_t pixels = 0;
  for (auto _ : state) {
    for (int i = 0; i < kCount; ++i) {
      const int* e = &ends[4 * i];
      if constexpr (interior)
        pixels += static_cast<std::size_t>(
            draw_line_interior(e[0], e[1], e[2], e[3], kWidth, [&](std::size_t k) { frame[k] = 0x3FFFF; }));
      else
        pixels += draw_line(e[0], e[1], e[2], e[3], [&](int x, int y) { frame[y * kWidth + x] = 0x3FFFF; });
    }
    benchmark::ClobberMemory();
  }
  benchmark::DoNotOptimize(frame.data());
  state.SetItemsProcessed(static_cast<std::int64_t>(pixels));
  state.counters["lines/s"] = benchmark::Counter(static_cast<double>(state.iterations()) * kCount,
                                                 benchmark::Counter::kIsRate);
}

// The segments' endpoints x0, y0, x1, y1 in T.
template <class T>
std::vector<T> ends_in(Mix mix, FloatFlags& flags) {
  std::vector<T> ends;
  for (const auto& s : segments(mix))
    for (double c : {s.x0, s.y0, s.x1, s.y1}) ends.push_back(NumberFormat<T>::from_double(c, flags));
  return ends;
}

template <class T, bool inside_first>
void BM_float_to_int(benchmark::State& state) {
  FloatFlags flags;
  f2i::SaturationCounts sat;
  const std::vector<T> ends = ends_in<T>(mixed, flags);
  std::vector<f2i::ScreenPoint> out(ends.size() / 2);  // one pixel a pair x, y
  for (auto _ : state) {
    constexpr f2i::Resolution res{kWidth, kHeight};
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (inside_first && f2i::to_pixel_inside(ends[2 * i], ends[2 * i + 1], res, out[i])) continue;
      out[i] = f2i::to_pixel(ends[2 * i], ends[2 * i + 1], res, sat, flags);
    }
    benchmark::ClobberMemory();
  }
  benchmark::DoNotOptimize(out.data());
  benchmark::DoNotOptimize(flags);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(out.size()));
}

template <class T, Mix mix>
void BM_to_pixel_draw(benchmark::State& state) {
  FloatFlags flags;
  const std::vector<T> ends = ends_in<T>(mix, flags);
  const f2i::Resolution res{kWidth, kHeight};
  f2i::SaturationCounts sat;
  std::vector<std::uint32_t> frame(kWidth * kHeight);
  std::size_t pixels = 0;
  for (auto _ : state) {
    for (int i = 0; i < kCount; ++i) {
      const T* e = &ends[4 * i];
      const auto a = f2i::to_pixel(e[0], e[1], res, sat, flags);
      const auto b = f2i::to_pixel(e[2], e[3], res, sat, flags);
      pixels += draw_line(a.x, a.y, b.x, b.y, [&](int x, int y) { frame[y * kWidth + x] = 0x3FFFF; });
    }
    benchmark::ClobberMemory();
  }
  benchmark::DoNotOptimize(frame.data());
  benchmark::DoNotOptimize(flags);
  state.SetItemsProcessed(static_cast<std::int64_t>(pixels));
  state.counters["lines/s"] = benchmark::Counter(static_cast<double>(state.iterations()) * kCount,
                                                 benchmark::Counter::kIsRate);
}

BENCHMARK_TEMPLATE(BM_draw_line, short_lines)->Name("BM_draw_line/short");
BENCHMARK_TEMPLATE(BM_draw_line, long_lines)->Name("BM_draw_line/long");
BENCHMARK_TEMPLATE(BM_draw_line, mixed)->Name("BM_draw_line/mix");
BENCHMARK_TEMPLATE(BM_draw_line, short_lines, true)->Name("BM_draw_line_interior/short");
BENCHMARK_TEMPLATE(BM_draw_line, long_lines, true)->Name("BM_draw_line_interior/long");
BENCHMARK_TEMPLATE(BM_draw_line, mixed, true)->Name("BM_draw_line_interior/mix");

#define GFX_MIXES(T, fmt)                                                                   \
  BENCHMARK_TEMPLATE(BM_to_pixel_draw, T, short_lines)->Name("BM_to_pixel_draw/" fmt "/short"); \
  BENCHMARK_TEMPLATE(BM_to_pixel_draw, T, long_lines)->Name("BM_to_pixel_draw/" fmt "/long");   \
  BENCHMARK_TEMPLATE(BM_to_pixel_draw, T, mixed)->Name("BM_to_pixel_draw/" fmt "/mix");

GFX_FOR_EACH_FORMAT(GFX_MIXES)

#define GFX_F2I(T, fmt)                                                                  \
  BENCHMARK_TEMPLATE(BM_float_to_int, T, false)->Name("BM_to_pixel/" fmt);        \
  BENCHMARK_TEMPLATE(BM_float_to_int, T, true)->Name("BM_to_pixel_inside/" fmt);

GFX_FOR_EACH_FORMAT(GFX_F2I)

}  // namespace
