// SPDX-License-Identifier: Apache-2.0
// docs/errors.md is the table of every error `vp` reports for bad input:
// this test runs each row's command and requires exactly the row's message
// (one line on stderr, nothing on stdout) and exit status, so the table
// cannot drift from the program. Each command runs in a fresh folder that
// links `configs` and `tests` to the repository's, so the paths in the
// messages read as from the repository root and nothing is written into the
// source tree. On a mismatch the test prints the row as it should read.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "vp_runner.h"

namespace {

namespace fs = std::filesystem;

struct Row {
  int line = 0;      // in docs/errors.md
  std::string what, command, message;
  int status = -1;
};

std::string trim(const std::string& s) {
  const std::size_t b = s.find_first_not_of(' '), e = s.find_last_not_of(' ');
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

bool code_span(const std::string& cell, std::string& out) {
  if (cell.size() < 2 || cell.front() != '`' || cell.back() != '`') return false;
  out = cell.substr(1, cell.size() - 2);
  return out.find('`') == std::string::npos;
}

// The rows of every table whose second column is a `vp ...` command.
std::vector<Row> rows_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<Row> rows;
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (line.rfind("| ", 0) != 0) continue;
    std::vector<std::string> cells;
    std::size_t start = 1;
    for (std::size_t bar; (bar = line.find('|', start)) != std::string::npos; start = bar + 1)
      cells.push_back(trim(line.substr(start, bar - start)));
    if (cells.size() != 4 || cells[1].rfind("`vp", 0) != 0) continue;
    Row r;
    r.line = n;
    r.what = cells[0];
    EXPECT_TRUE(code_span(cells[1], r.command)) << path << ":" << n << ": the command is not one code span";
    EXPECT_TRUE(code_span(cells[2], r.message)) << path << ":" << n << ": the message is not one code span";
    EXPECT_TRUE(cells[3] == "1" || cells[3] == "2") << path << ":" << n << ": exit status " << cells[3];
    r.status = std::atoi(cells[3].c_str());
    rows.push_back(r);
  }
  return rows;
}

struct VpRun {
  int status = -1;
  std::string out, err;
};

VpRun run_in(const fs::path& cwd, const std::string& command) {
  const std::string args = command.substr(2);  // after "vp"
  const std::string cmd = fmt::format("cd '{}' && '{}'{} >stdout.txt 2>stderr.txt </dev/null", cwd.string(),
                                      VP_BINARY, args);
  const int raw = std::system(cmd.c_str());
  VpRun r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = gfx::test::slurp(cwd / "stdout.txt");
  r.err = gfx::test::slurp(cwd / "stderr.txt");
  return r;
}

const std::string kDoc = gfx::test::repo_path("docs/errors.md");

TEST(ErrorsDoc, EveryRowIsWhatVpSays) {
  const std::vector<Row> rows = rows_of(kDoc);
  ASSERT_GE(rows.size(), 50u) << "docs/errors.md lost its tables?";
  const fs::path root = gfx::test::scratch_dir("errors_doc");
  int k = 0;
  for (const Row& r : rows) {
    SCOPED_TRACE(fmt::format("docs/errors.md:{}: {}", r.line, r.what));
    const fs::path cwd = root / std::to_string(k++);
    fs::create_directories(cwd);
    for (const char* d : {"configs", "tests"}) fs::create_directory_symlink(gfx::test::repo_path(d), cwd / d);
    const VpRun got = run_in(cwd, r.command);
    const std::string message =
        got.err.empty() || got.err.back() != '\n' ? got.err : got.err.substr(0, got.err.size() - 1);
    EXPECT_TRUE(got.status == r.status && message == r.message && got.out.empty())
        << "exit " << got.status << ", stdout \"" << got.out << "\"; the row should read\n"
        << fmt::format("| {} | `{}` | `{}` | {} |", r.what, r.command, message, got.status);
    EXPECT_EQ(gfx::test::count_lines(got.err), 1) << "not one line: " << got.err;
    for (const char* written : {"out", "stats.json"})
      EXPECT_FALSE(fs::exists(cwd / written)) << "bad input wrote " << written;
  }
}

TEST(ErrorsDoc, EveryInputFileIsUsedByARow) {
  std::string commands;
  for (const Row& r : rows_of(kDoc)) commands += r.command + "\n";
  for (const auto& e : fs::directory_iterator(gfx::test::repo_path("tests/reliability/inputs"))) {
    const std::string name = e.path().filename().string();
    EXPECT_NE(commands.find(name), std::string::npos) << "tests/reliability/inputs/" << name << " is in no row";
  }
}

}  // namespace
