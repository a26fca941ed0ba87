// SPDX-License-Identifier: Apache-2.0
// `vp run`'s progress on stderr, drawn only when stderr is a terminal
// (nothing in logs or pipes): frames done with a bar and the time left, and,
// inside a frame, the vertices streamed so far, so that a long single frame
// (the 70,000-triangle sphere at `at`) shows it is moving. Redrawn at most
// ten times a second.
#pragma once

#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>

#include <fmt/format.h>

#include "gfx/output/progress_line.h"

namespace gfx::vp {

class Progress {
 public:
  // total_vertices: what the run streams in all (0: unknown).
  Progress(int frames, std::uint64_t total_vertices)
      : frames_(frames), total_vertices_(total_vertices), line_(stderr, isatty(fileno(stderr)) != 0),
        t0_(std::chrono::steady_clock::now()) {}

  void frame_done(int done) {
    done_ = done;
    draw(true);
  }
  // Vertices streamed into the pipeline so far (the whole run).
  void vertices(std::uint64_t n) {
    vertices_ = n;
    draw(false);
  }
  // Before the summary: the line ends, so the summary starts on its own.
  void end() { line_.end(); }

 private:
  double fraction() const {
    if (total_vertices_ > 0) return std::min(1.0, static_cast<double>(vertices_) / static_cast<double>(total_vertices_));
    return frames_ > 0 ? static_cast<double>(done_) / frames_ : 1.0;
  }
  void draw(bool always) {
    if (!line_.enabled()) return;
    const auto now = std::chrono::steady_clock::now();
    if (!always && now - last_ < std::chrono::milliseconds(100)) return;
    if (frames_ <= 1 && total_vertices_ == 0) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - t0_).count();
    const double f = std::max(fraction(), done_ > 0 && frames_ > 0 ? static_cast<double>(done_) / frames_ : 0.0);
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(f * kWidth);
    std::string bar(static_cast<std::size_t>(kWidth), '.');
    for (int i = 0; i < filled && i < kWidth; ++i) bar[static_cast<std::size_t>(i)] = '#';
    const std::string left = f > 0.0 ? fmt::format("{:.1f} s left", elapsed / f * (1.0 - f)) : std::string("...");
    line_.draw(fmt::format("frame {}/{} [{}] {} vertices, {}", std::min(done_ + 1, frames_), frames_, bar, vertices_,
                           left));
  }

  int frames_;
  std::uint64_t total_vertices_;
  int done_ = 0;
  std::uint64_t vertices_ = 0;
  output::ProgressLine line_;
  std::chrono::steady_clock::time_point t0_, last_{};
};

}  // namespace gfx::vp
