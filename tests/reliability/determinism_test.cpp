// SPDX-License-Identifier: Apache-2.0
// Determinism: two runs of one config give byte-identical frames and the same
// stats.json apart from wall_s, at every fidelity level (reference, lt, at,
// cycle), in float18 and in float32. Each run is its own `vp` process writing
// to a folder of a different name (so heap layout and addresses differ
// between the runs); the scene (the teapot, 3,040 lines over two frames)
// animates, clips and rejects lines, so every stage has work.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "vp_runner.h"

namespace {

namespace fs = std::filesystem;

const char* const kScene =
    "--set scene.frames=2 --set 'scene.animation.rotate_deg_per_frame=[10, 25, 0]' "
    "--set 'scene.camera.eye=[0.3, 0.2, 2.2]'";

std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// stats.json without the one field that measures the host, not the model.
nlohmann::json stats_without_wall_time(const fs::path& dir) {
  nlohmann::json j = nlohmann::json::parse(gfx::test::slurp(dir / "stats.json"));
  j.erase("wall_s");
  return j;
}

struct Case {
  std::string level, number_format;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.level << "/" << c.number_format; }

class Determinism : public ::testing::TestWithParam<Case> {};

TEST_P(Determinism, TwoRunsGiveTheSameFramesAndStats) {
  const std::string level = GetParam().level, format = GetParam().number_format;
  const fs::path dir = gfx::test::scratch_dir("determinism_" + level + "_" + format);
  const fs::path first = dir / "a", second = dir / "second_run_with_a_longer_name";
  for (const fs::path& out : {first, second}) {
    const std::string args =
        fmt::format("run '{}' --set platform.fidelity={} --set platform.number_format={} {} --out '{}'",
                    gfx::test::repo_path("configs/scenes/teapot.yaml"), level, format, kScene, out.string());
    const gfx::test::VpResult r = gfx::test::run_vp(args, dir);
    ASSERT_EQ(r.status, 0) << r.err;
  }

  const std::vector<std::string> files = files_in(first);
  ASSERT_EQ(files, files_in(second));
  ASSERT_EQ(std::count_if(files.begin(), files.end(), [](const std::string& f) { return f.rfind("frame_", 0) == 0; }),
            2);
  for (const std::string& f : files) {
    if (f == "stats.json") continue;
    EXPECT_EQ(gfx::test::slurp(first / f), gfx::test::slurp(second / f)) << f << " differs between two runs";
  }

  const nlohmann::json a = stats_without_wall_time(first), b = stats_without_wall_time(second);
  EXPECT_EQ(a.at("fidelity"), level);
  EXPECT_EQ(a.at("number_format"), format);
  EXPECT_GT(a.at("lines_clipped").get<long long>(), 0) << "the scene should clip";
  EXPECT_GT(a.at("lines_rejected").get<long long>(), 0) << "the scene should reject lines";
  EXPECT_EQ(a, b) << "stats.json differs between two runs (apart from wall_s):\n"
                  << nlohmann::json::diff(a, b).dump(1);
}

std::vector<Case> cases() {
  std::vector<Case> v;
  for (const char* level : {"reference", "lt", "at", "cycle"})
    for (const char* format : {"float18", "float32"}) v.push_back({level, format});
  return v;
}

INSTANTIATE_TEST_SUITE_P(EveryFidelity, Determinism, ::testing::ValuesIn(cases()),
                         [](const auto& info) { return info.param.level + "_" + info.param.number_format; });

}  // namespace
