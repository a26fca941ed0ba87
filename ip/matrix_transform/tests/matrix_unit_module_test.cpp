// SPDX-License-Identifier: Apache-2.0
// Test bench of a matrix transformation unit as a SystemC stage
// (MatrixUnitModule: world, view, projection, screen), in float18 and
// double, at fidelity lt and at: the matrix loaded row by row through the
// 32-to-18-bit converters, every vertex out bit for bit what
// transform_vertex gives (with and without the divide by w) with the same
// flags, markers around the items, and the timing: 26-cycle units not
// pipelined finish N vertices at N * 26 * P, pipelined at (N - 1) * P +
// 26 * P, the divide adds its 16 cycles of latency (not of initiation
// interval), and a slow next stage stalls the unit at `at`. At lt a batch
// prepared ahead in the batch kernel (look_ahead) gives token by token what
// the unit computes alone.
#include <array>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gfx/matrix_transform/matrix_unit_module.h"
#include "gfx/numeric/float18.h"
#include "gfx/pipeline/testing/bits.h"
#include "gfx/pipeline/testing/expect.h"
#include "gfx/pipeline/testing/stage_bench.h"

namespace gfx::matrix_transform {
namespace {

using numeric::Float18;
using numeric::FloatFlags;
using numeric::NumberFormat;
using pipeline::TimingLevel;
using pipeline::Vertex;
using pipeline::testing::ns;
using pipeline::testing::stage_params;

const sc_core::sc_time kP = ns(10);
constexpr unsigned kLatency = 26;  // multiplier 23 + FIFO 3
constexpr unsigned kDivide = 16;   // the divider's LATENCY generic
// Every unit's: the divide adds its latency only where normalisation is on.
const MatrixUnitParams kParams{kDivide};

// A rotation about z by about 30 degrees, a scale and a translation, and a
// perspective w row (w = -z), as float32 rows from the host.
using Rows = std::array<std::array<float, 4>, 4>;
const Rows kRows = {{{0.866f, -0.5f, 0.0f, 0.1f},
                     {0.5f, 0.866f, 0.0f, -0.2f},
                     {0.0f, 0.0f, 1.5f, -3.0f},
                     {0.0f, 0.0f, -1.0f, 0.0f}}};

template <class T>
std::vector<Vertex<T>> vertices() {
  FloatFlags f;
  std::vector<Vertex<T>> v;
  auto add = [&](float x, float y, float z, float w, std::uint32_t c) {
    v.push_back({vertex_from_float<T>(x, y, z, w, f), c});
  };
  add(0.0f, 0.0f, -2.0f, 1.0f, 1);
  add(1.0f, 1.0f, 0.0f, 1.0f, 2);  // z = 0: w = 0 after the matrix, the divide by zero
  add(-0.75f, 0.3f, -5.0f, 1.0f, 3);
  std::mt19937 rng(7u);
  std::uniform_real_distribution<float> d(-4.0f, 4.0f);
  for (std::uint32_t i = 0; i < 7; ++i) add(d(rng), d(rng), d(rng) - 5.0f, 1.0f, 10 + i);
  return v;
}

// The same and one more whose z * 1.5 overflows in float18.
template <class T>
std::vector<Vertex<T>> vertices_with_overflow() {
  std::vector<Vertex<T>> v = vertices<T>();
  FloatFlags f;
  v.push_back({vertex_from_float<T>(100.0f, 200.0f, -50000.0f, 1.0f, f), 99});
  return v;
}

template <class T>
using UnitRig = pipeline::testing::Rig<MatrixUnitModule<T>, Vertex<T>, Vertex<T>>;
template <class T>
using Bench = pipeline::testing::StageBench<Vertex<T>, Vertex<T>>;

template <class T>
struct Rigs {
  static constexpr int kOpen = Bench<T>::kUnbounded;
  UnitRig<T> lt_serial, lt_normalize, lt_pipelined, at_normalize, at_backpressure, identity;
  // Driven by the test cases through process(), not by a bench: one with a
  // batch prepared ahead (look_ahead), one that computes every token; one
  // pair without and one with the divide by w.
  MatrixUnitModule<T> ahead, plain, ahead_normalize, plain_normalize;
  // The same pair for results remembered across look-aheads.
  MatrixUnitModule<T> remember, remember_plain;
  FloatFlags conversion_flags;  // the 32-to-18-bit converters' flags of every load_row

