// SPDX-License-Identifier: Apache-2.0
#include "gfx/frame_buffer/frame_buffer.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace gfx::frame_buffer {

namespace {
bool inside(int x, int y, int w, int h) { return x >= 0 && y >= 0 && x < w && y < h; }
}  // namespace

FrameBuffer::FrameBuffer(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("frame buffer size must be positive: " + std::to_string(width) +
                                " x " + std::to_string(height));
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  words_.assign((pixels + 1) / 2, 0);
}

std::uint64_t FrameBuffer::background_word(Rgb666 bg) {
  const std::uint64_t p = bg & kRgb666Mask;
  return (p << 18) | p;
}

void FrameBuffer::clear(Rgb666 background) {
  std::fill(words_.begin(), words_.end(), background_word(background));
}

Rgb666 FrameBuffer::read_pixel(int x, int y) const {
  if (!inside(x, y, width_, height_))
    throw std::out_of_range("frame buffer read at (" + std::to_string(x) + ", " +
                            std::to_string(y) + ")");
  const std::size_t i = static_cast<std::size_t>(y) * width_ + x;
  const std::uint64_t w = words_[i / 2];
  return static_cast<Rgb666>(i % 2 == 0 ? (w >> 18) & kRgb666Mask : w & kRgb666Mask);
}

std::uint64_t FrameBuffer::read_word(std::size_t addr) const {
  if (addr >= words_.size())
    throw std::out_of_range("frame buffer word read at " + std::to_string(addr));
  return words_[addr];
}

void FrameBuffer::write_word(std::size_t addr, std::uint64_t data36, unsigned lane_mask) {
  if (addr >= words_.size()) {
    ++out_of_range_writes_;
    return;
  }
  const std::uint64_t m = lane_bits(lane_mask);
  words_[addr] = (words_[addr] & ~m) | (data36 & m);
}

std::vector<std::uint8_t> FrameBuffer::to_rgb888() const {
  const std::size_t row = static_cast<std::size_t>(width_) * 3;
  std::vector<std::uint8_t> out(row * static_cast<std::size_t>(height_));
  for (int y = 0; y < height_; ++y) row_rgb888(y, out.data() + row * static_cast<std::size_t>(y));
  return out;
}

void FrameBuffer::row_rgb888(int y, std::uint8_t* out) const {
  // Pixel i in row-major order is half i % 2 of word i / 2 (read_pixel's
  // layout). Whole words two pixels at a time, the last word's six bytes
  // kept (frames are long runs of one colour); a row that starts or ends in
  // the middle of a word (odd widths) takes that half alone.
  auto put = [&out](Rgb666 c) {
    out[0] = expand6to8(red6(c));
    out[1] = expand6to8(green6(c));
    out[2] = expand6to8(blue6(c));
    out += 3;
  };
  std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(width_);
  const std::size_t end = i + static_cast<std::size_t>(width_);
  if (i % 2 == 1) put(static_cast<Rgb666>(words_[i++ / 2] & kRgb666Mask));
  std::uint64_t last = ~std::uint64_t{0};  // never a word (bits above 35 are 0)
  std::uint8_t six[6] = {};
  for (; i + 1 < end; i += 2) {
    const std::uint64_t w = words_[i / 2];
    if (w != last) {
      last = w;
      std::uint8_t* o = out;
      put(static_cast<Rgb666>((w >> 18) & kRgb666Mask));
      put(static_cast<Rgb666>(w & kRgb666Mask));
      std::memcpy(six, o, 6);
    } else {
      std::memcpy(out, six, 6);
      out += 6;
    }
  }
  if (i < end) put(static_cast<Rgb666>((words_[i / 2] >> 18) & kRgb666Mask));
}

}  // namespace gfx::frame_buffer
