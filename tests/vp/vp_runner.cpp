// SPDX-License-Identifier: Apache-2.0
#include "vp_runner.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iterator>

#include <fmt/format.h>
#include "gfx/testing/source_dir.h"

namespace gfx::test {

namespace fs = std::filesystem;

std::string repo_path(const std::string& rel) { return gfx::testing::source_dir() + "/" + rel; }

fs::path scratch_dir(const std::string& name) {
  fs::path p = fs::temp_directory_path() / fmt::format("gfx_test_{}_{}", name, ::getpid());
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

// AddressSanitizer's note about SystemC's coroutines, which switch stacks
// without telling it: "==PID==WARNING: ASan is ignoring requested
// __asan_handle_no_return: ..." and two lines more. The sanitizer build prints
// it once when an exception is thrown after a SystemC process ran; it is not a
// report (every report aborts the process) and not vp's output, so it is taken
// out of what the tests read. Nothing else is touched.
std::string without_sanitizer_note(std::string err) {
  const std::string head = "WARNING: ASan is ignoring requested __asan_handle_no_return";
  const std::string tail = "For details see https://github.com/google/sanitizers/issues/189\n";
  const auto h = err.find(head);
  if (h == std::string::npos) return err;
  const auto line_start = err.rfind('\n', h);
  const auto begin = line_start == std::string::npos ? 0 : line_start + 1;
  const auto t = err.find(tail, h);
  if (t == std::string::npos) return err;
  err.erase(begin, t + tail.size() - begin);
  return err;
}

VpResult run_vp(const std::string& args, const fs::path& dir) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = fmt::format("'{}' {} >'{}' 2>'{}' </dev/null", VP_BINARY, args, out.string(), err.string());
  const int raw = std::system(cmd.c_str());
  VpResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(out);
  r.err = without_sanitizer_note(slurp(err));
  return r;
}

int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace gfx::test