  static MatrixUnitModule<T> unit(const std::string& name) {
    return MatrixUnitModule<T>(name.c_str(),
                               pipeline::make_stage_timing(TimingLevel::lt, stage_params("view", kP, kLatency, 1)),
                               kParams);
  }

  explicit Rigs(const std::string& n)
      : lt_serial(n + "_lt_serial", TimingLevel::lt, stage_params("world", kP, kLatency, kLatency, 4), 4, kOpen,
                  kParams),
        lt_normalize(n + "_lt_normalize", TimingLevel::lt, stage_params("projection", kP, kLatency, kLatency), 4,
                     kOpen, kParams),
        lt_pipelined(n + "_lt_pipelined", TimingLevel::lt, stage_params("view", kP, kLatency, 1), 4, kOpen,
                     kParams),
        at_normalize(n + "_at_normalize", TimingLevel::at, stage_params("projection", kP, kLatency, kLatency), 16,
                     kOpen, kParams),
        at_backpressure(n + "_at_backpressure", TimingLevel::at, stage_params("screen", kP, 1, 1), 16, 1, kParams),
        identity(n + "_identity", TimingLevel::lt, stage_params("world", kP, 1, 1), 4, kOpen, kParams),
        ahead(unit(n + "_ahead")),
        plain(unit(n + "_plain")),
        ahead_normalize(unit(n + "_ahead_normalize")),
        plain_normalize(unit(n + "_plain_normalize")),
        remember(unit(n + "_remember")),
        remember_plain(unit(n + "_remember_plain")) {
    for (MatrixUnitModule<T>* u : {&ahead, &plain, &ahead_normalize, &plain_normalize, &remember, &remember_plain})
      for (unsigned row = 0; row < 4; ++row) u->load_row(row, kRows[row], conversion_flags);
    ahead_normalize.set_mode({true, false});
    plain_normalize.set_mode({true, false});
    const auto f = pipeline::testing::frame(vertices<T>());
    for (UnitRig<T>* r : {&lt_serial, &lt_normalize, &lt_pipelined, &at_normalize, &at_backpressure}) {
      for (unsigned row = 0; row < 4; ++row) r->stage.load_row(row, kRows[row], conversion_flags);
      r->bench.script = pipeline::testing::transfers(f, r->stage.timing().batch_tokens());
    }
    lt_normalize.stage.set_mode({true, false});
    at_normalize.stage.set_mode({true, false});
    at_backpressure.bench.sink_time_per_token = ns(40);
    identity.bench.script = pipeline::testing::transfers(f, 3);  // the matrix as constructed
  }
  std::vector<UnitRig<T>*> loaded() { return {&lt_serial, &lt_normalize, &lt_pipelined, &at_normalize, &at_backpressure}; }
};

template <class T>
Rigs<T>& rigs() {
  return pipeline::testing::format_rigs<Rigs, T>();
}

template <class T>
class MatrixUnitModuleTest : public ::testing::Test {};
using Formats = ::testing::Types<Float18, double>;
TYPED_TEST_SUITE(MatrixUnitModuleTest, Formats);

TYPED_TEST(MatrixUnitModuleTest, LoadRowConvertsEachRowThroughTheInputConverters) {
  using T = TypeParam;
  FloatFlags f;
  const Mat4<T> expected = matrix_from_rows<T>(kRows, f);
  for (UnitRig<T>* r : rigs<T>().loaded())
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        EXPECT_EQ(pipeline::testing::bits_of(r->stage.matrix()[i][j]), pipeline::testing::bits_of(expected[i][j]))
            << r->stage.name() << " m[" << i << "][" << j << "]";
  // Eleven units loaded, four rows each: the flags of eleven conversions of kRows.
  EXPECT_EQ(rigs<T>().conversion_flags.total(), 11 * f.total());
}

TYPED_TEST(MatrixUnitModuleTest, LoadRowFlagsOverflowAndSelectsTheRowModuloFour) {
  using T = TypeParam;
  MatrixUnitModule<T>& unit = rigs<T>().identity.stage;  // not loaded before the run: identity
  const Mat4<T> before = unit.matrix();
  FloatFlags f;
  unit.load_row(6, {1e6f, 2.0f, 3.0f, 4.0f}, f);  // row 6 is row 2
  EXPECT_EQ(pipeline::testing::bits_of(unit.matrix()[2][1]),
            pipeline::testing::bits_of(NumberFormat<T>::from_double(2.0, f)));
  EXPECT_EQ(pipeline::testing::bits_of(unit.matrix()[1][1]), pipeline::testing::bits_of(before[1][1]));
  EXPECT_EQ(f.overflow, (std::is_same_v<T, Float18> ? 1u : 0u));  // 1e6 is beyond 65528
  // A soft reset loads the identity again and turns the divide off.
  unit.set_mode({true, false});
  unit.soft_reset();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      EXPECT_EQ(pipeline::testing::bits_of(unit.matrix()[i][j]), pipeline::testing::bits_of(before[i][j]));
  EXPECT_FALSE(unit.mode().normalize);
}

TYPED_TEST(MatrixUnitModuleTest, OutputsAreTheKernelBitForBitWithItsFlags) {
  using T = TypeParam;
  const auto in = vertices<T>();
  for (UnitRig<T>* r : rigs<T>().loaded()) {
    FloatFlags expected_flags;
    const auto items = r->bench.items();
    ASSERT_EQ(items.size(), in.size()) << r->stage.name();
    for (std::size_t k = 0; k < in.size(); ++k) {
      const Vertex<T> e =
          pipeline::transform_vertex(r->stage.matrix(), r->stage.mode().normalize, in[k], expected_flags);
      EXPECT_TRUE(pipeline::testing::same_bits(items[k]->token.item.v, e.v)) << r->stage.name() << " vertex " << k;
      EXPECT_EQ(items[k]->token.item.color, in[k].color);
    }
    EXPECT_EQ(r->stage.stats().flags, expected_flags) << r->stage.name();
    if (r->stage.mode().normalize) {
      EXPECT_GT(expected_flags.div_by_zero, 0u);  // the w = 0 vertex
    }
    EXPECT_EQ(r->stage.counters().items_in, in.size());
    EXPECT_EQ(r->stage.counters().items_out, in.size());
    pipeline::testing::expect_one_frame(r->bench.tokens(), in.size());
  }
}

TYPED_TEST(MatrixUnitModuleTest, IdentityAsConstructedPassesVerticesUnchanged) {
  using T = TypeParam;
  const auto in = vertices<T>();
  const auto items = rigs<T>().identity.bench.items();
  ASSERT_EQ(items.size(), in.size());
  for (std::size_t k = 0; k < in.size(); ++k)
    EXPECT_TRUE(pipeline::testing::same_bits(items[k]->token.item.v, in[k].v)) << "vertex " << k;
}

TYPED_TEST(MatrixUnitModuleTest, NotPipelinedVerticesFinishAtNTimesLatency) {
  using T = TypeParam;
  const std::size_t n = vertices<T>().size();
  const auto& r = rigs<T>().lt_serial;
  const auto stamps = pipeline::testing::item_stamps(r.bench.tokens());
  EXPECT_EQ(stamps, pipeline::testing::back_to_back(n, kLatency, kLatency, kP));
  EXPECT_EQ(stamps.back(), kP * double(n * kLatency));
  EXPECT_EQ(r.stage.counters().busy_cycles, n * kLatency);
  // In: [fs v0 v1 v2] [v3 .. v6] [v7 v8 v9 fe]. Out: a marker ends a
  // transfer, so does the end of an input transfer or 4 (lt_batch_tokens).
  EXPECT_EQ(r.bench.transfer_sizes, (std::vector<std::size_t>{1, 3, 4, 4}));
}

TYPED_TEST(MatrixUnitModuleTest, PipelinedVerticesFinishAtNMinusOnePeriodsPlusLatency) {
  using T = TypeParam;
  const std::size_t n = vertices<T>().size();
  const auto& r = rigs<T>().lt_pipelined;
  const auto stamps = pipeline::testing::item_stamps(r.bench.tokens());
  EXPECT_EQ(stamps, pipeline::testing::back_to_back(n, kLatency, 1, kP));
  EXPECT_EQ(stamps.back(), kP * double(n - 1) + kP * double(kLatency));
  EXPECT_EQ(r.bench.tokens().back().t, stamps.back());  // frame_end behind the last vertex
}

// The divide adds 16 cycles of latency; the unit still takes a vertex every
// 26 cycles. At `at` the result leaves when the unit is done with it (its
// ii) and carries the time it is ready.
TYPED_TEST(MatrixUnitModuleTest, NormalisationAddsTheDivideLatency) {
  using T = TypeParam;
  const std::size_t n = vertices<T>().size();
  for (const UnitRig<T>* r : {&rigs<T>().lt_normalize, &rigs<T>().at_normalize}) {
    const auto stamps = pipeline::testing::item_stamps(r->bench.tokens());
    EXPECT_EQ(stamps, pipeline::testing::back_to_back(n, kLatency + kDivide, kLatency, kP)) << r->stage.name();
    EXPECT_EQ(stamps.back(), kP * double(n * kLatency + kDivide)) << r->stage.name();
    EXPECT_EQ(r->stage.counters().busy_cycles, n * kLatency) << r->stage.name();
  }
  const auto items = rigs<T>().at_normalize.bench.items();
  for (std::size_t k = 0; k < items.size(); ++k) EXPECT_EQ(items[k]->when, kP * double((k + 1) * kLatency));
}

TYPED_TEST(MatrixUnitModuleTest, ASlowNextStageStallsTheUnitAndNothingIsLost) {
  using T = TypeParam;
  const std::size_t n = vertices<T>().size();
  const auto& r = rigs<T>().at_backpressure;
  EXPECT_GT(r.stage.counters().stall_out_cycles, 0u);
  const auto items = r.bench.items();
  ASSERT_EQ(items.size(), n);
  for (std::size_t k = 0; k < n; ++k) EXPECT_EQ(items[k]->when, ns(40.0 * double(k + 1)));
}

// lt: a batch prepared ahead in the batch kernel (look_ahead) gives, token by
// token, what the unit computes alone: the same bits, stamps and flags, with
// and without the divide; an item that is not the prepared one for its seq
// (a clipped endpoint) is computed.
TYPED_TEST(MatrixUnitModuleTest, LookedAheadResultsAreThePerTokenResults) {
  using T = TypeParam;
  Rigs<T>& r = rigs<T>();
  FloatFlags f;
  std::vector<Vertex<T>> in = vertices_with_overflow<T>();
  in.push_back({vertex_from_float<T>(-0.0f, 0.0f, 0.0f, 0.0f, f), 98});  // w = 0
  const std::size_t n = in.size();
  struct Pair {
    MatrixUnitModule<T>& ahead;  // takes the batch prepared in the batch kernel
    MatrixUnitModule<T>& plain;  // computes every token
  };
  for (const Pair& u : {Pair{r.ahead, r.plain}, Pair{r.ahead_normalize, r.plain_normalize}}) {
    const bool normalize = u.plain.mode().normalize;
    ASSERT_EQ(u.ahead.mode().normalize, normalize);
    std::vector<Vertex<T>> guess(n);
    ASSERT_TRUE(u.ahead.look_ahead(in.data(), n, guess.data()));
    auto token = [](const Vertex<T>& v, std::size_t seq) {
      pipeline::Token<Vertex<T>> t = pipeline::testing::item(v, ns(5));
      t.seq = static_cast<std::uint32_t>(seq);
      return t;
    };
    auto both = [&](const pipeline::Token<Vertex<T>>& t, const std::string& what) {
      pipeline::Batch<Vertex<T>> a, p;
      EXPECT_EQ(u.ahead.process(t, t.t, a), u.plain.process(t, t.t, p)) << what;
      EXPECT_EQ(a.size(), 1u) << what;
      EXPECT_EQ(p.size(), 1u) << what;
      if (a.size() != 1 || p.size() != 1) return p.empty() ? Vertex<T>{} : p[0].item;
      EXPECT_TRUE(pipeline::testing::same_bits(a[0].item.v, p[0].item.v)) << what;
      EXPECT_EQ(a[0].item.color, p[0].item.color) << what;
      EXPECT_EQ(a[0].t, p[0].t) << what;
      return p[0].item;
    };
    for (std::size_t k = 0; k < n; ++k) {
      const std::string what = "normalize " + std::to_string(normalize) + " vertex " + std::to_string(k);
      const Vertex<T> e = both(token(in[k], k), what);
      EXPECT_TRUE(pipeline::testing::same_bits(guess[k].v, e.v)) << what;
    }
    both(token(in[n - 1], 3), "an item not prepared for its seq");
    EXPECT_EQ(u.ahead.stats().flags, u.plain.stats().flags) << "normalize " << normalize;
    if (std::is_same_v<T, Float18>) {
      EXPECT_GT(u.plain.stats().flags.overflow, 0u);
    }
    if (normalize) {
      EXPECT_GT(u.plain.stats().flags.div_by_zero, 0u);
    }
    // A matrix row loaded, or a mode set, after the batch was prepared
    // forgets it (at prepares the items waiting in a unit's FIFO, and the
    // CPU may load a matrix while some wait): the new matrix's result comes
    // out, not the prepared one.
    for (int change = 0; change < 2; ++change) {
      u.ahead.look_ahead(in.data(), n, guess.data());
      if (change == 0) {
        u.ahead.load_row(0, {kRows[0][0], kRows[0][1], kRows[0][2], 7.0f}, f);
      } else {
        u.ahead.set_mode({!normalize, false});
      }
      pipeline::Batch<Vertex<T>> out, plain;
      u.ahead.process(token(in[0], 0), ns(5), out);
      if (change == 0) u.plain.load_row(0, {kRows[0][0], kRows[0][1], kRows[0][2], 7.0f}, f);
      u.plain.set_mode(u.ahead.mode());
      u.plain.process(token(in[0], 0), ns(5), plain);
      ASSERT_EQ(out.size(), 1u);
      ASSERT_EQ(plain.size(), 1u);
      EXPECT_FALSE(pipeline::testing::same_bits(out[0].item.v, guess[0].v)) << "change " << change;
      EXPECT_TRUE(pipeline::testing::same_bits(out[0].item.v, plain[0].item.v)) << "change " << change;
    }
    for (MatrixUnitModule<T>* m : {&u.ahead, &u.plain}) {  // as the other tests found them
      m->load_row(0, kRows[0], f);
      m->set_mode({normalize, false});
    }
  }
}

// A vertex looked ahead again is taken from what the unit remembers of it
// (a mesh sends each vertex in several of its edges): the same bits and
// stamps as computing it, and the same flags (one that raised a flag is
// worked out again each time); a matrix row loaded forgets what was
// remembered.
TYPED_TEST(MatrixUnitModuleTest, RememberedResultsAreThePerTokenResults) {
  using T = TypeParam;
  Rigs<T>& r = rigs<T>();
  FloatFlags f;
  std::vector<Vertex<T>> in = vertices_with_overflow<T>();
  in.push_back(in[2]);  // twice in one look-ahead
  const std::size_t n = in.size();
  r.remember.set_mode({true, false});
  r.remember_plain.set_mode({true, false});
  for (int round = 0; round < 3; ++round) {
    if (round == 2)
      for (MatrixUnitModule<T>* m : {&r.remember, &r.remember_plain})
        m->load_row(1, {kRows[1][0], kRows[1][1], 2.5f, kRows[1][3]}, f);
    std::vector<Vertex<T>> guess(n);
    // Round 1 as at asks: no guess for the stages after (out null).
    ASSERT_TRUE(r.remember.look_ahead(in.data(), n, round == 1 ? nullptr : guess.data()));
    for (std::size_t k = 0; k < n; ++k) {
      const std::string what = "round " + std::to_string(round) + " vertex " + std::to_string(k);
      pipeline::Token<Vertex<T>> t = pipeline::testing::item(in[k], ns(5));
      t.seq = static_cast<std::uint32_t>(k);
      pipeline::Batch<Vertex<T>> a, p;
      EXPECT_EQ(r.remember.process(t, t.t, a), r.remember_plain.process(t, t.t, p)) << what;
      ASSERT_EQ(a.size(), 1u) << what;
      ASSERT_EQ(p.size(), 1u) << what;
      EXPECT_TRUE(pipeline::testing::same_bits(a[0].item.v, p[0].item.v)) << what;
      if (round != 1) {
        EXPECT_TRUE(pipeline::testing::same_bits(guess[k].v, p[0].item.v)) << what;
      }
      EXPECT_EQ(a[0].t, p[0].t) << what;
    }
    EXPECT_EQ(r.remember.stats().flags, r.remember_plain.stats().flags) << "round " << round;
  }
  EXPECT_GT(r.remember_plain.stats().flags.div_by_zero, 0u);  // the w = 0 vertex, each round
  if (std::is_same_v<T, Float18>) {
    EXPECT_GT(r.remember_plain.stats().flags.overflow, 0u);
  }
}

}  // namespace
}  // namespace gfx::matrix_transform
