// A progress bar on stderr for runs of many frames, drawn only when stderr is
// a terminal (nothing in logs or pipes).
#pragma once

#include <unistd.h>

#include <chrono>
#include <cstdio>

namespace gfx::vp {

class Progress {
 public:
  explicit Progress(int total)
      : total_(total), enabled_(total > 1 && isatty(fileno(stderr))), t0_(std::chrono::steady_clock::now()) {}
  ~Progress() {
    if (enabled_ && drawn_) std::fputc('\n', stderr);
  }
  void frame_done(int done) {
    if (!enabled_) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    const double left = done > 0 ? elapsed / done * (total_ - done) : 0.0;
    constexpr int kWidth = 30;
    const int filled = total_ > 0 ? done * kWidth / total_ : kWidth;
    char bar[kWidth + 1];
    for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
    bar[kWidth] = '\0';
    std::fprintf(stderr, "\rframe %d/%d [%s] %.1f s left ", done, total_, bar, left);
    std::fflush(stderr);
    drawn_ = true;
  }

 private:
  int total_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace gfx::vp
