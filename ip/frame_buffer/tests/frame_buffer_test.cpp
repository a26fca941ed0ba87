// SPDX-License-Identifier: Apache-2.0
// Frame buffer: RGB 6:6:6 packing, two pixels per 36-bit ZBT word, the four
// 9-bit write lanes, clear, round trip, expansion to 8 bits, out of range.
#include "gfx/frame_buffer/frame_buffer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>
#include <stdexcept>
#include <vector>

namespace {

using namespace gfx::frame_buffer;

std::vector<std::uint64_t> all_words(const FrameBuffer& fb) {
  std::vector<std::uint64_t> w;
  for (std::size_t a = 0; a < fb.word_count(); ++a) w.push_back(fb.read_word(a));
  return w;
}

TEST(Rgb666, ChannelLayoutAndConversionFrom888) {
  EXPECT_EQ(make_rgb666(0x3F, 0, 0), 0x3F000u);
  EXPECT_EQ(make_rgb666(0, 0x3F, 0), 0x00FC0u);
  EXPECT_EQ(make_rgb666(0, 0, 0x3F), 0x0003Fu);
  const Rgb666 c = rgb666_from_rgb888(0xFF, 0x80, 0x07);
  EXPECT_EQ(red6(c), 0x3Fu);
  EXPECT_EQ(green6(c), 0x20u);
  EXPECT_EQ(blue6(c), 0x01u);
  EXPECT_EQ(rgb666_from_rgb888(255, 255, 255), 0x3FFFFu);
  EXPECT_EQ(rgb666_from_rgb888(3, 3, 3), 0u);  // c >> 2 truncates
}

TEST(Rgb666, ExpansionTo8BitsIsTheIssueFormula) {
  EXPECT_EQ(expand6to8(0), 0);
  EXPECT_EQ(expand6to8(63), 255);
  EXPECT_EQ(expand6to8(1), 4);
  EXPECT_EQ(expand6to8(16), 65);  // 64 | 1
  EXPECT_EQ(expand6to8(32), 130);  // 128 | 2
  for (unsigned c = 0; c < 64; ++c) {
    EXPECT_EQ(expand6to8(c), ((c << 2) | (c >> 4))) << c;
    if (c > 0) {
      EXPECT_GT(expand6to8(c), expand6to8(c - 1)) << c;
    }
    const std::uint8_t e = expand6to8(c);
    EXPECT_EQ(red6(rgb666_from_rgb888(e, 0, 0)), c) << "8-bit round trip of " << c;
  }
}

TEST(FrameBuffer, SizeAndWordCount) {
  FrameBuffer fb(320, 240);
  EXPECT_EQ(fb.width(), 320);
  EXPECT_EQ(fb.height(), 240);
  EXPECT_EQ(fb.word_count(), 38400u);  // 76,800 pixels, two per word
  EXPECT_EQ(FrameBuffer(3, 3).word_count(), 5u);  // odd count: last low half unused
  EXPECT_THROW(FrameBuffer(0, 240), std::invalid_argument);
  EXPECT_THROW(FrameBuffer(320, -1), std::invalid_argument);
}

TEST(FrameBuffer, EvenPixelHighHalfOddPixelLowHalf) {
  FrameBuffer fb(320, 240);
  fb.write_pixel(0, 0, 0x2AAAA);
  EXPECT_EQ(fb.read_word(0), std::uint64_t{0x2AAAA} << 18);
  fb.write_pixel(1, 0, 0x15555);
  EXPECT_EQ(fb.read_word(0), (std::uint64_t{0x2AAAA} << 18) | 0x15555);
  // (0, 1) is pixel 320: word 160, high half. (319, 239) is 76,799: last word, low half.
  fb.write_pixel(0, 1, 0x00001);
  EXPECT_EQ(fb.read_word(160), std::uint64_t{1} << 18);
  fb.write_pixel(319, 239, 0x3FFFF);
  EXPECT_EQ(fb.read_word(38399), 0x3FFFFu);
  EXPECT_EQ(fb.read_pixel(0, 0), 0x2AAAAu);
  EXPECT_EQ(fb.read_pixel(1, 0), 0x15555u);
  EXPECT_EQ(fb.read_pixel(0, 1), 0x00001u);
  EXPECT_EQ(fb.read_pixel(319, 239), 0x3FFFFu);
  EXPECT_EQ(fb.pixels_written(), 4u);
}

TEST(FrameBuffer, IndexParityNotXParityPicksTheHalf) {
  FrameBuffer fb(3, 3);  // pixel (0, 1) is index 3: odd, low half of word 1
  fb.write_pixel(0, 1, 0x12345);
  EXPECT_EQ(fb.read_word(1), 0x12345u);
  fb.write_pixel(2, 2, 0x0ABCD);  // index 8: word 4, high half
  EXPECT_EQ(fb.read_word(4), std::uint64_t{0x0ABCD} << 18);
}

TEST(FrameBuffer, LaneBitsAndPixelLaneMasks) {
  EXPECT_EQ(lane_bits(0b0001), 0x1FFull);
  EXPECT_EQ(lane_bits(0b0010), 0x1FFull << 9);
  EXPECT_EQ(lane_bits(0b0100), 0x1FFull << 18);
  EXPECT_EQ(lane_bits(0b1000), 0x1FFull << 27);
  EXPECT_EQ(lane_bits(kEvenPixelLanes), 0x3FFFFull << 18);
  EXPECT_EQ(lane_bits(kOddPixelLanes), 0x3FFFFull);
  EXPECT_EQ(lane_bits(kAllLanes), kWordMask);
  EXPECT_EQ(lane_bits(0), 0u);
}

TEST(FrameBuffer, WriteWordTouchesOnlyEnabledLanes) {
  FrameBuffer fb(4, 1);
  for (unsigned mask = 0; mask < 16; ++mask) {
    fb.write_word(0, 0, kAllLanes);
    fb.write_word(0, ~std::uint64_t{0}, mask);  // bits above 35 must be ignored
    EXPECT_EQ(fb.read_word(0), lane_bits(mask)) << mask;
    EXPECT_EQ(fb.read_word(1), 0u) << "neighbour word untouched";
  }
  fb.write_word(1, 0xFFFFFFFFFull, kOddPixelLanes);
  EXPECT_EQ(fb.read_pixel(3, 0), 0x3FFFFu);
  EXPECT_EQ(fb.read_pixel(2, 0), 0u);
  EXPECT_EQ(fb.pixels_written(), 0u);  // word writes are not pixel writes
}

TEST(FrameBuffer, PixelWriteLeavesItsPartnerIntact) {
  FrameBuffer fb(2, 1);
  fb.clear(0x3FFFF);
  fb.write_pixel(0, 0, 0);
  EXPECT_EQ(fb.read_pixel(1, 0), 0x3FFFFu);
  fb.write_pixel(1, 0, 0x01234);
  EXPECT_EQ(fb.read_pixel(0, 0), 0u);
  EXPECT_EQ(fb.read_word(0), 0x01234u);
}

TEST(FrameBuffer, ClearFillsEveryWordWithTheBackgroundTwice) {
  const Rgb666 bg = make_rgb666(1, 2, 3);
  EXPECT_EQ(FrameBuffer::background_word(bg), (std::uint64_t{bg} << 18) | bg);
  EXPECT_EQ(FrameBuffer::background_word(0xFFFFFFFF), kWordMask);  // 18-bit masked
  FrameBuffer fb(320, 240);
  fb.write_pixel(5, 5, 0x3FFFF);
  fb.clear(bg);
  for (std::uint64_t w : all_words(fb)) ASSERT_EQ(w, FrameBuffer::background_word(bg));
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 320; ++x) ASSERT_EQ(fb.read_pixel(x, y), bg);
  EXPECT_EQ(fb.pixels_written(), 1u);  // clear is not counted
}

