// SPDX-License-Identifier: Apache-2.0
// RGB 6:6:6, the accelerator's 18-bit pixel colour (the rasterizer's
// `color` port): r in bits 17..12, g in 11..6, b in 5..0.
//
// From 8-bit host colours (scene.color, scene.background) each channel
// keeps its top six bits (c >> 2). To 8-bit PNG each 6-bit channel c is
// expanded as (c << 2) | (c >> 4), so 0 -> 0 and 63 -> 255 (docs/design.md).
#pragma once

#include <cstdint>

namespace gfx::frame_buffer {

using Rgb666 = std::uint32_t;  // 18 bits used

constexpr Rgb666 kRgb666Mask = 0x3FFFF;

constexpr Rgb666 make_rgb666(unsigned r6, unsigned g6, unsigned b6) {
  return ((r6 & 0x3Fu) << 12) | ((g6 & 0x3Fu) << 6) | (b6 & 0x3Fu);
}
constexpr unsigned red6(Rgb666 c) { return (c >> 12) & 0x3Fu; }
constexpr unsigned green6(Rgb666 c) { return (c >> 6) & 0x3Fu; }
constexpr unsigned blue6(Rgb666 c) { return c & 0x3Fu; }

constexpr Rgb666 rgb666_from_rgb888(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  return make_rgb666(r >> 2, g >> 2, b >> 2);
}

// A 6-bit channel to 8 bits for PNG output.
constexpr std::uint8_t expand6to8(unsigned c6) {
  return static_cast<std::uint8_t>(((c6 & 0x3Fu) << 2) | ((c6 & 0x3Fu) >> 4));
}

}  // namespace gfx::frame_buffer
