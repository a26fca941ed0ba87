// SPDX-License-Identifier: Apache-2.0
// ProgressLine as a terminal shows it: a shorter redraw leaves nothing of the
// longer one behind, and end() puts what follows on a line of its own.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "gfx/output/progress_line.h"

namespace {

// What a terminal displays for `bytes`: \r returns to column 0, ESC [ K
// clears to the end of the line, \n starts a new line; other bytes overwrite.
std::vector<std::string> screen(const std::string& bytes) {
  std::vector<std::string> lines(1);
  std::size_t col = 0;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::string& line = lines.back();
    if (bytes[i] == '\r') {
      col = 0;
    } else if (bytes[i] == '\n') {
      lines.emplace_back();
      col = 0;
    } else if (bytes.compare(i, 3, "\x1b[K") == 0) {
      line.resize(std::min(line.size(), col));
      i += 2;
    } else {
      if (col < line.size()) line[col] = bytes[i];
      else line.push_back(bytes[i]);
      ++col;
    }
  }
  return lines;
}

std::string written(std::FILE* f) {
  std::rewind(f);
  std::string s;
  for (int c; (c = std::fgetc(f)) != EOF;) s.push_back(static_cast<char>(c));
  return s;
}

TEST(ProgressLine, AShorterRedrawLeavesNothingBehind) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    gfx::output::ProgressLine p(f, true);
    p.draw("sweep: 1/20 points done, ~100 s left");
    p.draw("sweep: 2/20 points done, ~9 s left");
    p.end();
    std::fputs("vp sweep: done\n", f);
  }
  const std::vector<std::string> lines = screen(written(f));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "sweep: 2/20 points done, ~9 s left");
  EXPECT_EQ(lines[1], "vp sweep: done");
  std::fclose(f);
}

TEST(ProgressLine, DisabledWritesNothing) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    gfx::output::ProgressLine p(f, false);
    p.draw("frame 1/2");
  }
  EXPECT_EQ(written(f), "");
  std::fclose(f);
}

}  // namespace
