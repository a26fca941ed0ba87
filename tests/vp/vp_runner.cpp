#include "vp_runner.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iterator>

#include <fmt/format.h>

namespace gfx::test {

namespace fs = std::filesystem;

std::string repo_path(const std::string& rel) { return std::string(GFX_SOURCE_DIR) + "/" + rel; }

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

VpResult run_vp(const std::string& args, const fs::path& dir) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = fmt::format("'{}' {} >'{}' 2>'{}' </dev/null", VP_BINARY, args, out.string(), err.string());
  const int raw = std::system(cmd.c_str());
  VpResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace gfx::test
