// SPDX-License-Identifier: Apache-2.0
// ZbtStorage: byte lanes, bounds (nothing written outside), lazy pages.
#include "gfx/zbt/zbt_storage.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace gfx::zbt {
namespace {

TEST(ZbtStorage, DefaultsTo256KWordsOf36Bits) {
  ZbtStorage s;
  EXPECT_EQ(s.words(), 256u * 1024u);
  EXPECT_EQ(s.page_words(), 4096u);
  s.write_word(0, ~std::uint64_t{0});
  EXPECT_EQ(s.read_word(0), kWordMask) << "bits above 35 are not stored";
}

TEST(ZbtStorage, EachLaneWritesItsNineBitsOnly) {
  ZbtStorage s(16);
  for (unsigned lane = 0; lane < 4; ++lane) {
    s.write_word(1, 0);
    s.write_word(1, kWordMask, 1u << lane);
    EXPECT_EQ(s.read_word(1), std::uint64_t{0x1FF} << (9 * lane)) << "lane " << lane;
  }
}

TEST(ZbtStorage, PixelHalvesUseTwoLanesEach) {
  ZbtStorage s(16);
  s.write_word(3, pack_pixels(0x11111, 0x22222));
  s.write_word(3, pack_pixels(0x3ABCD, 0), kLanesHigh);
  EXPECT_EQ(even_pixel(s.read_word(3)), 0x3ABCDu);
  EXPECT_EQ(odd_pixel(s.read_word(3)), 0x22222u);
  s.write_word(3, 0x15555, kLanesLow);
  EXPECT_EQ(even_pixel(s.read_word(3)), 0x3ABCDu);
  EXPECT_EQ(odd_pixel(s.read_word(3)), 0x15555u);
}

TEST(ZbtStorage, PixelWritesMapToWordHalves) {
  ZbtStorage s(16);
  for (const PixelWrite p : {PixelWrite{6, 0x12345}, PixelWrite{7, 0x2ABCD}, PixelWrite{9, 0x3FFFF}}) {
    const ZbtWrite w = to_word_write(p);
    s.write_word(w.addr, w.data, w.lanes);
  }
  EXPECT_EQ(s.read_word(3), pack_pixels(0x12345, 0x2ABCD));
  EXPECT_EQ(s.read_word(4), pack_pixels(0, 0x3FFFF));
}

TEST(ZbtStorage, ZeroLaneMaskWritesAndAllocatesNothing) {
  ZbtStorage s(16);
  EXPECT_TRUE(s.write_word(2, kWordMask, 0));
  EXPECT_EQ(s.read_word(2), 0u);
  EXPECT_EQ(s.pages_allocated(), 0u);
}

TEST(ZbtStorage, OutOfRangeWritesAreDroppedAndCounted) {
  ZbtStorage s(100, 64);  // two pages, the second partly outside
  EXPECT_FALSE(s.write_word(100, 1));
  EXPECT_FALSE(s.write_word(~std::uint64_t{0}, 1));
  EXPECT_EQ(s.out_of_range_writes(), 2u);
  EXPECT_EQ(s.pages_allocated(), 0u);
  // A block straddling the end writes only the words inside.
  std::vector<std::uint64_t> data(10, 7);
  EXPECT_EQ(s.write_words(95, data.data(), data.size()), 5u);
  EXPECT_EQ(s.out_of_range_writes(), 7u);
  EXPECT_EQ(s.read_word(99), 7u);
  // Near the top of the address space the index must not wrap to word 0.
  EXPECT_EQ(s.write_words(~std::uint64_t{0} - 1, data.data(), 4), 0u);
  EXPECT_EQ(s.fill(~std::uint64_t{0} - 1, 4, 9), 0u);
  EXPECT_EQ(s.read_word(0), 0u);
  EXPECT_EQ(s.read_word(1), 0u);
  EXPECT_EQ(s.fill(98, 5, 3), 2u);
  EXPECT_EQ(s.out_of_range_writes(), 7u + 4u + 4u + 3u);
}

TEST(ZbtStorage, OutOfRangeReadsReturnZeroAndAreCounted) {
  ZbtStorage s(100, 64);
  s.fill(0, 100, 5);
  EXPECT_EQ(s.read_word(100), 0u);
  std::vector<std::uint64_t> out(8, 42);
  EXPECT_EQ(s.read_words(96, out.data(), out.size()), 4u);
  EXPECT_EQ(out, (std::vector<std::uint64_t>{5, 5, 5, 5, 0, 0, 0, 0}));
  EXPECT_EQ(s.out_of_range_reads(), 5u);
}

TEST(ZbtStorage, PagesAreAllocatedOnFirstWriteOnly) {
  ZbtStorage s;  // 64 pages of 4 K words
  EXPECT_EQ(s.pages_allocated(), 0u);
  EXPECT_EQ(s.read_word(5000), 0u);
  EXPECT_EQ(s.pages_allocated(), 0u) << "reads do not allocate";
  s.write_word(5000, 1);
  s.write_word(8191, 2);  // same page (4096..8191)
  EXPECT_EQ(s.pages_allocated(), 1u);
  s.write_word(8192, 3);
  EXPECT_EQ(s.pages_allocated(), 2u);
  EXPECT_EQ(s.read_word(4096), 0u) << "a new page reads as zero";
  // A QVGA frame (38,400 words) touches ten pages.
  ZbtStorage f;
  f.fill(0, 320 * 240 / 2, 0x123456789);
  EXPECT_EQ(f.pages_allocated(), 10u);
  EXPECT_EQ(f.bytes_allocated(), 10u * 4096u * 8u);
  EXPECT_EQ(f.read_word(38399), 0x123456789u);
  EXPECT_EQ(f.read_word(38400), 0u);
  f.release();
  EXPECT_EQ(f.pages_allocated(), 0u);
  EXPECT_EQ(f.read_word(0), 0u);
}

TEST(ZbtStorage, BlockReadsCrossPageBoundaries) {
  ZbtStorage s(256, 16);
  std::vector<std::uint64_t> data(40);
  for (std::size_t k = 0; k < data.size(); ++k) data[k] = k + 1;
  s.write_words(10, data.data(), data.size());
  EXPECT_EQ(s.pages_allocated(), 4u);  // words 10..49: pages 0..3
  std::vector<std::uint64_t> out(60, 99);
  s.read_words(0, out.data(), out.size());
  for (std::size_t a = 0; a < out.size(); ++a) {
    EXPECT_EQ(out[a], a >= 10 && a < 50 ? a - 9 : 0u) << "word " << a;
  }
}

TEST(ZbtStorage, RejectsBadGeometry) {
  EXPECT_THROW(ZbtStorage(0), std::invalid_argument);
  EXPECT_THROW(ZbtStorage(1024, 1000), std::invalid_argument);
  EXPECT_THROW(ZbtStorage(1024, 0), std::invalid_argument);
}

}  // namespace
}  // namespace gfx::zbt
