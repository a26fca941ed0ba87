// SPDX-License-Identifier: Apache-2.0
// DVI/VGA scan timing: 640 x 480 at 60 Hz by default (25.175 MHz pixel
// clock, 800 x 525 total: front porch 16, sync 96, back porch 48 pixels;
// 10, 2, 33 lines), showing a 320 x 240 (QVGA) frame buffer with each pixel
// repeated scale_x times along a line and on scale_y lines. Plain C++: times
// are counted in pixel clocks ("ticks") from the start of frame 0.
//
// Layout: a line starts with its horizontal blanking (front porch, sync,
// back porch) and ends with its active video, so line l of frame f spans
// [line_start, line_start + h_total) and shows pixels from
// active_start = line_start + h_blank. A frame is v_active active lines
// followed by the vertical blanking (front porch, sync, back porch lines).
// hsync_n and vsync_n are active low (the standard 640 x 480 polarity);
// vsync covers whole lines, from the start of line v_active + v_front_porch.
//
// Scan-out of the frame buffer: row r (shown on lines r * scale_y ...) is
// fetched into the line buffer during the horizontal blanking just before
// its first line, from row_fetch_start(); its word k (pixels 2k and 2k + 1)
// must be there when pixel 2k goes on the wire, word_deadline().
#pragma once

#include <cstdint>

namespace gfx::dvi {

struct DviTimingConfig {
  std::uint32_t h_active = 640;
  std::uint32_t h_front_porch = 16;
  std::uint32_t h_sync = 96;
  std::uint32_t h_back_porch = 48;
  std::uint32_t v_active = 480;
  std::uint32_t v_front_porch = 10;
  std::uint32_t v_sync = 2;
  std::uint32_t v_back_porch = 33;
  std::uint64_t pixel_clock_hz = 25'175'000;  // platform.clocks.vga_mhz
  std::uint32_t source_width = 320;           // the frame buffer (platform.resolution)
  std::uint32_t source_height = 240;
};

class DviTiming {
 public:
  // Throws std::invalid_argument unless the active area is a whole multiple
  // of the source size, the source width is even (two pixels a word), and
  // every count and the clock are non-zero (porches may be zero).
  explicit DviTiming(const DviTimingConfig& config = {});

  const DviTimingConfig& config() const { return c_; }
  std::uint32_t h_blank() const { return c_.h_front_porch + c_.h_sync + c_.h_back_porch; }
  std::uint32_t h_total() const { return c_.h_active + h_blank(); }
  std::uint32_t v_blank() const { return c_.v_front_porch + c_.v_sync + c_.v_back_porch; }
  std::uint32_t v_total() const { return c_.v_active + v_blank(); }
  std::uint64_t frame_ticks() const { return std::uint64_t{h_total()} * v_total(); }
  std::uint32_t scale_x() const { return c_.h_active / c_.source_width; }
  std::uint32_t scale_y() const { return c_.v_active / c_.source_height; }
  std::uint32_t words_per_row() const { return c_.source_width / 2; }

  // Line l of frame f (l in [0, v_total)).
  std::uint64_t frame_start(std::uint64_t f) const { return f * frame_ticks(); }
  std::uint64_t line_start(std::uint64_t f, std::uint32_t l) const {
    return frame_start(f) + std::uint64_t{l} * h_total();
  }
  std::uint64_t hsync_start(std::uint64_t f, std::uint32_t l) const {
    return line_start(f, l) + c_.h_front_porch;
  }
  std::uint64_t hsync_end(std::uint64_t f, std::uint32_t l) const { return hsync_start(f, l) + c_.h_sync; }
  std::uint64_t active_start(std::uint64_t f, std::uint32_t l) const { return line_start(f, l) + h_blank(); }
  bool is_active_line(std::uint32_t l) const { return l < c_.v_active; }
  // Vertical blanking begins after the last active line.
  std::uint64_t vblank_start(std::uint64_t f) const { return line_start(f, c_.v_active); }
  std::uint64_t vsync_start(std::uint64_t f) const { return line_start(f, c_.v_active + c_.v_front_porch); }
  std::uint64_t vsync_end(std::uint64_t f) const {
    return line_start(f, c_.v_active + c_.v_front_porch + c_.v_sync);
  }

  // Frame-buffer rows and words.
  std::uint32_t row_first_line(std::uint32_t row) const { return row * scale_y(); }
  std::uint64_t row_fetch_start(std::uint64_t f, std::uint32_t row) const {
    return line_start(f, row_first_line(row));
  }
  std::uint64_t pixel_deadline(std::uint64_t f, std::uint32_t row, std::uint32_t x) const {
    return active_start(f, row_first_line(row)) + std::uint64_t{x} * scale_x();
  }
  std::uint64_t word_deadline(std::uint64_t f, std::uint32_t row, std::uint32_t k) const {
    return pixel_deadline(f, row, 2 * k);
  }

  // Ticks to time. picoseconds() rounds to the nearest picosecond exactly.
  double seconds(std::uint64_t ticks) const { return static_cast<double>(ticks) / static_cast<double>(c_.pixel_clock_hz); }
  std::uint64_t picoseconds(std::uint64_t ticks) const;
  double pixel_period_s() const { return seconds(1); }
  double line_period_s() const { return seconds(h_total()); }
  double frame_period_s() const { return seconds(frame_ticks()); }
  double refresh_hz() const { return 1.0 / frame_period_s(); }

 private:
  DviTimingConfig c_;
};

}  // namespace gfx::dvi
