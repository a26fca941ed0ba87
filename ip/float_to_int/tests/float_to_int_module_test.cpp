// SPDX-License-Identifier: Apache-2.0
// Test bench of block 6, float to integer, as a SystemC stage
// (FloatToIntModule), in float18 and double, at fidelity lt and at: it pairs
// the clipper's endpoints back into lines, each line bit for bit what
// to_screen_line gives, saturations counted by cause (and the closed right
// and bottom edges not counted), the stage's own resolution used, markers
// around the lines, and the timing: a line is ready the latency after its
// second endpoint started; a slow rasterizer stalls the stage at `at`.
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gfx/float_to_int/float_to_int_module.h"
#include "gfx/numeric/float18.h"
#include "gfx/pipeline/testing/expect.h"
#include "gfx/pipeline/testing/stage_bench.h"

namespace gfx::float_to_int {
namespace {

using numeric::Float18;
using pipeline::ScreenLine;
using pipeline::TimingLevel;
using pipeline::Vertex;
using pipeline::testing::ns;
using pipeline::testing::stage_params;

const sc_core::sc_time kP = ns(10);
constexpr unsigned kLatency = 4;

template <class T>
Vertex<T> at_screen(float x, float y, std::uint32_t color) {
  numeric::FloatFlags f;
  return {matrix_transform::vertex_from_float<T>(x, y, 0.0f, 1.0f, f), color};
}

// Endpoint pairs (one line each) in screen coordinates for 320 x 240.
template <class T>
std::vector<Vertex<T>> endpoints() {
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  return {
      at_screen<T>(10.5f, 20.25f, 1), at_screen<T>(300.99f, 239.5f, 1),  // inside
      at_screen<T>(-3.0f, 5.0f, 2), at_screen<T>(400.0f, 7.0f, 2),      // x_low, x_high
      at_screen<T>(320.0f, 240.0f, 3), at_screen<T>(-0.0f, -0.5f, 3),   // closed edges; -0; y_low
      at_screen<T>(nan, inf, 4), at_screen<T>(5.0f, -inf, 4),           // non_finite x 3
  };
}
constexpr std::size_t kLines = 4;
const FloatToIntParams kScreen{Resolution{320, 240, 9, 8}};

template <class T>
using F2iRig = pipeline::testing::Rig<FloatToIntModule<T>, Vertex<T>, ScreenLine>;
template <class T>
using Bench = pipeline::testing::StageBench<Vertex<T>, ScreenLine>;

template <class T>
struct Rigs {
  static constexpr int kOpen = Bench<T>::kUnbounded;
  F2iRig<T> lt_serial, lt_pipelined, at_serial, at_small_screen, at_backpressure;

