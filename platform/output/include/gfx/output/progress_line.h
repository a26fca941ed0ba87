// SPDX-License-Identifier: Apache-2.0
// One status line on a terminal, redrawn in place: each draw returns to the
// start of the line, writes the text and clears what an earlier, longer text
// left to its right (ESC [ K), so "10 s left" followed by "9 s left" does not
// read "9 s leftt". end() finishes the line, so that what is printed next
// (a summary, an error) starts on a line of its own. Disabled (nothing is
// written), it costs nothing: vp enables it only when stderr is a terminal.
#pragma once

#include <cstdio>
#include <string>

namespace gfx::output {

class ProgressLine {
 public:
  ProgressLine(std::FILE* out, bool enabled) : out_(out), enabled_(enabled) {}
  ~ProgressLine() { end(); }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  bool enabled() const { return enabled_; }
  void draw(const std::string& text) {
    if (!enabled_) return;
    std::fputs(("\r" + text + "\x1b[K").c_str(), out_);
    std::fflush(out_);
    drawn_ = true;
  }
  void end() {
    if (enabled_ && drawn_) {
      std::fputc('\n', out_);
      std::fflush(out_);
    }
    drawn_ = false;
  }

 private:
  std::FILE* out_;
  bool enabled_;
  bool drawn_ = false;
};

}  // namespace gfx::output
