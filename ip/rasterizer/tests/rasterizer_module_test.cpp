// SPDX-License-Identifier: Apache-2.0
// Test bench of block 7, the rasterizer, as a SystemC stage
// (RasterizerModule) writing a ZBT (gfx::zbt::Zbt), at fidelity lt and at,
// on a 16 x 8 screen: pixels land in the right words and halves (read back
// through zbt.storage()), a frame start clears the frame to the background
// word (busy for the ZBT's clear time), a frame end calls on_frame_done at
// the simulated time the last pixel landed, and a line costs latency +
// pixels * cycles_per_pixel when the ZBT keeps up, longer when it is slower
// or busy with another port.
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gfx/pipeline/testing/stage_bench.h"
#include "gfx/rasterizer/draw_line.h"
#include "gfx/rasterizer/rasterizer_module.h"
#include "gfx/zbt/zbt.h"

namespace gfx::rasterizer {
namespace {

using pipeline::ScreenLine;
using pipeline::Token;
using pipeline::TokenKind;
using pipeline::TimingLevel;
using pipeline::testing::ns;
using pipeline::testing::stage_params;
using sc_core::sc_time;

constexpr int kW = 16, kH = 8;
constexpr std::uint32_t kWords = kW * kH / 2;  // 64
const sc_time kP = ns(10);
constexpr unsigned kSetup = 10;  // thesis: 10 cycles of set-up

constexpr std::uint32_t kBg = 0x01041u;  // a dark grey, RGB 6:6:6
const std::uint64_t kBgWord = zbt::pack_pixels(kBg, kBg);
constexpr std::uint32_t kC1 = 0x3F000u, kC2 = 0x00FC0u, kC3 = 0x0003Fu, kC4 = 0x3FFFFu;

// Horizontal (5 pixels), vertical (4), diagonal drawn from its far end (6),
// one pixel.
const std::vector<ScreenLine> kLines = {
    {1, 2, 5, 2, kC1}, {0, 0, 0, 3, kC2}, {15, 7, 10, 2, kC3}, {7, 7, 7, 7, kC4}};
const std::vector<std::size_t> kPixels = {5, 4, 6, 1};

using Bench = pipeline::testing::StageBench<ScreenLine, int>;
using RasterRig = pipeline::testing::Rig<RasterizerModule, ScreenLine, int>;

// A ZBT, a rasterizer writing it, and the times on_frame_done was called.
struct Station {
  zbt::Zbt zbt;
  RasterRig rig;
  std::vector<sc_time> frames_done;

  Station(const std::string& name, TimingLevel level, sc_time zbt_period, unsigned cycles_per_pixel,
          const std::vector<Token<ScreenLine>>& script)
      : zbt((name + "_zbt").c_str(), zbt_config(zbt_period)),
        rig(name, level, stage_params("rasterizer", kP, kSetup, kSetup), 16, Bench::kNoOutput, zbt,
            RasterizerModule::Params{kW, kH, cycles_per_pixel}) {
    rig.stage.on_frame_done = [this] { frames_done.push_back(sc_core::sc_time_stamp()); };
    rig.bench.script = pipeline::testing::transfers(script, rig.stage.timing().batch_tokens());
  }
  static zbt::ZbtConfig zbt_config(sc_time period) {
    zbt::ZbtConfig c;
    c.words = 1024;
    c.page_words = 256;
    c.clock_period = period;
    return c;
  }
  RasterizerModule& stage() { return rig.stage; }
  std::uint64_t word(std::uint32_t a) const { return zbt.storage().read_word(a); }
};

std::vector<Token<ScreenLine>> frame_of(const std::vector<ScreenLine>& lines) {
  return pipeline::testing::frame(lines, sc_core::SC_ZERO_TIME, kBgWord);
}
std::vector<Token<ScreenLine>> lines_then_end(const std::vector<ScreenLine>& lines) {
  auto f = frame_of(lines);
  f.erase(f.begin());  // no frame_start: no clear
  return f;
}

struct World {
  // ZBT at 5 ns, faster than a pixel a 10 ns cycle: the ZBT never limits.
  Station draw_lt{"draw_lt", TimingLevel::lt, ns(5), 1, frame_of(kLines)};
  Station draw_at{"draw_at", TimingLevel::at, ns(5), 1, frame_of(kLines)};
  // An empty frame drawn into the second frame buffer (base word 64).
  Station clear_at{"clear_at", TimingLevel::at, ns(5), 1, frame_of({})};
  // Two cycles a pixel, ZBT as fast as the stage.
  Station cpp2_lt{"cpp2_lt", TimingLevel::lt, ns(10), 2, lines_then_end({kLines[0]})};
  // ZBT at 20 ns: slower than the stage's pixel rate.
  Station slow_zbt_lt{"slow_zbt_lt", TimingLevel::lt, ns(20), 1, lines_then_end({kLines[0]})};
  // The DVI holds the ZBT's first 100 cycles (to 500 ns).
  Station busy_zbt_at{"busy_zbt_at", TimingLevel::at, ns(5), 1, lines_then_end({kLines[0]})};

