// SPDX-License-Identifier: Apache-2.0
// ScanOut and DviSink: rows into the captured frame, late words showing the
// line buffer's stale word, frames handed to the sink.
#include "gfx/dvi/scan_out.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "gfx/zbt/zbt_storage.h"
#include "gfx/zbt/zbt_word.h"

namespace gfx::dvi {
namespace {

using zbt::pack_pixels;

TEST(ScanOut, RowsBecomeTheCapturedFrame) {
  ScanOut s(4, 2);
  s.begin_frame(7, 100);
  const std::vector<std::uint64_t> row0 = {pack_pixels(1, 2), pack_pixels(3, 4)};
  const std::vector<std::uint64_t> row1 = {pack_pixels(5, 6), pack_pixels(7, 8)};
  const std::vector<std::uint8_t> on_time = {0, 0};
  EXPECT_EQ(s.load_row(0, row0.data(), on_time.data()), 0u);
  EXPECT_EQ(s.load_row(1, row1.data(), on_time.data()), 0u);
  const CapturedFrame f = s.finish_frame();
  EXPECT_EQ(f.index, 7u);
  EXPECT_EQ(f.base_word, 100u);
  EXPECT_EQ(f.width, 4u);
  EXPECT_EQ(f.height, 2u);
  EXPECT_EQ(f.pixels, (std::vector<std::uint32_t>{1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(f.at(1, 1), 6u);
  EXPECT_EQ(f.underruns, 0u);
}

TEST(ScanOut, ALateWordShowsTheStaleLineBuffer) {
  ScanOut s(4, 3);
  s.begin_frame(0, 0);
  const std::vector<std::uint64_t> row0 = {pack_pixels(1, 2), pack_pixels(3, 4)};
  const std::vector<std::uint64_t> row1 = {pack_pixels(5, 6), pack_pixels(7, 8)};
  const std::vector<std::uint64_t> row2 = {pack_pixels(9, 10), pack_pixels(11, 12)};
  const std::vector<std::uint8_t> first_late = {1, 0}, second_late = {0, 1};
  EXPECT_EQ(s.load_row(0, row0.data(), first_late.data()), 1u);  // buffer held 0
  EXPECT_EQ(s.load_row(1, row1.data(), second_late.data()), 1u);
  EXPECT_EQ(s.load_row(2, row2.data(), second_late.data()), 1u);
  EXPECT_EQ(s.line_buffer(), row2) << "the late word is in the buffer for the row's next line";
  const CapturedFrame f = s.finish_frame();
  EXPECT_EQ(f.pixels, (std::vector<std::uint32_t>{0, 0, 3, 4, 5, 6, 3, 4, 9, 10, 7, 8}));
  EXPECT_EQ(f.underruns, 3u);
}

TEST(ScanOut, MarkLate) {
  const std::vector<std::uint64_t> ready = {5, 10, 11, 3}, due = {5, 9, 20, 2};
  std::vector<std::uint8_t> late(4);
  EXPECT_EQ(ScanOut::mark_late(ready.data(), due.data(), 4, late.data()), 2u);
  EXPECT_EQ(late, (std::vector<std::uint8_t>{0, 1, 0, 1})) << "on the deadline is in time";
}

TEST(ScanOut, CaptureFrameReadsTheBufferAsItIs) {
  zbt::ZbtStorage z(64, 16);
  z.write_word(20, pack_pixels(1, 2));
  z.write_word(21, pack_pixels(3, 4));
  z.write_word(23, pack_pixels(5, 6));
  const CapturedFrame f = capture_frame(z, 20, 4, 2, 9);
  EXPECT_EQ(f.index, 9u);
  EXPECT_EQ(f.base_word, 20u);
  EXPECT_EQ(f.pixels, (std::vector<std::uint32_t>{1, 2, 3, 4, 0, 0, 5, 6}));
  EXPECT_EQ(f.underruns, 0u);
}

TEST(ScanOut, RejectsOddWidth) { EXPECT_THROW(ScanOut(3, 2), std::invalid_argument); }

TEST(DviSink, KeepsFramesAndCallsBack) {
  std::vector<std::uint64_t> seen;
  DviSink keep([&](const CapturedFrame& f) { seen.push_back(f.index); });
  DviSink count_only({}, false);
  for (std::uint64_t k = 0; k < 3; ++k) {
    CapturedFrame f;
    f.index = k;
    keep.receive(f);
    count_only.receive(f);
  }
  EXPECT_EQ(seen, (std::vector<std::uint64_t>{0, 1, 2}));
  ASSERT_EQ(keep.frames().size(), 3u);
  EXPECT_EQ(keep.frames()[2].index, 2u);
  EXPECT_TRUE(count_only.frames().empty());
  EXPECT_EQ(count_only.frames_received(), 3u);
}

}  // namespace
}  // namespace gfx::dvi
