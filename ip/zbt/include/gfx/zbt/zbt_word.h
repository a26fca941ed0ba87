// SPDX-License-Identifier: Apache-2.0
// The ZBT word and its byte lanes: 36-bit words held in std::uint64_t, four
// 9-bit byte lanes (lane 3 = bits 35..27 ... lane 0 = bits 8..0). The frame
// buffer stores two RGB 6:6:6 pixels per word: pixel index i = y * width + x
// lives in word i / 2, the even pixel in bits 35..18 (lanes 0b1100), the odd
// pixel in bits 17..0 (lanes 0b0011): ip/frame_buffer's convention, whose
// constants these are.
#pragma once

#include <cstdint>

#include "gfx/frame_buffer/frame_buffer.h"

namespace gfx::zbt {

// The word and lane conventions are ip/frame_buffer's; named here as the
// ZBT sees them.
using frame_buffer::kAllLanes;
using frame_buffer::kWordMask;
using frame_buffer::lane_bits;
using frame_buffer::Rgb666;
constexpr unsigned kWordBits = 36;
constexpr unsigned kLaneBits = 9;
constexpr unsigned kLaneCount = 4;
constexpr unsigned kLanesHigh = frame_buffer::kEvenPixelLanes;  // even pixel, bits 35..18
constexpr unsigned kLanesLow = frame_buffer::kOddPixelLanes;    // odd pixel, bits 17..0
constexpr std::uint32_t kPixelMask = frame_buffer::kRgb666Mask;

// One word access as it reaches the ZBT pins: address, data, byte-write lanes.
struct ZbtWrite {
  std::uint32_t addr = 0;
  std::uint64_t data = 0;  // 36 bits used
  std::uint8_t lanes = kAllLanes;
};

// One pixel write from the rasterizer: pixel index and RGB 6:6:6 colour.
struct PixelWrite {
  std::uint32_t index = 0;  // y * width + x
  Rgb666 rgb = 0;           // r 17..12, g 11..6, b 5..0
};

constexpr ZbtWrite to_word_write(const PixelWrite& p) {
  const std::uint64_t rgb = p.rgb & kPixelMask;
  const bool even = (p.index & 1u) == 0;
  return ZbtWrite{p.index / 2, even ? rgb << 18 : rgb,
                  static_cast<std::uint8_t>(even ? kLanesHigh : kLanesLow)};
}

// Both pixels of a word: even pixel first.
constexpr std::uint32_t even_pixel(std::uint64_t word) {
  return static_cast<std::uint32_t>((word >> 18) & kPixelMask);
}
constexpr std::uint32_t odd_pixel(std::uint64_t word) {
  return static_cast<std::uint32_t>(word & kPixelMask);
}
constexpr std::uint64_t pack_pixels(std::uint32_t even, std::uint32_t odd) {
  return (std::uint64_t{even & kPixelMask} << 18) | (odd & kPixelMask);
}

}  // namespace gfx::zbt
