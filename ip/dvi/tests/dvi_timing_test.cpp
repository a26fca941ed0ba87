// SPDX-License-Identifier: Apache-2.0
// DviTiming: the 640 x 480 at 60 Hz arithmetic, the QVGA doubling, the
// row fetch and word deadline times, and configuration checks.
#include "gfx/dvi/dvi_timing.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace gfx::dvi {
namespace {

TEST(DviTiming, Vga640x480At60Hz) {
  const DviTiming t;
  EXPECT_EQ(t.h_blank(), 160u);
  EXPECT_EQ(t.h_total(), 800u);
  EXPECT_EQ(t.v_blank(), 45u);
  EXPECT_EQ(t.v_total(), 525u);
  EXPECT_EQ(t.frame_ticks(), 420000u);
  EXPECT_DOUBLE_EQ(t.frame_period_s(), 800.0 * 525.0 / 25.175e6);
  EXPECT_DOUBLE_EQ(t.line_period_s(), 800.0 / 25.175e6);
  EXPECT_DOUBLE_EQ(t.pixel_period_s(), 1.0 / 25.175e6);
  EXPECT_NEAR(t.refresh_hz(), 59.9405, 1e-4);
  EXPECT_EQ(t.scale_x(), 2u);
  EXPECT_EQ(t.scale_y(), 2u);
  EXPECT_EQ(t.words_per_row(), 160u);
}

TEST(DviTiming, PicosecondsRoundToNearestExactly) {
  const DviTiming t;
  EXPECT_EQ(t.picoseconds(0), 0u);
  EXPECT_EQ(t.picoseconds(1), 39722u);           // 39721.946 ps
  EXPECT_EQ(t.picoseconds(800), 31777557u);      // 31777557.100 ps
  EXPECT_EQ(t.picoseconds(420000), 16683217478u);  // 16683217477.656 ps
  // Far out (10^4 frames) the integer arithmetic still rounds exactly.
  EXPECT_EQ(t.picoseconds(420000ull * 10000), 166832174776564u);  // ...776564.04
}

TEST(DviTiming, LineAndFrameEvents) {
  const DviTiming t;
  // A line starts with its blanking: front porch, sync, back porch, active.
  EXPECT_EQ(t.line_start(0, 0), 0u);
  EXPECT_EQ(t.hsync_start(0, 0), 16u);
  EXPECT_EQ(t.hsync_end(0, 0), 112u);
  EXPECT_EQ(t.active_start(0, 0), 160u);
  EXPECT_EQ(t.line_start(0, 1), 800u);
  EXPECT_EQ(t.active_start(2, 479), 2 * 420000u + 479 * 800u + 160u);
  EXPECT_TRUE(t.is_active_line(479));
  EXPECT_FALSE(t.is_active_line(480));
  EXPECT_EQ(t.vblank_start(0), 480u * 800u);
  EXPECT_EQ(t.vsync_start(1), 420000u + 490u * 800u);
  EXPECT_EQ(t.vsync_end(1), 420000u + 492u * 800u);
  EXPECT_EQ(t.frame_start(3), 3 * 420000u);
}

TEST(DviTiming, RowsAreFetchedInTheBlankingBeforeTheirFirstLine) {
  const DviTiming t;
  EXPECT_EQ(t.row_first_line(0), 0u);
  EXPECT_EQ(t.row_first_line(239), 478u);
  EXPECT_EQ(t.row_fetch_start(0, 0), 0u);
  EXPECT_EQ(t.row_fetch_start(0, 1), 1600u);
  EXPECT_EQ(t.row_fetch_start(1, 10), 420000u + 20 * 800u);
  // Word k (pixels 2k, 2k + 1) is due when pixel 2k (shown twice) starts.
  EXPECT_EQ(t.word_deadline(0, 0, 0), 160u);
  EXPECT_EQ(t.word_deadline(0, 0, 1), 164u);
  EXPECT_EQ(t.word_deadline(0, 1, 159), 1600u + 160u + 636u);
  EXPECT_EQ(t.pixel_deadline(0, 0, 319), 160u + 638u);
  // The slack of the first word is the horizontal blanking.
  EXPECT_EQ(t.word_deadline(0, 5, 0) - t.row_fetch_start(0, 5), t.h_blank());
}

TEST(DviTiming, ConfigurableTiming) {
  DviTimingConfig c;
  c.h_active = 320;  // no doubling in x
  c.v_active = 720;  // tripled in y
  c.h_front_porch = 0;
  c.pixel_clock_hz = 10'000'000;
  const DviTiming t(c);
  EXPECT_EQ(t.scale_x(), 1u);
  EXPECT_EQ(t.scale_y(), 3u);
  EXPECT_EQ(t.h_total(), 320u + 144u);
  EXPECT_EQ(t.row_fetch_start(0, 2), 6u * 464u);
  EXPECT_EQ(t.word_deadline(0, 0, 3), 144u + 6u);
  EXPECT_DOUBLE_EQ(t.frame_period_s(), 464.0 * (720 + 45) / 1e7);
  EXPECT_EQ(t.picoseconds(1), 100000u);
}

TEST(DviTiming, RejectsSizesThatDoNotScale) {
  DviTimingConfig c;
  c.h_active = 800;  // 800 / 320 is not whole
  EXPECT_THROW(DviTiming{c}, std::invalid_argument);
  c = {};
  c.source_width = 321;
  c.h_active = 642;
  EXPECT_THROW(DviTiming{c}, std::invalid_argument);
  c = {};
  c.pixel_clock_hz = 0;
  EXPECT_THROW(DviTiming{c}, std::invalid_argument);
  c = {};
  c.source_height = 0;
  EXPECT_THROW(DviTiming{c}, std::invalid_argument);
}

}  // namespace
}  // namespace gfx::dvi
