// SPDX-License-Identifier: Apache-2.0
// Test bench of block 3, the clipper, as a SystemC stage (ClipperModule), in
// float18 and double, at fidelity lt and at, against the parallel volume
// (-1 <= x, y <= 1, -1 <= z <= 0). A crafted vertex stream gives lines that
// are accepted, clipped, and rejected for each reason; the module's output
// (two endpoints per drawn line) is bit for bit what LineAssembler + clip
// give, and its counts are lines in = drawn + rejected. A line-list frame
// that ends on half a line counts vertices_unpaired and the next frame
// starts afresh; line strip mode pairs v0 v1, v1 v2, ... In 2D mode the
// lines are clipped against the screen of the module's Params. Timing: a
// vertex costs the ii, a line's endpoints are ready the latency after its
// second vertex started (thesis: 30 cycles, not pipelined).
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gfx/clipper/clipper_module.h"
#include "gfx/numeric/float18.h"
#include "gfx/pipeline/testing/bits.h"
#include "gfx/pipeline/testing/expect.h"
#include "gfx/pipeline/testing/stage_bench.h"

namespace gfx::clipper {
namespace {

using numeric::Float18;
using numeric::FloatFlags;
using numeric::NumberFormat;
using pipeline::Token;
using pipeline::TokenKind;
using pipeline::TimingLevel;
using pipeline::Vertex;
using pipeline::testing::ns;
using pipeline::testing::stage_params;

const sc_core::sc_time kP = ns(10);
constexpr unsigned kLatency = 30;

template <class T>
Vertex<T> vtx(float x, float y, float z, std::uint32_t color) {
  FloatFlags f;
  return {matrix_transform::vertex_from_float<T>(x, y, z, 1.0f, f), color};
}

// Frame 1 (line list): one line of each kind, named by what the clipper
// does with it; frame 2: one line and a dangling vertex; frame 3: one line.
template <class T>
std::vector<std::vector<Vertex<T>>> crafted_frames() {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  return {
      {
          vtx<T>(0, 0, -0.5f, 1), vtx<T>(0.5f, 0.5f, -0.5f, 2),       // accepted
          vtx<T>(0, 0, -0.5f, 3), vtx<T>(2, 0, -0.5f, 4),             // clipped at x = 1
          vtx<T>(2, 0, -0.5f, 5), vtx<T>(3, 0, -0.5f, 6),             // rejected_outside (both right)
          vtx<T>(nan, 0, -0.5f, 7), vtx<T>(0, 0, -0.5f, 8),           // rejected_non_finite
          vtx<T>(0.5f, 2, -0.5f, 9), vtx<T>(2, 0.5f, -0.5f, 10),      // rejected_clipped_away (beside the corner)
          vtx<T>(-3, 0.25f, -0.5f, 11), vtx<T>(3, 0.25f, -0.5f, 12),  // clipped at both ends
      },
      {vtx<T>(0, 0, -0.1f, 13), vtx<T>(0.1f, 0.1f, -0.1f, 14), vtx<T>(0.2f, 0.2f, -0.2f, 15)},
      {vtx<T>(0.3f, 0.3f, -0.3f, 16), vtx<T>(0.4f, 0.4f, -0.4f, 17)},
  };
}

// A strip of five vertices: four lines, the second clipped at y = 1.
template <class T>
std::vector<Vertex<T>> strip() {
  return {vtx<T>(0, 0, -0.5f, 1), vtx<T>(0.5f, 0.5f, -0.5f, 2), vtx<T>(0.5f, 1.5f, -0.5f, 3),
          vtx<T>(-0.5f, 0.5f, -0.5f, 4), vtx<T>(-0.5f, -0.5f, -0.25f, 5)};
}

// n accepted lines, 2n vertices, for the timing rigs.
template <class T>
std::vector<Vertex<T>> inside_lines(int n) {
  std::vector<Vertex<T>> v;
  for (int i = 0; i < n; ++i) {
    v.push_back(vtx<T>(-0.5f, 0.1f * float(i), -0.5f, std::uint32_t(2 * i)));
    v.push_back(vtx<T>(0.5f, -0.1f * float(i), -0.5f, std::uint32_t(2 * i + 1)));
  }
  return v;
}
constexpr int kLines = 5;

const ClipperParams kScreen{320, 240};
const ClipperParams kSmall{16, 8};

// Lines in screen coordinates for the 2D clipper: inside 16 x 8, across
// its right edge, beyond it (all three inside 320 x 240).
template <class T>
std::vector<Vertex<T>> screen_lines() {
  return {vtx<T>(1, 1, 0, 1), vtx<T>(10, 5, 0, 2), vtx<T>(8, 4, 0, 3), vtx<T>(30, 4, 0, 4),
          vtx<T>(20, 1, 0, 5), vtx<T>(30, 2, 0, 6)};
}
// The parallel volume, as a frame start gives it (CLIP_ZMIN unused).
ClipperMode parallel(bool line_strip) {
  ClipperMode m;
  m.line_strip = line_strip;
  m.volume = Volume::parallel;
  return m;
}

template <class T>
std::vector<Token<Vertex<T>>> frames_script(const std::vector<std::vector<Vertex<T>>>& frames) {
  std::vector<Token<Vertex<T>>> s;
  for (const auto& f : frames)
    for (const auto& t : pipeline::testing::frame(f)) s.push_back(t);
  return s;
}

// What the module should do, by the kernels applied directly.
template <class T>
struct Expected {
  std::vector<Vertex<T>> endpoints;
  ClipperCounters lines;
  FloatFlags flags;
};
template <class T>
Expected<T> apply_kernels(const std::vector<std::vector<Vertex<T>>>& frames, bool strip_mode) {
  Expected<T> e;
  for (const auto& f : frames) {
    pipeline::LineAssembler<T> a(strip_mode);
    for (const auto& v : f) {
      const auto l = a.push(v);
      if (!l) continue;
      ++e.lines.lines_in;
      const auto c = pipeline::clip(parallel_volume<T>(), *l, e.flags);
      if (c.line) {
        ++e.lines.lines_drawn;
        e.lines.lines_clipped += c.clipped ? 1 : 0;
        e.endpoints.push_back({c.line->p0, c.line->color});
        e.endpoints.push_back({c.line->p1, c.line->color});
      } else {
        ++e.lines.rejected_by_reason[std::string(c.reject_reason)];
      }
    }
    if (a.pending()) ++e.lines.vertices_unpaired;
  }
  return e;
}

template <class T>
using ClipperRig = pipeline::testing::Rig<ClipperModule<T>, Vertex<T>, Vertex<T>>;
template <class T>
using Bench = pipeline::testing::StageBench<Vertex<T>, Vertex<T>>;

template <class T>
struct Rigs {
  static constexpr int kOpen = Bench<T>::kUnbounded;
  ClipperRig<T> list_lt, list_at, strip_lt, lt_serial, lt_pipelined, at_serial, at_backpressure;
  // 2D mode: the same lines against a 16 x 8 screen and a 320 x 240 one.
  ClipperRig<T> small_2d, full_2d;

