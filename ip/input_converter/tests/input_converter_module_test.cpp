// SPDX-License-Identifier: Apache-2.0
// Test bench of block 10, the float32 input converters, as a SystemC stage
// (InputConverterModule), in float18 and double, at fidelity lt and at:
// every vertex out bit for bit what convert_input gives, the same float
// flags, frame markers around the items, items in and out, and the finish
// times of back-to-back vertices (not pipelined: N * L * P; pipelined:
// (N - 1) * P + L * P); a slow next stage behind a one-deep FIFO stalls the
// converter and loses nothing.
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gfx/input_converter/input_converter_module.h"
#include "gfx/numeric/float18.h"
#include "gfx/pipeline/testing/bits.h"
#include "gfx/pipeline/testing/expect.h"
#include "gfx/pipeline/testing/stage_bench.h"

namespace gfx::input_converter {
namespace {

using numeric::Float18;
using pipeline::HostVertex;
using pipeline::TimingLevel;
using pipeline::Vertex;
using pipeline::testing::ns;
using pipeline::testing::stage_params;

const sc_core::sc_time kP = ns(10);

// Host vertices: exact values, values float18 must round, overflow (1e6),
// underflow (1e-7), infinity, NaN, and seeded random ones.
std::vector<HostVertex> host_vertices() {
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<HostVertex> v = {
      {0.5f, -0.25f, 1.0f, 1.0f, 0x3FFFFu}, {0.1f, 0.2f, 0.3f, 1.0f, 0x00FC0u},
      {1e6f, -1e6f, 1e-7f, 1.0f, 0x0003Fu}, {inf, -inf, nan, 1.0f, 0x21084u},
      {-0.0f, 65528.0f, 65535.0f, 2.0f, 0x12345u},
  };
  std::mt19937 rng(20240601u);
  std::uniform_real_distribution<float> d(-300.0f, 300.0f);
  for (int i = 0; i < 7; ++i) v.push_back({d(rng), d(rng), d(rng), 1.0f, static_cast<std::uint32_t>(rng() & 0x3FFFFu)});
  return v;
}

template <class T>
using ConverterRig = pipeline::testing::Rig<InputConverterModule<T>, HostVertex, Vertex<T>>;
template <class T>
using Bench = pipeline::testing::StageBench<HostVertex, Vertex<T>>;

template <class T>
struct Rigs {
  ConverterRig<T> lt_serial, lt_pipelined, at_serial, at_backpressure;

