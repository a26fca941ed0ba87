// SPDX-License-Identifier: Apache-2.0
// Helpers shared by the DVI SystemC test benches: known frame-buffer
// patterns, filling a ZBT with them, and comparing captured frames.
#pragma once

#include <cstdint>
#include <vector>

#include "gfx/dvi/scan_out.h"
#include "gfx/zbt/zbt_storage.h"
#include "gfx/zbt/zbt_word.h"

namespace gfx::dvi::bench {

constexpr std::uint32_t kWidth = 320;
constexpr std::uint32_t kHeight = 240;
constexpr std::uint64_t kFrameWords = kWidth * kHeight / 2;

// Every pixel different from every other (and from 0) in A; B differs from A
// everywhere.
inline std::uint32_t pattern_a(std::uint32_t x, std::uint32_t y) { return 0x20000u | (y << 9) | x; }
inline std::uint32_t pattern_b(std::uint32_t x, std::uint32_t y) { return (y << 9) | x; }

template <typename Pattern>
void fill(zbt::ZbtStorage& s, std::uint64_t base_word, Pattern pattern) {
  for (std::uint32_t y = 0; y < kHeight; ++y) {
    for (std::uint32_t x = 0; x < kWidth; x += 2) {
      s.write_word(base_word + (y * kWidth + x) / 2, zbt::pack_pixels(pattern(x, y), pattern(x + 1, y)));
    }
  }
}

template <typename Pattern>
std::vector<zbt::PixelWrite> pixel_writes(Pattern pattern) {
  std::vector<zbt::PixelWrite> px;
  for (std::uint32_t y = 0; y < kHeight; ++y) {
    for (std::uint32_t x = 0; x < kWidth; ++x) px.push_back({y * kWidth + x, pattern(x, y)});
  }
  return px;
}

// Words (pixel pairs) of rows [row_begin, row_end) that differ from the pattern.
template <typename Pattern>
std::uint64_t differing_words(const CapturedFrame& f, Pattern pattern, std::uint32_t row_begin = 0,
                              std::uint32_t row_end = kHeight) {
  std::uint64_t n = 0;
  for (std::uint32_t y = row_begin; y < row_end; ++y) {
    for (std::uint32_t x = 0; x < kWidth; x += 2) {
      n += (f.at(x, y) != pattern(x, y) || f.at(x + 1, y) != pattern(x + 1, y)) ? 1 : 0;
    }
  }
  return n;
}

}  // namespace gfx::dvi::bench
