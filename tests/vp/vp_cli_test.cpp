// SPDX-License-Identifier: Apache-2.0
// `vp` as a user runs it: outputs, exit statuses, one-line errors.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "gfx/config/schema.h"
#include "vp_runner.h"

namespace {

namespace fs = std::filesystem;
using gfx::test::count_lines;
using gfx::test::VpResult;

std::string source(const std::string& rel) { return gfx::test::repo_path(rel); }
fs::path scratch(const std::string& name) { return gfx::test::scratch_dir("cli_" + name); }
std::string slurp(const fs::path& p) { return gfx::test::slurp(p); }
VpResult vp(const std::string& args, const fs::path& dir) { return gfx::test::run_vp(args, dir); }
int lines(const std::string& s) { return count_lines(s); }

TEST(VpRunner, TakesOutOnlyTheSanitizersStackNote) {
  const std::string note =
      "==42==WARNING: ASan is ignoring requested __asan_handle_no_return: stack type: default top: 0x0; bottom 0x7f; "
      "size: 0x1 (1)\nFalse positive error reports may follow\nFor details see "
      "https://github.com/google/sanitizers/issues/189\n";
  EXPECT_EQ(gfx::test::without_sanitizer_note(note + "vp: stopped\n"), "vp: stopped\n");
  EXPECT_EQ(gfx::test::without_sanitizer_note("vp: a\n" + note + "vp: b\n"), "vp: a\nvp: b\n");
  EXPECT_EQ(gfx::test::without_sanitizer_note("vp: stopped\n"), "vp: stopped\n");
  EXPECT_EQ(gfx::test::without_sanitizer_note("==1==ERROR: AddressSanitizer: heap-use-after-free\n"),
            "==1==ERROR: AddressSanitizer: heap-use-after-free\n");
}

TEST(VpCli, RunWritesOnePngPerFrameAndStats) {
  const fs::path dir = scratch("run");
  const VpResult r = vp(fmt::format("run '{}' --set scene.frames=2 --out '{}'", source("configs/scenes/cube.yaml"),
                                  (dir / "o").string()),
                      dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "o" / "frame_0000.png"));
  EXPECT_TRUE(fs::exists(dir / "o" / "frame_0001.png"));
  EXPECT_FALSE(fs::exists(dir / "o" / "frame_0002.png"));
  const auto j = nlohmann::json::parse(slurp(dir / "o" / "stats.json"));
  EXPECT_EQ(j.at("frames"), 2);
  EXPECT_EQ(j.at("fidelity"), "reference");
  EXPECT_EQ(j.at("number_format"), "float18");
  EXPECT_EQ(j.at("lines_in"), 24) << "the cube has 12 edges, two frames";
  EXPECT_EQ(j.at("vertices_in"), 48);
  EXPECT_EQ(j.at("lines_in").get<int>(), j.at("lines_drawn").get<int>() + j.at("lines_rejected").get<int>());
  for (const char* key : {"sim_time_ns", "wall_s", "lines_clipped", "pixels_written", "float_exceptions", "stages"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* flag : {"overflow", "underflow", "invalid", "div_by_zero"})
    EXPECT_TRUE(j.at("float_exceptions").contains(flag)) << flag;
  EXPECT_EQ(j.at("stages").size(), 8u);
  EXPECT_NE(r.out.find("stats.json"), std::string::npos) << "says where it wrote";
}

TEST(VpCli, NumberFormatOverrideReachesStats) {
  const fs::path dir = scratch("fmt");
  const VpResult r = vp(fmt::format("run '{}' --set platform.number_format=double --out '{}'",
                                  source("configs/scenes/cube.yaml"), (dir / "o").string()),
                      dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "o" / "stats.json")).at("number_format"), "double");
}

TEST(VpCli, MissingConfigIsBadInputOnOneLine) {
  const fs::path dir = scratch("missing");
  const VpResult r = vp("run /nonexistent/gfx.yaml", dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("/nonexistent/gfx.yaml"), std::string::npos) << r.err;
}

TEST(VpCli, UnknownKeyNamesFileLineAndKey) {
  const fs::path dir = scratch("unknown");
  const fs::path cfg = dir / "bad.yaml";
  std::ofstream(cfg) << "platform:\n  fidelity: reference\n  colour_depth: 18\n";
  const VpResult r = vp(fmt::format("run '{}' --out '{}'", cfg.string(), (dir / "o").string()), dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(fmt::format("{}:3", cfg.string())), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("platform.colour_depth"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "o" / "stats.json")) << "nothing written on bad input";
}