  explicit Rigs(const std::string& n)
      : lt_serial(n + "_lt_serial", TimingLevel::lt, stage_params("input", kP, 2, 2, 5), 4, Bench<T>::kUnbounded),
        lt_pipelined(n + "_lt_pipelined", TimingLevel::lt, stage_params("input", kP, 4, 1), 4,
                     Bench<T>::kUnbounded),
        at_serial(n + "_at_serial", TimingLevel::at, stage_params("input", kP, 2, 2), 16, Bench<T>::kUnbounded),
        at_backpressure(n + "_at_backpressure", TimingLevel::at, stage_params("input", kP, 1, 1), 16, 1) {
    const auto f = pipeline::testing::frame(host_vertices());
    lt_serial.bench.script = pipeline::testing::transfers(f, 6);
    lt_pipelined.bench.script = pipeline::testing::transfers(f, f.size());
    at_serial.bench.script = pipeline::testing::transfers(f, 1);
    at_backpressure.bench.script = pipeline::testing::transfers(f, 1);
    at_backpressure.bench.sink_time_per_token = ns(50);
  }
  std::vector<ConverterRig<T>*> all() { return {&lt_serial, &lt_pipelined, &at_serial, &at_backpressure}; }
};

template <class T>
Rigs<T>& rigs() {
  return pipeline::testing::format_rigs<Rigs, T>();
}

template <class T>
class InputConverterModuleTest : public ::testing::Test {};
using Formats = ::testing::Types<Float18, double>;
TYPED_TEST_SUITE(InputConverterModuleTest, Formats);

TYPED_TEST(InputConverterModuleTest, OutputsAreTheKernelBitForBitWithItsFlags) {
  using T = TypeParam;
  const auto in = host_vertices();
  numeric::FloatFlags expected_flags;
  std::vector<Vertex<T>> expected;
  for (const auto& h : in) expected.push_back(pipeline::convert_input<T>(h, expected_flags));
  if constexpr (std::is_same_v<T, Float18>) {
    EXPECT_GT(expected_flags.overflow, 0u);  // the stream does exercise the flags
    EXPECT_GT(expected_flags.underflow, 0u);
  }
  for (ConverterRig<T>* r : rigs<T>().all()) {
    const auto items = r->bench.items();
    ASSERT_EQ(items.size(), in.size()) << r->stage.name();
    for (std::size_t k = 0; k < in.size(); ++k) {
      EXPECT_TRUE(pipeline::testing::same_bits(items[k]->token.item.v, expected[k].v))
          << r->stage.name() << " vertex " << k;
      EXPECT_EQ(items[k]->token.item.color, in[k].color) << r->stage.name() << " vertex " << k;
    }
    EXPECT_EQ(r->stage.stats().flags, expected_flags) << r->stage.name();
    EXPECT_EQ(r->stage.counters().items_in, in.size()) << r->stage.name();
    EXPECT_EQ(r->stage.counters().items_out, in.size()) << r->stage.name();
    pipeline::testing::expect_one_frame(r->bench.tokens(), in.size());
  }
}

TYPED_TEST(InputConverterModuleTest, NotPipelinedVerticesFinishAtNTimesLatency) {
  using T = TypeParam;
  const std::size_t n = host_vertices().size();
  for (ConverterRig<T>* r : {&rigs<T>().lt_serial, &rigs<T>().at_serial}) {
    const auto stamps = pipeline::testing::item_stamps(r->bench.tokens());
    EXPECT_EQ(stamps, pipeline::testing::back_to_back(n, 2, 2, kP)) << r->stage.name();
    EXPECT_EQ(stamps.back(), kP * double(n * 2)) << r->stage.name();  // N * L * P
    EXPECT_EQ(r->bench.tokens().back().t, kP * double(n * 2)) << r->stage.name();
    EXPECT_EQ(r->stage.counters().busy_cycles, n * 2) << r->stage.name();
  }
  // lt moves whole transfers without waiting; at waits the busy time.
  EXPECT_EQ(rigs<T>().lt_serial.bench.received.back().when, ns(0));
  EXPECT_EQ(rigs<T>().at_serial.bench.received.back().when, kP * double(n * 2));
}

TYPED_TEST(InputConverterModuleTest, PipelinedVerticesFinishAtNMinusOnePeriodsPlusLatency) {
  using T = TypeParam;
  const std::size_t n = host_vertices().size();
  const auto& r = rigs<T>().lt_pipelined;
  const auto stamps = pipeline::testing::item_stamps(r.bench.tokens());
  EXPECT_EQ(stamps, pipeline::testing::back_to_back(n, 4, 1, kP));
  EXPECT_EQ(stamps.back(), kP * double(n - 1) + kP * 4.0);
  EXPECT_EQ(r.stage.counters().busy_cycles, n);
}

TYPED_TEST(InputConverterModuleTest, ASlowNextStageStallsTheConverterAndNothingIsLost) {
  using T = TypeParam;
  const std::size_t n = host_vertices().size();
  const auto& r = rigs<T>().at_backpressure;
  EXPECT_GT(r.stage.counters().stall_out_cycles, 0u);
  EXPECT_EQ(r.stage.counters().busy_cycles, n);
  // The sink takes one token each 50 ns, so vertex k (1-based) at k * 50 ns.
  const auto items = r.bench.items();
  ASSERT_EQ(items.size(), n);
  for (std::size_t k = 0; k < n; ++k) EXPECT_EQ(items[k]->when, ns(50.0 * double(k + 1)));
}

}  // namespace
}  // namespace gfx::input_converter
