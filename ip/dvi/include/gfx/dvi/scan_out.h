// SPDX-License-Identifier: Apache-2.0
// What the DVI puts on the wire, as plain C++: the line buffer that holds
// the frame-buffer row being shown, the frame captured from it, and the
// sink that receives captured frames.
//
// A row's words are loaded into the line buffer as read from the ZBT at scan
// time. A word that arrives late (after its first pixel was due: an
// underrun) leaves the line buffer's previous word there, so the captured
// frame shows the stale pixels the display would have shown on the row's
// first line (the glitch), and the word is counted as an underrun.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace gfx::zbt {
class ZbtStorage;
}

namespace gfx::dvi {

// One scanned-out frame: RGB 6:6:6 per frame-buffer (QVGA) pixel, row-major.
struct CapturedFrame {
  std::uint64_t index = 0;      // frame number since the controller started
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::uint64_t base_word = 0;  // the frame-buffer base address it was scanned from
  std::uint64_t underruns = 0;  // words that arrived late in this frame
  std::vector<std::uint32_t> pixels;
  std::uint32_t at(std::uint32_t x, std::uint32_t y) const { return pixels[std::size_t{y} * width + x]; }
};

// Receives each scanned-out frame: keeps them (keep_frames) and/or passes
// them to a callback.
class DviSink {
 public:
  using Callback = std::function<void(const CapturedFrame&)>;
  explicit DviSink(Callback callback = {}, bool keep_frames = true)
      : callback_(std::move(callback)), keep_(keep_frames) {}

  void receive(CapturedFrame frame);
  const std::vector<CapturedFrame>& frames() const { return frames_; }
  std::uint64_t frames_received() const { return received_; }
  void clear() { frames_.clear(); }

 private:
  Callback callback_;
  bool keep_;
  std::vector<CapturedFrame> frames_;
  std::uint64_t received_ = 0;
};

// The frame buffer at base_word as it is now, without scan-out timing (for
// `display.mode: frame`, which captures at the end of each frame).
CapturedFrame capture_frame(const zbt::ZbtStorage& storage, std::uint64_t base_word, std::uint32_t width,
                            std::uint32_t height, std::uint64_t index = 0);

class ScanOut {
 public:
  ScanOut(std::uint32_t width, std::uint32_t height);

  std::uint32_t width() const { return width_; }
  std::uint32_t height() const { return height_; }
  std::uint32_t words_per_row() const { return width_ / 2; }

  void begin_frame(std::uint64_t index, std::uint64_t base_word);
  // Row `row`'s words as read; late[k] != 0 marks word k as arrived late.
  // Returns the number of late words.
  std::uint32_t load_row(std::uint32_t row, const std::uint64_t* words, const std::uint8_t* late);
  CapturedFrame finish_frame();

  // Marks late[k] = ready[k] > due[k] (times in one unit); returns the count.
  static std::uint32_t mark_late(const std::uint64_t* ready, const std::uint64_t* due, std::size_t n,
                                 std::uint8_t* late);

  const std::vector<std::uint64_t>& line_buffer() const { return line_buffer_; }

 private:
  std::uint32_t width_, height_;
  std::vector<std::uint64_t> line_buffer_;
  CapturedFrame frame_;
};

}  // namespace gfx::dvi
