// SPDX-License-Identifier: Apache-2.0
// PNG frames: 8-bit RGB, written and read with libpng.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace gfx::output {

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // row-major, 3 bytes a pixel
};

// Throws std::runtime_error naming the file on failure.
void write_png(const std::string& path, const RgbImage& image);
// The same file from rows made one at a time: row(y, out) writes row y's
// 3 * width bytes to out (no whole image in memory).
void write_png(const std::string& path, int width, int height,
               const std::function<void(int y, std::uint8_t* out)>& row);
RgbImage read_png(const std::string& path);

// "frame_0007.png"
std::string frame_file_name(int frame);

}  // namespace gfx::output