TEST(FrameBuffer, SeededRoundTripOfEveryPixel) {
  FrameBuffer fb(320, 240);
  std::mt19937 rng(0xFB666u);
  std::vector<Rgb666> want(320 * 240);
  for (auto& c : want) c = rng() & kRgb666Mask;
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 320; ++x) fb.write_pixel(x, y, want[y * 320 + x]);
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 320; ++x) ASSERT_EQ(fb.read_pixel(x, y), want[y * 320 + x]);
  for (std::size_t a = 0; a < fb.word_count(); ++a)
    ASSERT_EQ(fb.read_word(a), (std::uint64_t{want[2 * a]} << 18) | want[2 * a + 1]);
  EXPECT_EQ(fb.pixels_written(), 76800u);
}

TEST(FrameBuffer, ColourBitsAbove17AreDropped) {
  FrameBuffer fb(2, 1);
  fb.write_pixel(1, 0, 0xFFFC0001);
  EXPECT_EQ(fb.read_pixel(1, 0), 0x00001u);
  EXPECT_EQ(fb.read_word(0), 0x00001u);
}

TEST(FrameBuffer, Rgb888IsRowMajorWithExpandedChannels) {
  FrameBuffer fb(2, 2);
  fb.clear(0);
  fb.write_pixel(1, 0, make_rgb666(63, 0, 32));
  fb.write_pixel(0, 1, make_rgb666(1, 16, 63));
  const std::vector<std::uint8_t> want = {0, 0, 0,   255, 0,  130,   // row 0
                                          4, 65, 255, 0,  0,  0};    // row 1
  EXPECT_EQ(fb.to_rgb888(), want);
}