  explicit Rigs(const std::string& n)
      : list_lt(n + "_list_lt", TimingLevel::lt, stage_params("clipper", kP, kLatency, kLatency, 5), 4, kOpen, kScreen),
        list_at(n + "_list_at", TimingLevel::at, stage_params("clipper", kP, kLatency, kLatency), 16, kOpen, kScreen),
        strip_lt(n + "_strip_lt", TimingLevel::lt, stage_params("clipper", kP, kLatency, kLatency), 4, kOpen, kScreen),
        lt_serial(n + "_lt_serial", TimingLevel::lt, stage_params("clipper", kP, kLatency, kLatency), 4, kOpen,
                  kScreen),
        lt_pipelined(n + "_lt_pipelined", TimingLevel::lt, stage_params("clipper", kP, kLatency, 1), 4, kOpen,
                     kScreen),
        at_serial(n + "_at_serial", TimingLevel::at, stage_params("clipper", kP, kLatency, kLatency), 16, kOpen,
                  kScreen),
        at_backpressure(n + "_at_backpressure", TimingLevel::at, stage_params("clipper", kP, 1, 1), 16, 1, kScreen),
        small_2d(n + "_small_2d", TimingLevel::lt, stage_params("clipper", kP, 1, 1), 4, kOpen, kSmall),
        full_2d(n + "_full_2d", TimingLevel::lt, stage_params("clipper", kP, 1, 1), 4, kOpen, kScreen) {
    for (ClipperRig<T>* r : all()) r->stage.set_frame_mode(parallel(r == &strip_lt));
    ClipperMode m2d;
    m2d.mode_2d = true;
    for (ClipperRig<T>* r : {&small_2d, &full_2d}) {
      r->stage.set_frame_mode(m2d);
      r->bench.script = pipeline::testing::transfers(pipeline::testing::frame(screen_lines<T>()), 64);
    }
    const auto crafted = frames_script(crafted_frames<T>());
    list_lt.bench.script = pipeline::testing::transfers(crafted, 7);
    list_at.bench.script = pipeline::testing::transfers(crafted, 1);
    strip_lt.bench.script = pipeline::testing::transfers(pipeline::testing::frame(strip<T>()), 64);
    const auto lines = pipeline::testing::frame(inside_lines<T>(kLines));
    lt_serial.bench.script = pipeline::testing::transfers(lines, lines.size());
    lt_pipelined.bench.script = pipeline::testing::transfers(lines, lines.size());
    at_serial.bench.script = pipeline::testing::transfers(lines, 1);
    at_backpressure.bench.script = pipeline::testing::transfers(lines, 1);
    at_backpressure.bench.sink_time_per_token = ns(50);
  }
  std::vector<ClipperRig<T>*> all() {
    return {&list_lt, &list_at, &strip_lt, &lt_serial, &lt_pipelined, &at_serial, &at_backpressure};
  }
};

template <class T>
Rigs<T>& rigs() {
  return pipeline::testing::format_rigs<Rigs, T>();
}

template <class T>
void expect_endpoints(const ClipperRig<T>& r, const std::vector<Vertex<T>>& expected) {
  const auto items = r.bench.items();
  ASSERT_EQ(items.size(), expected.size()) << r.stage.name();
  for (std::size_t k = 0; k < items.size(); ++k) {
    EXPECT_TRUE(pipeline::testing::same_bits(items[k]->token.item.v, expected[k].v))
        << r.stage.name() << " endpoint " << k;
    EXPECT_EQ(items[k]->token.item.color, expected[k].color) << r.stage.name() << " endpoint " << k;
  }
}

std::uint64_t rejected(const ClipperCounters& c) {
  std::uint64_t n = 0;
  for (const auto& [reason, count] : c.rejected_by_reason) n += count;
  return n;
}

template <class T>
class ClipperModuleTest : public ::testing::Test {};
using Formats = ::testing::Types<Float18, double>;
TYPED_TEST_SUITE(ClipperModuleTest, Formats);

TYPED_TEST(ClipperModuleTest, CraftedStreamIsClippedAsTheKernelDoesAndCountedByReason) {
  using T = TypeParam;
  const Expected<T> e = apply_kernels(crafted_frames<T>(), false);
  for (const ClipperRig<T>* r : {&rigs<T>().list_lt, &rigs<T>().list_at}) {
    expect_endpoints(*r, e.endpoints);
    const ClipperCounters& c = r->stage.stats().lines;
    EXPECT_EQ(c.lines_in, 8u) << r->stage.name();  // 6 + 1 + 1
    EXPECT_EQ(c.lines_drawn, 5u) << r->stage.name();  // 3 + 1 + 1
    EXPECT_EQ(c.lines_clipped, 2u) << r->stage.name();
    const std::map<std::string, std::uint64_t> reasons = {
        {"rejected_outside", 1}, {"rejected_non_finite", 1}, {"rejected_clipped_away", 1}};
    EXPECT_EQ(c.rejected_by_reason, reasons) << r->stage.name();
    EXPECT_EQ(c.lines_in, c.lines_drawn + rejected(c));
    EXPECT_EQ(c.rejected_by_reason, e.lines.rejected_by_reason);
    EXPECT_EQ(r->stage.stats().flags, e.flags) << r->stage.name();
    // Every vertex in counted; two endpoints out per drawn line.
    EXPECT_EQ(r->stage.counters().items_in, 17u);
    EXPECT_EQ(r->stage.counters().items_out, 10u);
  }
}

TYPED_TEST(ClipperModuleTest, AFrameEndingOnHalfALineCountsItAndTheNextFrameStartsAfresh) {
  using T = TypeParam;
  for (const ClipperRig<T>* r : {&rigs<T>().list_lt, &rigs<T>().list_at}) {
    EXPECT_EQ(r->stage.stats().lines.vertices_unpaired, 1u) << r->stage.name();
    // Three frames' markers in order, the last frame's line (vertices 16
    // and 17, not 15 and 16) after the second frame_end.
    const auto kinds = r->bench.kinds();
    using K = TokenKind;
    const std::vector<K> expected = {K::frame_start, K::item,      K::item, K::item,      K::item,
                                     K::item,        K::item,      K::frame_end, K::frame_start, K::item,
                                     K::item,        K::frame_end, K::frame_start, K::item,  K::item,
                                     K::frame_end};
    EXPECT_EQ(kinds, expected) << r->stage.name();
    const auto tokens = r->bench.tokens();
    ASSERT_EQ(tokens.size(), expected.size());
    EXPECT_EQ(tokens[13].item.color, 17u);  // the line takes its second vertex's colour
    for (std::size_t k = 1; k < tokens.size(); ++k) EXPECT_LE(tokens[k - 1].t, tokens[k].t) << "token " << k;
  }
}

TYPED_TEST(ClipperModuleTest, LineStripPairsEachVertexWithTheNext) {
  using T = TypeParam;
  const auto& r = rigs<T>().strip_lt;
  const Expected<T> e = apply_kernels<T>({strip<T>()}, true);
  expect_endpoints(r, e.endpoints);
  EXPECT_EQ(r.stage.stats().lines.lines_in, 4u);  // five vertices, four lines
  EXPECT_EQ(r.stage.stats().lines.lines_drawn, 4u);
  EXPECT_EQ(r.stage.stats().lines.lines_clipped, 2u);  // v1 v2 and v2 v3 cross y = 1
  EXPECT_EQ(r.stage.stats().lines.vertices_unpaired, 0u);
  EXPECT_EQ(r.stage.counters().items_out, 8u);
}

// Line j's endpoints are ready L cycles after its second vertex (2j + 1)
// started.
TYPED_TEST(ClipperModuleTest, NotPipelinedLinesAreReadyAfterTheirSecondVertex) {
  using T = TypeParam;
  for (const ClipperRig<T>* r : {&rigs<T>().lt_serial, &rigs<T>().at_serial}) {
    const auto stamps = pipeline::testing::item_stamps(r->bench.tokens());
    ASSERT_EQ(stamps.size(), 2u * kLines) << r->stage.name();
    for (int j = 0; j < kLines; ++j) {
      EXPECT_EQ(stamps[2 * j], kP * double((2 * j + 1) * kLatency + kLatency)) << r->stage.name();
      EXPECT_EQ(stamps[2 * j + 1], stamps[2 * j]);
    }
    EXPECT_EQ(stamps.back(), kP * double(2 * kLines * kLatency));  // N vertices * L * P
    EXPECT_EQ(r->stage.counters().busy_cycles, 2u * kLines * kLatency);
    pipeline::testing::expect_one_frame(r->bench.tokens(), 2 * kLines);
  }
  const auto items = rigs<T>().at_serial.bench.items();
  EXPECT_EQ(items.back()->when, kP * double(2 * kLines * kLatency));
}

TYPED_TEST(ClipperModuleTest, PipelinedLinesAreReadyAfterNMinusOnePeriodsPlusLatency) {
  using T = TypeParam;
  const auto& r = rigs<T>().lt_pipelined;
  const auto stamps = pipeline::testing::item_stamps(r.bench.tokens());
  ASSERT_EQ(stamps.size(), 2u * kLines);
  for (int j = 0; j < kLines; ++j) EXPECT_EQ(stamps[2 * j], kP * double(2 * j + 1 + kLatency));
  EXPECT_EQ(stamps.back(), kP * double(2 * kLines - 1) + kP * double(kLatency));
  EXPECT_EQ(r.bench.tokens().back().t, stamps.back());
}

TYPED_TEST(ClipperModuleTest, ASlowNextStageStallsTheClipperAndNothingIsLost) {
  using T = TypeParam;
  const auto& r = rigs<T>().at_backpressure;
  EXPECT_GT(r.stage.counters().stall_out_cycles, 0u);
  EXPECT_EQ(r.stage.stats().lines.lines_drawn, unsigned(kLines));
  expect_endpoints(r, apply_kernels<T>({inside_lines<T>(kLines)}, false).endpoints);
  const auto items = r.bench.items();
  for (std::size_t k = 0; k < items.size(); ++k) EXPECT_EQ(items[k]->when, ns(50.0 * double(k + 1)));
}

// In 2D mode the clipper clips x, y against the screen of its Params
// (0 .. width, 0 .. height), as clip_2d does with that window.
TYPED_TEST(ClipperModuleTest, TwoDModeClipsAgainstTheScreenOfItsParams) {
  using T = TypeParam;
  const auto v = screen_lines<T>();
  for (const ClipperParams& screen : {kSmall, kScreen}) {
    const ClipperRig<T>& r = screen.width == kSmall.width ? rigs<T>().small_2d : rigs<T>().full_2d;
    FloatFlags f;
    const ClipWindow<T> window{NumberFormat<T>::zero(), NumberFormat<T>::zero(),
                               NumberFormat<T>::from_double(screen.width, f),
                               NumberFormat<T>::from_double(screen.height, f)};
    std::vector<Vertex<T>> expected;
    for (std::size_t k = 0; k + 1 < v.size(); k += 2) {
      const auto c = pipeline::clip_2d(window, pipeline::Line<T>{v[k].v, v[k + 1].v, v[k + 1].color}, f);
      if (!c.line) continue;
      expected.push_back({c.line->p0, c.line->color});
      expected.push_back({c.line->p1, c.line->color});
    }
    expect_endpoints(r, expected);
    const ClipperCounters& c = r.stage.stats().lines;
    EXPECT_EQ(c.lines_in, 3u) << r.stage.name();
    EXPECT_EQ(c.lines_drawn, screen.width == kSmall.width ? 2u : 3u) << r.stage.name();
    EXPECT_EQ(c.lines_clipped, screen.width == kSmall.width ? 1u : 0u) << r.stage.name();
    EXPECT_EQ(c.lines_in, c.lines_drawn + rejected(c)) << r.stage.name();
  }
  // The line across x = 16 ends there on the small screen.
  const auto items = rigs<T>().small_2d.bench.items();
  ASSERT_EQ(items.size(), 4u);
  EXPECT_EQ(NumberFormat<T>::to_double(items[3]->token.item.v.x), 16.0);
}

}  // namespace
}  // namespace gfx::clipper