TEST(VpCli, BadSetOverrideIsBadInput) {
  const fs::path dir = scratch("set");
  const VpResult r = vp(fmt::format("run '{}' --set platform.fidelity=fast --out '{}'",
                                  source("configs/scenes/cube.yaml"), (dir / "o").string()),
                      dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("platform.fidelity"), std::string::npos) << r.err;
}

TEST(VpCli, BadCommandLineIsExitTwo) {
  const fs::path dir = scratch("cli");
  EXPECT_EQ(vp("", dir).status, 2);
  EXPECT_EQ(vp("frobnicate", dir).status, 2);
  EXPECT_EQ(vp("run", dir).status, 2);
  EXPECT_EQ(vp("--help", dir).status, 0);
}

TEST(VpCli, VersionIsTheOneInStats) {
  const fs::path dir = scratch("version");
  const VpResult v = vp("--version", dir);
  ASSERT_EQ(v.status, 0) << v.err;
  ASSERT_EQ(v.out.rfind("vp ", 0), 0u) << v.out;
  const VpResult r = vp(fmt::format("run '{}' --out '{}'", source("configs/scenes/cube.yaml"), (dir / "o").string()), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string version = nlohmann::json::parse(slurp(dir / "o" / "stats.json")).at("version");
  EXPECT_EQ(v.out.substr(3, version.size() + 1), version + " ") << v.out;
}

// vp keys lists the schema: every key and every list item key, one line each.
TEST(VpCli, KeysListsEverySchemaKey) {
  const fs::path dir = scratch("keys");
  const VpResult r = vp("keys", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  std::set<std::string> listed;
  std::istringstream in(r.out);
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) listed.insert(line.substr(0, line.find(' ')));
  std::set<std::string> schema;
  for (const auto& k : gfx::config::schema()) schema.insert(k.path);
  for (const auto& l : gfx::config::list_schema()) {
    schema.insert(l.path);
    for (const auto& k : l.items) schema.insert(l.path + "[]." + k.path);
  }
  EXPECT_EQ(listed, schema);
  EXPECT_NE(r.out.find("platform.fidelity"), std::string::npos);
  EXPECT_NE(r.out.find("one of reference, lt, at, cycle"), std::string::npos) << "the values a key takes";
}

TEST(VpCli, KeysPatternSelects) {
  const fs::path dir = scratch("keys_pattern");
  const VpResult stars = vp("keys 'ip.*.fifo_depth'", dir);
  ASSERT_EQ(stars.status, 0) << stars.err;
  EXPECT_EQ(lines(stars.out), 1 + 8) << stars.out;
  const VpResult section = vp("keys ip.clipper", dir);
  EXPECT_EQ(lines(section.out), 1 + 5) << section.out;  // clock, latency, ii, fifo_depth, almost_full
  const std::size_t at = section.out.find("ip.clipper.ii_cycles ");
  ASSERT_NE(at, std::string::npos) << section.out;
  const std::string row = section.out.substr(at, section.out.find('\n', at) - at);
  EXPECT_NE(row.find(" 30 "), std::string::npos) << "the default: " << row;
  const VpResult none = vp("keys frobnicate", dir);
  EXPECT_EQ(none.status, 2);
  EXPECT_EQ(lines(none.err), 1);
}

// Every command's --help has an example and says where the keys are listed.
TEST(VpCli, EveryHelpHasAnExampleAndPointsToTheKeys) {
  const fs::path dir = scratch("help");
  for (const char* cmd : {"run", "keys", "tradeoff", "sweep", "bench", "reproduce-thesis", "unit-bench"}) {
    const VpResult r = vp(fmt::format("{} --help", cmd), dir);
    EXPECT_EQ(r.status, 0) << cmd;
    EXPECT_NE(r.out.find("Example"), std::string::npos) << cmd << ":\n" << r.out;
    EXPECT_NE(r.out.find("vp keys"), std::string::npos) << cmd << ":\n" << r.out;
  }
  const VpResult top = vp("--help", dir);
  for (const char* cmd : {"run", "keys", "tradeoff", "sweep", "bench", "reproduce-thesis", "unit-bench"})
    EXPECT_NE(top.out.find(std::string("  ") + cmd + " "), std::string::npos) << cmd << " is not listed:\n" << top.out;
}

}  // namespace