// Rows from read_pixel against row_rgb888 and to_rgb888, in odd and even
// widths (rows starting and ending mid-word), with runs of one colour (the
// last-word shortcut) and seeded random pixels.
TEST(FrameBuffer, RowsMatchReadPixelInEveryWidth) {
  std::mt19937 rng(31);
  for (const auto& [w, h] : {std::pair{1, 3}, {2, 2}, {3, 3}, {7, 5}, {320, 240}, {321, 7}}) {
    FrameBuffer fb(w, h);
    fb.clear(make_rgb666(3, 40, 63));
    for (int k = 0; k < w * h / 3; ++k) {
      const int x = static_cast<int>(rng() % static_cast<unsigned>(w)), y = static_cast<int>(rng() % static_cast<unsigned>(h));
      fb.write_pixel(x, y, (k % 4 == 0) ? make_rgb666(3, 40, 63) : static_cast<Rgb666>(rng()));
    }
    std::vector<std::uint8_t> want;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (unsigned c : {red6(fb.read_pixel(x, y)), green6(fb.read_pixel(x, y)), blue6(fb.read_pixel(x, y))})
          want.push_back(expand6to8(c));
    EXPECT_EQ(fb.to_rgb888(), want) << w << " x " << h;
    std::vector<std::uint8_t> row(static_cast<std::size_t>(w) * 3 + 1, 0xAB);
    for (int y = 0; y < h; ++y) {
      fb.row_rgb888(y, row.data());
      ASSERT_TRUE(std::equal(row.begin(), row.end() - 1, want.begin() + static_cast<std::ptrdiff_t>(y) * w * 3))
          << w << " x " << h << " row " << y;
      ASSERT_EQ(row.back(), 0xAB) << "wrote past the row";
    }
  }
}

// The unchecked write by index is write_pixel's, and counts only when told.
TEST(FrameBuffer, WritePixelAtIsWritePixelByIndex) {
  std::mt19937 rng(32);
  FrameBuffer a(7, 5), b(7, 5);
  a.clear(make_rgb666(1, 2, 3));
  b.clear(make_rgb666(1, 2, 3));
  for (int k = 0; k < 200; ++k) {
    const int x = static_cast<int>(rng() % 7), y = static_cast<int>(rng() % 5);
    const Rgb666 c = static_cast<Rgb666>(rng());  // bits above 17 too: dropped
    a.write_pixel(x, y, c);
    b.write_pixel_at(static_cast<std::size_t>(y) * 7 + static_cast<std::size_t>(x), c);
  }
  for (std::size_t i = 0; i < a.word_count(); ++i) ASSERT_EQ(a.read_word(i), b.read_word(i)) << i;
  EXPECT_EQ(b.pixels_written(), 0u);
  b.add_pixels_written(200);
  EXPECT_EQ(b.pixels_written(), a.pixels_written());
}

TEST(FrameBuffer, OutOfRangeWritesAreCountedAndTouchNothing) {
  FrameBuffer fb(320, 240);
  fb.clear(make_rgb666(10, 20, 30));
  const auto before = all_words(fb);
  fb.write_pixel(-1, 0, 0x3FFFF);
  fb.write_pixel(0, -1, 0x3FFFF);
  fb.write_pixel(320, 0, 0x3FFFF);  // would alias pixel (0, 1) if not checked
  fb.write_pixel(0, 240, 0x3FFFF);  // one row past the end
  fb.write_pixel(100000, 100000, 0x3FFFF);
  fb.write_word(38400, kWordMask, kAllLanes);
  EXPECT_EQ(fb.out_of_range_writes(), 6u);
  EXPECT_EQ(fb.pixels_written(), 0u);
  EXPECT_EQ(all_words(fb), before);
  fb.write_pixel(319, 239, 0);
  EXPECT_EQ(fb.out_of_range_writes(), 6u);
  EXPECT_EQ(fb.pixels_written(), 1u);
}

TEST(FrameBuffer, OutOfRangeReadsThrow) {
  FrameBuffer fb(320, 240);
  EXPECT_THROW(fb.read_pixel(320, 0), std::out_of_range);
  EXPECT_THROW(fb.read_pixel(0, -1), std::out_of_range);
  EXPECT_THROW(fb.read_word(38400), std::out_of_range);
  EXPECT_NO_THROW(fb.read_word(38399));
}

}  // namespace