  World() {
    clear_at.stage().set_frame_base(kWords);
    for (std::uint32_t a = 0; a < kWords; ++a) clear_at.zbt.storage().write_word(a, 0x123456789ull + a);
    busy_zbt_at.zbt.reserve(zbt::Port::dvi, zbt::Access::read, 100, sc_core::SC_ZERO_TIME);
  }
};

World& world() { return pipeline::testing::elaborate_and_run<World>(); }

// The 16 x 8 frame the lines should leave: background, then each line's
// pixels (draw_line, the core) in order.
std::vector<std::uint32_t> expected_frame(const std::vector<ScreenLine>& lines) {
  std::vector<std::uint32_t> px(kW * kH, kBg);
  for (const auto& l : lines) draw_line(l.x0, l.y0, l.x1, l.y1, [&](int x, int y) { px[y * kW + x] = l.color; });
  return px;
}

TEST(RasterizerModule, PixelsLandInTheirWordsAndHalves) {
  const auto px = expected_frame(kLines);
  for (Station* s : {&world().draw_lt, &world().draw_at}) {
    for (std::uint32_t w = 0; w < kWords; ++w)
      EXPECT_EQ(s->word(w), zbt::pack_pixels(px[2 * w], px[2 * w + 1])) << s->stage().name() << " word " << w;
    // By hand: pixel (0, 0) is word 0's even (high) half, (1, 0) its odd;
    // (0, 2) and (1, 2) are pixels 32 and 33, word 16; (2, 2) is word 17's
    // high half and (3, 2) its low; (7, 7) is pixel 119, word 59's low half.
    EXPECT_EQ(s->word(0), zbt::pack_pixels(kC2, kBg));
    EXPECT_EQ(s->word(16), zbt::pack_pixels(kC2, kC1));
    EXPECT_EQ(s->word(17), zbt::pack_pixels(kC1, kC1));
    EXPECT_EQ(s->word(59), zbt::pack_pixels(kBg, kC4));
    EXPECT_EQ(s->word(kWords), 0u);  // nothing beyond the frame
    EXPECT_EQ(s->stage().stats().pixels_written, 16u);
    EXPECT_EQ(s->stage().stats().lines_drawn, 4u);
    EXPECT_EQ(s->stage().counters().items_in, 4u);
    EXPECT_EQ(s->stage().counters().items_out, 16u);  // a pixel is the rasterizer's output item
    EXPECT_EQ(s->zbt.stats().ports[std::size_t(zbt::Port::rasterizer)].writes, 16u);
  }
}

TEST(RasterizerModule, FrameStartClearsTheFrameForTheZbtsClearTime) {
  Station& s = world().clear_at;
  EXPECT_EQ(s.stage().words_per_frame(), kWords);  // from its Params: 16 x 8, two pixels a word
  EXPECT_EQ(s.stage().frame_base_word(), kWords);
  for (std::uint32_t a = 0; a < kWords; ++a) EXPECT_EQ(s.word(a), 0x123456789ull + a) << "front buffer word " << a;
  for (std::uint32_t a = kWords; a < 2 * kWords; ++a) EXPECT_EQ(s.word(a), kBgWord) << "word " << a;
  EXPECT_EQ(s.word(2 * kWords), 0u);
  EXPECT_EQ(s.zbt.stats().ports[std::size_t(zbt::Port::clear)].writes, kWords);
  // 64 words, one a 5 ns ZBT cycle: 320 ns = 32 of the stage's cycles.
  ASSERT_EQ(s.frames_done.size(), 1u);
  EXPECT_EQ(s.frames_done[0], ns(320));
  EXPECT_EQ(s.stage().counters().busy_cycles, 32u);
}

// Clear 320 ns, then each line set-up + one cycle a pixel (the 5 ns ZBT
// keeps up): (10 + 5) + (10 + 4) + (10 + 6) + (10 + 1) cycles.
TEST(RasterizerModule, FrameDoneComesWhenTheLastPixelHasLandedAtBothLevels) {
  sc_time expected = ns(320);
  for (std::size_t k = 0; k < kLines.size(); ++k) expected += kP * double(kSetup + kPixels[k]);
  EXPECT_EQ(expected, ns(880));
  for (Station* s : {&world().draw_lt, &world().draw_at}) {
    ASSERT_EQ(s->frames_done.size(), 1u) << s->stage().name();
    EXPECT_EQ(s->frames_done[0], expected) << s->stage().name();
    EXPECT_EQ(s->stage().counters().busy_cycles, 32u + 4 * kSetup + 16) << s->stage().name();
    EXPECT_EQ(s->stage().timing().local_time(), expected) << s->stage().name();
  }
}

TEST(RasterizerModule, ALineCostsLatencyPlusPixelsTimesCyclesPerPixel) {
  Station& s = world().cpp2_lt;
  ASSERT_EQ(s.frames_done.size(), 1u);
  EXPECT_EQ(s.frames_done[0], kP * double(kSetup + 5 * 2));
  EXPECT_EQ(s.stage().counters().busy_cycles, kSetup + 5u * 2u);
  EXPECT_EQ(s.word(8 + 0), 0u);                          // no frame_start: nothing cleared
  EXPECT_EQ(s.word(16), zbt::pack_pixels(0, kC1));       // (1, 2)
  EXPECT_EQ(s.word(18), zbt::pack_pixels(kC1, kC1));     // (4, 2), (5, 2)
}

// 5 pixels from set-up done at 100 ns: ZBT cycles 5..9 of 20 ns, the last
// ending at 200 ns, after the stage's own 150 ns.
TEST(RasterizerModule, ASlowerZbtSetsTheLinesEnd) {
  Station& s = world().slow_zbt_lt;
  ASSERT_EQ(s.frames_done.size(), 1u);
  EXPECT_EQ(s.frames_done[0], ns(200));
  EXPECT_EQ(s.stage().counters().busy_cycles, 20u);
}

// Set-up done at 100 ns asks for ZBT cycle 20; the DVI holds 0..99, so the
// five writes take cycles 100..104 and the last lands at 525 ns.
TEST(RasterizerModule, ABusyZbtDelaysThePixelsAndCountsTheConflict) {
  Station& s = world().busy_zbt_at;
  ASSERT_EQ(s.frames_done.size(), 1u);
  EXPECT_EQ(s.frames_done[0], ns(525));
  const zbt::ZbtStats stats = s.zbt.stats();  // by value: stats() returns a temporary
  const auto& port = stats.ports[std::size_t(zbt::Port::rasterizer)];
  EXPECT_EQ(port.writes, 5u);
  EXPECT_EQ(port.conflict_cycles, 80u);
  EXPECT_EQ(s.word(17), zbt::pack_pixels(kC1, kC1));
}

}  // namespace
}  // namespace gfx::rasterizer
