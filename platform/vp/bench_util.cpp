// SPDX-License-Identifier: Apache-2.0
// `vp bench`'s helpers (bench_util.h).
#include "bench_util.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "commands.h"

namespace gfx::vp::bench_util {

namespace fs = std::filesystem;

std::string first_line(const std::string& s) {
  const auto nl = s.find('\n');
  return nl == std::string::npos ? s : s.substr(0, nl);
}

// A scene name (configs/scenes/NAME.yaml, looked up from the working
// directory, then beside the vp executable's source tree) or a config path.
std::optional<fs::path> find_scene(const std::string& s) {
  if (s.find('/') != std::string::npos || (s.size() > 5 && s.substr(s.size() - 5) == ".yaml")) {
    if (fs::exists(s)) return fs::path(s);
    return std::nullopt;
  }
  const fs::path exe_dir = fs::path(self_path()).parent_path();
  for (const fs::path& root : {fs::current_path(), exe_dir.parent_path(), exe_dir}) {
    const fs::path p = root / "configs" / "scenes" / (s + ".yaml");
    if (fs::exists(p)) return p;
  }
  return std::nullopt;
}

namespace {

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t\r\n");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

}  // namespace

std::string cpu_model() {
  if (std::FILE* p = popen("lscpu 2>/dev/null", "r")) {
    char line[512];
    std::string model;
    while (std::fgets(line, sizeof line, p))
      if (std::string l(line); l.rfind("Model name:", 0) == 0) model = trim(l.substr(11));
    pclose(p);
    if (!model.empty()) return model;
  }
  std::ifstream f("/proc/cpuinfo");
  for (std::string l; std::getline(f, l);)
    if (l.rfind("model name", 0) == 0 && l.find(':') != std::string::npos) return trim(l.substr(l.find(':') + 1));
  return "unknown";
}

std::string load_average() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return a + " " + b + " " + c;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

bool same_file(const fs::path& a, const fs::path& b) {
  std::ifstream x(a, std::ios::binary), y(b, std::ios::binary);
  if (!x || !y) return false;
  std::ostringstream sx, sy;
  sx << x.rdbuf();
  sy << y.rdbuf();
  return sx.str() == sy.str();
}

// One point: a scene at a level in a format, and its repeats.
std::string sig3(double v) {
  if (v == 0) return "0";
  const double a = std::fabs(v);
  if (a >= 100) return fmt::format("{:.0f}", v);
  if (a >= 10) return fmt::format("{:.1f}", v);
  if (a >= 1) return fmt::format("{:.2f}", v);
  if (a >= 0.001) return fmt::format("{:.3g}", v);
  return fmt::format("{:.2e}", v);
}

std::string sig3_opt(const std::optional<double>& v) { return v ? sig3(*v) : std::string("n/a"); }

}  // namespace gfx::vp::bench_util