  explicit Rigs(const std::string& n)
      : lt_serial(n + "_lt_serial", TimingLevel::lt, stage_params("float_to_int", kP, kLatency, kLatency, 3), 4,
                  kOpen, kScreen),
        lt_pipelined(n + "_lt_pipelined", TimingLevel::lt, stage_params("float_to_int", kP, kLatency, 1), 4, kOpen,
                     kScreen),
        at_serial(n + "_at_serial", TimingLevel::at, stage_params("float_to_int", kP, kLatency, kLatency), 16, kOpen,
                  kScreen),
        at_small_screen(n + "_at_small", TimingLevel::at, stage_params("float_to_int", kP, 1, 1), 16, kOpen,
                        FloatToIntParams{Resolution{64, 48, 6, 6}}),
        at_backpressure(n + "_at_backpressure", TimingLevel::at, stage_params("float_to_int", kP, 1, 1), 16, 1,
                        kScreen) {
    const auto f = pipeline::testing::frame(endpoints<T>());
    for (F2iRig<T>* r : {&lt_serial, &lt_pipelined, &at_serial, &at_small_screen, &at_backpressure})
      r->bench.script = pipeline::testing::transfers(f, r->stage.timing().batch_tokens());
    at_backpressure.bench.sink_time_per_token = ns(50);
  }
  std::vector<F2iRig<T>*> full_screen() { return {&lt_serial, &lt_pipelined, &at_serial, &at_backpressure}; }
};

template <class T>
Rigs<T>& rigs() {
  return pipeline::testing::format_rigs<Rigs, T>();
}

bool same(const ScreenLine& a, const ScreenLine& b) {
  return a.x0 == b.x0 && a.y0 == b.y0 && a.x1 == b.x1 && a.y1 == b.y1 && a.color == b.color;
}

template <class T>
class FloatToIntModuleTest : public ::testing::Test {};
using Formats = ::testing::Types<Float18, double>;
TYPED_TEST_SUITE(FloatToIntModuleTest, Formats);

TYPED_TEST(FloatToIntModuleTest, PairsEndpointsIntoLinesAsTheKernelDoes) {
  using T = TypeParam;
  const auto v = endpoints<T>();
  for (const F2iRig<T>* r : rigs<T>().full_screen()) {
    SaturationCounts sat;
    numeric::FloatFlags flags;
    const auto items = r->bench.items();
    ASSERT_EQ(items.size(), kLines) << r->stage.name();
    for (std::size_t j = 0; j < kLines; ++j) {
      const pipeline::Line<T> l{v[2 * j].v, v[2 * j + 1].v, v[2 * j].color};
      const ScreenLine e = pipeline::to_screen_line(kScreen.resolution, l, sat, flags);
      EXPECT_TRUE(same(items[j]->token.item, e)) << r->stage.name() << " line " << j;
    }
    EXPECT_EQ(r->stage.stats().flags, flags) << r->stage.name();
    EXPECT_EQ(r->stage.counters().items_in, 2 * kLines);
    EXPECT_EQ(r->stage.counters().items_out, kLines);
    pipeline::testing::expect_one_frame(r->bench.tokens(), kLines);
  }
}

TYPED_TEST(FloatToIntModuleTest, PixelsAreTheFloorSaturatedAndSaturationsCountedByCause) {
  using T = TypeParam;
  const auto items = rigs<T>().lt_serial.bench.items();
  ASSERT_EQ(items.size(), kLines);
  auto line = [&](std::size_t j) { return items[j]->token.item; };
  EXPECT_EQ(line(0).x0, 10);
  EXPECT_EQ(line(0).y0, 20);
  EXPECT_EQ(line(0).y1, 239);
  EXPECT_EQ(line(1).x0, 0);
  EXPECT_EQ(line(1).x1, 319);
  EXPECT_EQ(line(2).x0, 319);  // x = 320, the closed right edge
  EXPECT_EQ(line(2).y0, 239);  // y = 240, the closed bottom edge
  EXPECT_EQ(line(2).x1, 0);    // -0
  EXPECT_EQ(line(2).y1, 0);    // -0.5
  EXPECT_EQ(line(3).x0, 0);    // NaN
  EXPECT_EQ(line(3).y0, 239);  // +inf
  EXPECT_EQ(line(3).y1, 0);    // -inf
  EXPECT_EQ(line(3).color, 4u);
  for (const F2iRig<T>* r : rigs<T>().full_screen()) {
    const SaturationCounts& s = r->stage.stats().saturation;
    EXPECT_EQ(s.x_low, 1u) << r->stage.name();
    EXPECT_EQ(s.x_high, 1u) << r->stage.name();
    EXPECT_EQ(s.y_low, 1u) << r->stage.name();
    EXPECT_EQ(s.y_high, 0u) << r->stage.name();
    EXPECT_EQ(s.non_finite, 3u) << r->stage.name();
    EXPECT_EQ(r->stage.stats().flags.invalid, 3u) << r->stage.name();  // the floor of NaN and +-inf
  }
}

TYPED_TEST(FloatToIntModuleTest, UsesItsOwnResolution) {
  using T = TypeParam;
  const auto& r = rigs<T>().at_small_screen;
  const auto items = r.bench.items();
  ASSERT_EQ(items.size(), kLines);
  EXPECT_EQ(items[0]->token.item.x0, 10);
  EXPECT_EQ(items[0]->token.item.x1, 63);  // 300.99 on a 64-wide screen
  EXPECT_EQ(items[0]->token.item.y1, 47);
  EXPECT_EQ(items[2]->token.item.x0, 63);  // 320 > 64: counted now
  EXPECT_EQ(r.stage.stats().saturation.x_high, 3u);  // 300.99, 400, 320
  EXPECT_EQ(r.stage.stats().saturation.y_high, 2u);  // 239.5, 240
}

// Line j is ready L cycles after its second endpoint (2j + 1) started.
TYPED_TEST(FloatToIntModuleTest, LinesAreReadyTheLatencyAfterTheirSecondEndpoint) {
  using T = TypeParam;
  for (const F2iRig<T>* r : {&rigs<T>().lt_serial, &rigs<T>().at_serial}) {
    std::vector<sc_core::sc_time> expected;
    for (std::size_t j = 0; j < kLines; ++j) expected.push_back(kP * double((2 * j + 1) * kLatency + kLatency));
    EXPECT_EQ(pipeline::testing::item_stamps(r->bench.tokens()), expected) << r->stage.name();
    EXPECT_EQ(expected.back(), kP * double(2 * kLines * kLatency));  // N endpoints * L * P
    EXPECT_EQ(r->stage.counters().busy_cycles, 2 * kLines * kLatency);
  }
  const auto& p = rigs<T>().lt_pipelined;
  const auto stamps = pipeline::testing::item_stamps(p.bench.tokens());
  ASSERT_EQ(stamps.size(), kLines);
  for (std::size_t j = 0; j < kLines; ++j) EXPECT_EQ(stamps[j], kP * double(2 * j + 1 + kLatency));
  EXPECT_EQ(stamps.back(), kP * double(2 * kLines - 1) + kP * double(kLatency));
}

TYPED_TEST(FloatToIntModuleTest, ASlowRasterizerStallsTheStageAndNothingIsLost) {
  using T = TypeParam;
  const auto& r = rigs<T>().at_backpressure;
  EXPECT_GT(r.stage.counters().stall_out_cycles, 0u);
  EXPECT_EQ(r.bench.items().size(), kLines);
  EXPECT_EQ(r.bench.received.back().when, ns(50.0 * double(kLines + 1)));  // frame_end after four lines
}

}  // namespace
}  // namespace gfx::float_to_int
