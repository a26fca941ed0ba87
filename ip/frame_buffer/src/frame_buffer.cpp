// SPDX-License-Identifier: Apache-2.0
#include "gfx/frame_buffer/frame_buffer.h"

#include <algorithm>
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
  // Pixel i in row-major order is half i % 2 of word i / 2 (read_pixel's
  // layout), taken word by word.
  const std::size_t n = static_cast<std::size_t>(width_) * height_;
  std::vector<std::uint8_t> out(n * 3);
  std::uint8_t* o = out.data();
  for (std::size_t i = 0; i < n; ++i, o += 3) {
    const std::uint64_t w = words_[i / 2];
    const Rgb666 c = static_cast<Rgb666>(i % 2 == 0 ? (w >> 18) & kRgb666Mask : w & kRgb666Mask);
    o[0] = expand6to8(red6(c));
    o[1] = expand6to8(green6(c));
    o[2] = expand6to8(blue6(c));
  }
  return out;
}

}  // namespace gfx::frame_buffer
