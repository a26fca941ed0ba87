// SPDX-License-Identifier: Apache-2.0
// Line buffer, captured frames and the frame sink (see scan_out.h).
#include "gfx/dvi/scan_out.h"

#include <stdexcept>
#include <utility>

#include "gfx/zbt/zbt_storage.h"
#include "gfx/zbt/zbt_word.h"

namespace gfx::dvi {

void DviSink::receive(CapturedFrame frame) {
  ++received_;
  if (callback_) callback_(frame);
  if (keep_) frames_.push_back(std::move(frame));
}

CapturedFrame capture_frame(const zbt::ZbtStorage& storage, std::uint64_t base_word, std::uint32_t width,
                            std::uint32_t height, std::uint64_t index) {
  ScanOut scan(width, height);
  scan.begin_frame(index, base_word);
  std::vector<std::uint64_t> words(scan.words_per_row());
  const std::vector<std::uint8_t> on_time(words.size(), 0);
  for (std::uint32_t row = 0; row < height; ++row) {
    storage.read_words(base_word + std::uint64_t{row} * words.size(), words.data(), words.size());
    scan.load_row(row, words.data(), on_time.data());
  }
  return scan.finish_frame();
}

ScanOut::ScanOut(std::uint32_t width, std::uint32_t height)
    : width_(width), height_(height), line_buffer_(width / 2, 0) {
  if (width == 0 || height == 0 || width % 2 != 0) {
    throw std::invalid_argument("scan-out needs a non-empty frame of even width");
  }
}

void ScanOut::begin_frame(std::uint64_t index, std::uint64_t base_word) {
  frame_ = CapturedFrame{};
  frame_.index = index;
  frame_.width = width_;
  frame_.height = height_;
  frame_.base_word = base_word;
  frame_.pixels.assign(std::size_t{width_} * height_, 0);
}

std::uint32_t ScanOut::load_row(std::uint32_t row, const std::uint64_t* words, const std::uint8_t* late) {
  std::uint32_t late_words = 0;
  std::uint32_t* out = frame_.pixels.data() + std::size_t{row} * width_;
  for (std::uint32_t k = 0; k < words_per_row(); ++k) {
    const std::uint64_t shown = late[k] ? line_buffer_[k] : words[k];
    out[2 * k] = zbt::even_pixel(shown);
    out[2 * k + 1] = zbt::odd_pixel(shown);
    line_buffer_[k] = words[k];  // in the buffer by the row's next line
    late_words += late[k] ? 1 : 0;
  }
  frame_.underruns += late_words;
  return late_words;
}

CapturedFrame ScanOut::finish_frame() { return std::move(frame_); }

std::uint32_t ScanOut::mark_late(const std::uint64_t* ready, const std::uint64_t* due, std::size_t n,
                                 std::uint8_t* late) {
  std::uint32_t count = 0;
  for (std::size_t k = 0; k < n; ++k) {
    late[k] = ready[k] > due[k] ? 1 : 0;
    count += late[k];
  }
  return count;
}

}  // namespace gfx::dvi
