// SPDX-License-Identifier: Apache-2.0
// clip_line per number format (float18, float32, double) against the
// canonical perspective volume the platform clips in (thesis Table 3.2:
// |x|, |y| <= -z, -1 <= z <= z_min, z_min = -0.1 for near 1, far 10), on
// 1024 seeded segments of one kind per benchmark:
//   inside    both endpoints inside: trivially accepted
//   outside   both beyond the same plane: trivially rejected
//   crossing  one inside, one outside: clipped once (or twice past a corner)
//   spanning  both outside on opposite sides: clipped at both ends, or
//             clipped away when it passes beside the volume
//   mix       a quarter of each, interleaved (the realistic case)
// One iteration clips all 1024, so items/s is lines/s. The counters give the
// share of each outcome, to show what was measured.
//   gfx_clipper_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <array>
#include <random>
#include <vector>

#include "gfx/clipper/clip_line.h"
#include "gfx/numeric/testing/formats.h"

namespace {

namespace cl = gfx::clipper;
using gfx::numeric::FloatFlags;
using gfx::numeric::NumberFormat;
using gfx::numeric::Vec4;

constexpr int kCount = 1024;
constexpr double kZMin = -0.1;

enum Kind { inside, outside, crossing, spanning, mix };

struct Point {
  double x, y, z;
};

class Segments {
 public:
  explicit Segments(unsigned seed) : rng_(seed) {}

  Point in_volume() {
    const double z = u(-0.95, kZMin - 0.01);
    return {-z * u(-0.95, 0.95), -z * u(-0.95, 0.95), z};
  }
  // Beyond one of the six planes (side: 0..5 = left, right, below, above,
  // behind the far plane, in front of the near plane).
  Point beyond(int side) {
    Point p = in_volume();
    const double k = u(1.2, 3.0);
    switch (side) {
      case 0: p.x = p.z * k; break;   // x < z
      case 1: p.x = -p.z * k; break;  // x > -z
      case 2: p.y = p.z * k; break;
      case 3: p.y = -p.z * k; break;
      case 4: p.z = -u(1.1, 2.0); break;
      default: p.z = u(kZMin + 0.01, 0.5); break;
    }
    return p;
  }
  std::array<Point, 2> make(Kind k, int i) {
    if (k == mix) k = static_cast<Kind>(i % 4);
    const int side = static_cast<int>(rng_() % 6);
    switch (k) {
      case inside: return {in_volume(), in_volume()};
      case outside: return {beyond(side), beyond(side)};
      case crossing: return {in_volume(), beyond(side)};
      default: return {beyond(side), beyond(side ^ 1)};  // the opposite plane
    }
  }

 private:
  double u(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  std::mt19937 rng_;
};

template <class T>
Vec4<T> to_t(const Point& p, FloatFlags& f) {
  using N = NumberFormat<T>;
  return {N::from_double(p.x, f), N::from_double(p.y, f), N::from_double(p.z, f), N::one()};
}

template <class T, Kind kind>
void BM_clip_line(benchmark::State& state) {
  FloatFlags flags;
  const cl::ClipVolume<T> vol = cl::perspective_volume(NumberFormat<T>::from_double(kZMin, flags));
  Segments gen(0xC11A + static_cast<unsigned>(kind));
  std::vector<std::array<Vec4<T>, 2>> segs;
  for (int i = 0; i < kCount; ++i) {
    const auto s = gen.make(kind, i);
    segs.push_back({to_t<T>(s[0], flags), to_t<T>(s[1], flags)});
  }
  std::array<double, 6> outcome{};  // by ClipStatus
  for (const auto& s : segs) ++outcome[static_cast<int>(cl::clip_line(s[0], s[1], vol, flags).status)];

  for (auto _ : state) {
    for (const auto& s : segs) benchmark::DoNotOptimize(cl::clip_line(s[0], s[1], vol, flags));
  }
  benchmark::DoNotOptimize(flags);
  state.SetItemsProcessed(state.iterations() * kCount);
  const double accepted = outcome[static_cast<int>(cl::ClipStatus::accepted)] / kCount;
  const double clipped = outcome[static_cast<int>(cl::ClipStatus::clipped)] / kCount;
  state.counters["accepted"] = accepted;
  state.counters["clipped"] = clipped;
  state.counters["rejected"] = 1.0 - accepted - clipped;
}

#define GFX_KINDS(T, fmt)                                                     \
  BENCHMARK_TEMPLATE(BM_clip_line, T, inside)->Name("BM_clip_line/" fmt "/inside");     \
  BENCHMARK_TEMPLATE(BM_clip_line, T, outside)->Name("BM_clip_line/" fmt "/outside");   \
  BENCHMARK_TEMPLATE(BM_clip_line, T, crossing)->Name("BM_clip_line/" fmt "/crossing"); \
  BENCHMARK_TEMPLATE(BM_clip_line, T, spanning)->Name("BM_clip_line/" fmt "/spanning"); \
  BENCHMARK_TEMPLATE(BM_clip_line, T, mix)->Name("BM_clip_line/" fmt "/mix");

GFX_FOR_EACH_FORMAT(GFX_KINDS)

}  // namespace
