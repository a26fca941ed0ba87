// SPDX-License-Identifier: Apache-2.0
// The frame buffer as the ZBT SRAM holds it: RGB 6:6:6 pixels (18 bits),
// two per 36-bit word.
//
//   pixel index  i = y * width + x          (row-major, origin top left)
//   word address i / 2
//   even i       bits 35..18 of the word    (lanes 3 and 2, mask 0b1100)
//   odd i        bits 17..0                 (lanes 1 and 0, mask 0b0011)
//
// The ZBT's byte-write enables are four 9-bit lanes: lane k is bits
// 9k+8 .. 9k, and bit k of a lane mask enables it; a pixel write touches the
// two lanes of its half. A word is held in a std::uint64_t (bits 35..0).
// With an odd pixel count the last word's low half is unused.
//
// Out of range: pixel writes outside width x height and word writes at an
// address >= word_count() are dropped (nothing outside the buffer is ever
// written) and counted in out_of_range_writes(), so a run can report and a
// test can assert that the pipeline (float_to_int saturates every
// coordinate) never produced one. Reads out of range are a caller bug and
// throw std::out_of_range. clear() is the rasterizer's background fill and
// is not counted in pixels_written(), which counts write_pixel calls that
// landed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "gfx/frame_buffer/rgb666.h"

namespace gfx::frame_buffer {

constexpr unsigned kEvenPixelLanes = 0b1100;  // bits 35..18
constexpr unsigned kOddPixelLanes = 0b0011;   // bits 17..0
constexpr unsigned kAllLanes = 0b1111;
constexpr std::uint64_t kWordMask = (std::uint64_t{1} << 36) - 1;

// The 36-bit mask of the bits a lane mask enables (lane k = bits 9k+8..9k).
constexpr std::uint64_t lane_bits(unsigned lane_mask) {
  std::uint64_t bits = 0;
  for (unsigned k = 0; k < 4; ++k)
    if (lane_mask & (1u << k)) bits |= std::uint64_t{0x1FF} << (9 * k);
  return bits;
}

class FrameBuffer {
 public:
  FrameBuffer(int width, int height);  // throws std::invalid_argument unless both > 0

  int width() const { return width_; }
  int height() const { return height_; }

  // Every word := background_word(background).
  void clear(Rgb666 background);

  // One pixel through its two lanes; c is masked to 18 bits. (Inline: the
  // rasterizer's hot path.)
  void write_pixel(int x, int y, Rgb666 c) {
    if (x < 0 || y < 0 || x >= width_ || y >= height_) {
      ++out_of_range_writes_;
      return;
    }
    const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                          static_cast<std::size_t>(x);
    const std::uint64_t p = c & kRgb666Mask;
    std::uint64_t& w = words_[i / 2];
    w = (i % 2 == 0) ? (w & ~lane_bits(kEvenPixelLanes)) | (p << 18)
                     : (w & ~lane_bits(kOddPixelLanes)) | p;
    ++pixels_written_;
  }
  Rgb666 read_pixel(int x, int y) const;

  // write_pixel without the range check, by pixel index i = y * width + x,
  // for a writer that keeps every pixel inside by construction (behind float
  // to integer's saturation); i < width * height is the caller's promise.
  // It does not count: the writer adds its pixels with add_pixels_written.
  void write_pixel_at(std::size_t i, Rgb666 c) {
    const unsigned shift = (i % 2 == 0) ? 18 : 0;
    std::uint64_t& w = words_[i / 2];
    w = (w & ~(std::uint64_t{kRgb666Mask} << shift)) | (std::uint64_t{c & kRgb666Mask} << shift);
  }
  void add_pixels_written(std::uint64_t n) { pixels_written_ += n; }

  std::size_t word_count() const { return words_.size(); }
  std::uint64_t read_word(std::size_t addr) const;
  // Writes the lanes of data36 that lane_mask enables (bits above 35 ignored).
  void write_word(std::size_t addr, std::uint64_t data36, unsigned lane_mask);

  // The 36-bit word holding bg twice (the rasterizer's display_bgd port).
  static std::uint64_t background_word(Rgb666 bg);

  // Row-major RGB bytes (3 per pixel, 6-bit channels expanded) for PNG.
  std::vector<std::uint8_t> to_rgb888() const;
  // Row y of it (0 <= y < height) into out[0 .. 3 * width).
  void row_rgb888(int y, std::uint8_t* out) const;

  std::uint64_t pixels_written() const { return pixels_written_; }
  std::uint64_t out_of_range_writes() const { return out_of_range_writes_; }

 private:
  int width_;
  int height_;
  std::vector<std::uint64_t> words_;
  std::uint64_t pixels_written_ = 0;
  std::uint64_t out_of_range_writes_ = 0;
};

}  // namespace gfx::frame_buffer
