// SPDX-License-Identifier: Apache-2.0
// Elaboration follows the scene (platform.elaborate, gfx/program/
// elaboration_plan.h): stats.json's modules_elaborated lists exactly the
// units the scene needs (2D-only, parallel, geometry inside the volume,
// mixed 2D/3D, default), and the frames are bit-identical with every unit elaborated
// (platform.elaborate=all), at every level.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "gfx/output/png.h"
#include "vp_runner.h"

namespace gfx::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Modules = std::vector<std::string>;

struct VpRun {
  json stats;
  fs::path dir;
};

VpRun run_scene(const std::string& scene, const std::string& fidelity, const std::string& elaborate, const std::string& extra = "") {
  const fs::path dir = scratch_dir(fmt::format("elab_{}_{}_{}", scene, fidelity, elaborate));
  const VpResult r = run_vp(fmt::format("run '{}' --set platform.fidelity={} --set platform.elaborate={} {} --out '{}'",
                                        repo_path("configs/scenes/" + scene + ".yaml"), fidelity, elaborate, extra,
                                        (dir / "o").string()),
                            dir);
  EXPECT_EQ(r.status, 0) << r.err;
  return VpRun{json::parse(slurp(dir / "o" / "stats.json")), dir / "o"};
}

Modules stage_names(const json& s) {
  Modules m;
  for (const auto& st : s.at("stages")) m.push_back(st.at("name").get<std::string>());
  return m;
}

void expect_same_frames(const VpRun& a, const VpRun& b, const std::string& what) {
  const int frames = a.stats.at("frames").get<int>();
  ASSERT_GT(frames, 0);
  ASSERT_EQ(b.stats.at("frames").get<int>(), frames);
  for (int k = 0; k < frames; ++k)
    EXPECT_TRUE(output::read_png((a.dir / output::frame_file_name(k)).string()).rgb ==
                output::read_png((b.dir / output::frame_file_name(k)).string()).rgb)
        << what << " frame " << k;
  for (const char* k : {"vertices_in", "lines_in", "lines_drawn", "lines_rejected", "lines_clipped", "pixels_written",
                        "lines_rejected_by_reason"})
    EXPECT_EQ(a.stats.at(k), b.stats.at(k)) << what << " " << k;
}

const Modules kFull = {"cpu",          "register_bank", "input",      "world", "view", "clipper", "projection",
                       "screen",       "float_to_int",  "rasterizer", "zbt"};

struct Case {
  std::string scene, elaborate;
  Modules modules;  // at lt, at, cycle with display.mode frame
};

class Elaboration : public ::testing::TestWithParam<std::string> {};

TEST_P(Elaboration, ModulesFollowTheSceneAndFramesEqualFullElaboration) {
  const std::string fidelity = GetParam();
  const std::vector<Case> cases = {
      {"cube", "scene", kFull},
      {"mixed_2d_3d", "scene", kFull},  // 3D and 2D in one frame: every unit, bypassed in 2D mode
      {"lines_2d", "scene", {"cpu", "register_bank", "input", "clipper", "float_to_int", "rasterizer", "zbt"}},
      {"cube_parallel",
       "scene",
       {"cpu", "register_bank", "input", "world", "view", "clipper", "screen", "float_to_int", "rasterizer", "zbt"}},
      {"cube",
       "minimal",
       {"cpu", "register_bank", "input", "world", "view", "projection", "screen", "float_to_int", "rasterizer", "zbt"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.scene + " " + c.elaborate + " " + fidelity);
    const VpRun part = run_scene(c.scene, fidelity, c.elaborate);
    const VpRun full = run_scene(c.scene, fidelity, "all");
    EXPECT_EQ(part.stats.at("modules_elaborated").get<Modules>(), c.modules);
    EXPECT_EQ(full.stats.at("modules_elaborated").get<Modules>(), kFull);
    // stages: the pipeline units elaborated, nothing else
    Modules units(c.modules.begin() + 2, c.modules.end() - 1);
    EXPECT_EQ(stage_names(part.stats), units);
    expect_same_frames(part, full, c.scene + " " + c.elaborate + " vs all");
    // The reference follows the same plan.
    const VpRun ref = run_scene(c.scene, "reference", c.elaborate);
    EXPECT_EQ(ref.stats.at("modules_elaborated").get<Modules>(), units);
    expect_same_frames(part, ref, c.scene + " vs reference");
  }
}

INSTANTIATE_TEST_SUITE_P(Levels, Elaboration, ::testing::Values("lt", "at", "cycle"));

// The 2D scene: every line counted; some clipped at the frame edge, the two
// outside rejected; a timed display adds the DVI.
TEST(Elaboration, TwoDLinesAreCountedAndTimedDisplayAddsTheDvi) {
  const VpRun r = run_scene("lines_2d", "at", "scene", "--set display.mode=timed");
  const json& s = r.stats;
  EXPECT_EQ(s.at("lines_in").get<int>() * 2, s.at("vertices_in").get<int>());
  EXPECT_EQ(s.at("lines_in").get<int>(), s.at("lines_drawn").get<int>() + s.at("lines_rejected").get<int>());
  EXPECT_EQ(s.at("lines_rejected").get<int>(), 2 * s.at("frames").get<int>());
  EXPECT_GT(s.at("lines_clipped").get<int>(), 0);
  EXPECT_EQ(s.at("modules_elaborated").get<Modules>().back(), "dvi");
  EXPECT_EQ(s.at("display_mode"), "timed");
}

}  // namespace
}  // namespace gfx::test
