// SPDX-License-Identifier: Apache-2.0
// What `vp run` leaves in its output folder: config.yaml reproduces the run,
// a rerun removes only the frames vp wrote before, and the explorer's fields
// of stats.json agree with the rest of it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "vp_runner.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using gfx::test::repo_path;
using gfx::test::run_vp;
using gfx::test::slurp;

json stats_in(const fs::path& dir) { return json::parse(slurp(dir / "stats.json")); }

TEST(RunOutput, ConfigYamlReproducesTheRun) {
  const fs::path dir = gfx::test::scratch_dir("run_output_config");
  // An OBJ model relative to its config, overrides, and a list-valued key.
  const auto first = run_vp(fmt::format("run '{}' --set platform.fidelity=lt --set scene.frames=2 "
                                        "--set ip.clipper.ii_cycles=3 --set 'scene.background=[10, 20, 30]' --out '{}'",
                                        repo_path("configs/scenes/teapot.yaml"), (dir / "a").string()),
                            dir);
  ASSERT_EQ(first.status, 0) << first.err;
  const std::string yaml = slurp(dir / "a" / "config.yaml");
  EXPECT_NE(yaml.find("model: " + fs::absolute(repo_path("configs/models/teapot.obj")).lexically_normal().string()),
            std::string::npos)
      << "the model as an absolute path:\n"
      << yaml;
  EXPECT_NE(yaml.find("--set ip.clipper.ii_cycles=3"), std::string::npos) << "the header names the overrides";

  // From another folder, with nothing but the file.
  const fs::path elsewhere = dir / "elsewhere";
  fs::create_directories(elsewhere);
  fs::copy_file(dir / "a" / "config.yaml", elsewhere / "copy.yaml");
  const auto again = run_vp(fmt::format("run '{}' --out '{}'", (elsewhere / "copy.yaml").string(), (dir / "b").string()), dir);
  ASSERT_EQ(again.status, 0) << again.err;
  json a = stats_in(dir / "a"), b = stats_in(dir / "b");
  EXPECT_EQ(b.at("overrides"), json::array());
  for (const char* varies : {"wall_s", "config", "overrides"}) {
    a.erase(varies);
    b.erase(varies);
  }
  EXPECT_EQ(a, b);
  for (const char* frame : {"frame_0000.png", "frame_0001.png"})
    EXPECT_EQ(slurp(dir / "a" / frame), slurp(dir / "b" / frame)) << frame;
  EXPECT_EQ(slurp(dir / "a" / "config.yaml").substr(yaml.find("platform:")),
            slurp(dir / "b" / "config.yaml").substr(slurp(dir / "b" / "config.yaml").find("platform:")))
      << "the effective config of the rerun is the same";
}

TEST(RunOutput, ARerunRemovesOnlyTheFramesVpWrote) {
  const fs::path dir = gfx::test::scratch_dir("run_output_rerun");
  const fs::path out = dir / "o";
  const std::string cube = repo_path("configs/scenes/cube.yaml");
  ASSERT_EQ(run_vp(fmt::format("run '{}' --set scene.frames=4 --set display.mode=timed --set platform.fidelity=lt "
                               "--out '{}'",
                               cube, out.string()),
                   dir)
                .status,
            0);
  ASSERT_TRUE(fs::exists(out / "frame_0003.png"));
  ASSERT_TRUE(fs::exists(out / "scanout_0001.png"));
  for (const char* mine : {"notes.txt", "frame_best.png", "frame_0001.png.bak", "scanout_1.png"})
    std::ofstream(out / mine) << "the user's\n";
  const auto r = run_vp(fmt::format("run '{}' --out '{}'", cube, out.string()), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "frame_0000.png"));
  for (const char* gone : {"frame_0001.png", "frame_0002.png", "frame_0003.png", "scanout_0000.png", "scanout_0001.png"})
    EXPECT_FALSE(fs::exists(out / gone)) << gone << " of the earlier run is still there";
  for (const char* mine : {"notes.txt", "frame_best.png", "frame_0001.png.bak", "scanout_1.png"})
    EXPECT_EQ(slurp(out / mine), "the user's\n") << mine << " is not vp's to remove";
}

TEST(RunOutput, ExplorerFieldsAgreeWithTheRest) {
  const fs::path dir = gfx::test::scratch_dir("run_output_fields");
  const auto r = run_vp(fmt::format("run '{}' --set platform.fidelity=at --set scene.frames=3 --out '{}'",
                                    repo_path("configs/scenes/bunny.yaml"), (dir / "o").string()),
                        dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json s = stats_in(dir / "o");
  const auto ps = s.at("sim_time_ps").get<std::uint64_t>();
  EXPECT_TRUE(s.at("sim_time_ps").is_number_unsigned());
  EXPECT_DOUBLE_EQ(s.at("sim_time_ns").get<double>(), static_cast<double>(ps) / 1000.0);
  ASSERT_EQ(s.at("frame_times_ns").size(), 3u);
  double sum = 0;
  for (const json& t : s.at("frame_times_ns")) {
    EXPECT_GT(t.get<double>(), 0.0);
    sum += t.get<double>();
  }
  EXPECT_LE(sum, s.at("sim_time_ns").get<double>());
  EXPECT_GT(sum, 0.99 * s.at("sim_time_ns").get<double>()) << "the frames are most of the run";
  EXPECT_DOUBLE_EQ(s.at("frames_per_s").get<double>(), 3.0 / (static_cast<double>(ps) * 1e-12));
  // The bunny at the thesis's timing is bound by the clipper (30 cycles a
  // vertex, not pipelined): its busy time is the most and most of the run.
  EXPECT_EQ(s.at("bounding_stage"), "clipper");
  double clipper_busy_pct = 0;
  for (const json& st : s.at("stages")) {
    EXPECT_DOUBLE_EQ(st.at("clock_mhz").get<double>(), 169.578) << st.at("name");
    if (st.at("name") == "clipper")
      clipper_busy_pct = 100.0 * st.at("busy_cycles").get<double>() /
                         (s.at("sim_time_ns").get<double>() * st.at("clock_mhz").get<double>() / 1000.0);
  }
  EXPECT_NEAR(s.at("bounding_stage_busy_pct").get<double>(), clipper_busy_pct, 1e-9);
  EXPECT_GT(clipper_busy_pct, 80.0);
  EXPECT_EQ(s.at("version").get<std::string>().empty(), false);
  EXPECT_EQ(s.at("config"), repo_path("configs/scenes/bunny.yaml"));
  EXPECT_EQ(s.at("overrides"), json::array({"platform.fidelity=at", "scene.frames=3"}));
}

TEST(RunOutput, TheClockOfEachStageIsItsDomains) {
  const fs::path dir = gfx::test::scratch_dir("run_output_clocks");
  const auto r = run_vp(fmt::format("run '{}' --set platform.fidelity=lt --out '{}'",
                                    repo_path("configs/thesis_virtex5.yaml"), (dir / "o").string()),
                        dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json s = stats_in(dir / "o");  // kept: a range-for over a temporary's member dangles
  for (const json& st : s.at("stages")) {
    const std::string n = st.at("name");
    const double want = n == "clipper" ? 176.0 : n == "rasterizer" ? 170.0 : (n == "input" || n == "float_to_int") ? 169.578 : 309.0;
    EXPECT_DOUBLE_EQ(st.at("clock_mhz").get<double>(), want) << n;
  }
}

}  // namespace
