// SPDX-License-Identifier: Apache-2.0
// Integration: the whole platform (CPU running the firmware through the HAL,
// register bank, stage modules on TLM FIFOs or clocked drivers, ZBT) at
// fidelity lt, at and cycle, on
// the cube, teapot and bunny scenes, the cube in parallel projection and a
// 2D-only scene, in every number format. Its frames must
// equal the reference pipeline's bit for bit, and every run's books must
// balance. Each run is its own `vp` process: SystemC elaborates once.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <regex>
#include <sstream>

#include <string>
#include <vector>
#include <set>
#include <iterator>
#include <algorithm>
#include <tuple>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "gfx/output/png.h"
#include "vp_runner.h"

namespace gfx::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct VpRun {
  json stats;
  fs::path dir;
};

VpRun run_scene_vp(const std::string& scene, const std::string& fidelity, const std::string& format, const std::string& tag,
        const std::string& extra = "") {
  const fs::path dir = scratch_dir(fmt::format("platform_{}_{}_{}_{}", scene, fidelity, format, tag));
  const VpResult r = run_vp(fmt::format("run '{}' --set platform.fidelity={} --set platform.number_format={} {} --out '{}'",
                                        repo_path("configs/scenes/" + scene + ".yaml"), fidelity, format, extra,
                                        (dir / "o").string()),
                            dir);
  EXPECT_EQ(r.status, 0) << r.err;
  return VpRun{json::parse(slurp(dir / "o" / "stats.json")), dir / "o"};
}

std::uint64_t stage_field(const json& s, const std::string& stage, const std::string& field) {
  for (const auto& st : s.at("stages"))
    if (st.at("name") == stage) return st.at(field).get<std::uint64_t>();
  ADD_FAILURE() << "no stage " << stage;
  return 0;
}

void expect_conserved(const json& s, bool line_list = true) {
  const auto u = [&](const char* k) { return s.at(k).get<std::uint64_t>(); };
  if (line_list) {
    EXPECT_EQ(u("vertices_in"), 2 * u("lines_in")) << "line list";
  }
  EXPECT_EQ(u("lines_in"), u("lines_drawn") + u("lines_rejected"));
  std::uint64_t by_reason = 0;
  for (const auto& [reason, n] : s.at("lines_rejected_by_reason").items()) by_reason += n.get<std::uint64_t>();
  EXPECT_EQ(by_reason, u("lines_rejected"));
  EXPECT_EQ(stage_field(s, "input", "items_in"), u("vertices_in"));
  bool clipper = false;  // platform.elaborate: minimal may leave it out
  for (const auto& st : s.at("stages")) clipper = clipper || st.at("name") == "clipper";
  if (clipper) {
    EXPECT_EQ(stage_field(s, "clipper", "items_in"), u("vertices_in"));
    EXPECT_EQ(stage_field(s, "clipper", "items_out"), 2 * u("lines_drawn"));
  } else {
    EXPECT_EQ(u("lines_in"), u("lines_drawn"));
  }
  EXPECT_EQ(stage_field(s, "rasterizer", "items_in"), u("lines_drawn"));
  EXPECT_EQ(stage_field(s, "rasterizer", "items_out"), u("pixels_written"));
  EXPECT_EQ(s.at("vertices_unpaired"), 0);
}

class PlatformTest : public ::testing::TestWithParam<std::tuple<std::string, std::string, std::string>> {};

TEST_P(PlatformTest, FramesEqualReferenceAndBooksBalance) {
  const auto& [scene, fidelity, format] = GetParam();
  const VpRun ref = run_scene_vp(scene, "reference", format, fidelity);
  const VpRun timed = run_scene_vp(scene, fidelity, format, "timed");
  expect_conserved(timed.stats);
  EXPECT_GT(timed.stats.at("sim_time_ns").get<double>(), 0.0);
  for (const char* k : {"frames", "vertices_in", "lines_in", "lines_drawn", "lines_rejected", "lines_clipped",
                        "pixels_written", "lines_rejected_by_reason", "float_exceptions"})
    EXPECT_EQ(timed.stats.at(k), ref.stats.at(k)) << k;
  const int frames = ref.stats.at("frames").get<int>();
  ASSERT_GT(frames, 0);
  for (int k = 0; k < frames; ++k) {
    const output::RgbImage a = output::read_png((ref.dir / output::frame_file_name(k)).string());
    const output::RgbImage b = output::read_png((timed.dir / output::frame_file_name(k)).string());
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.height, b.height);
    EXPECT_TRUE(a.rgb == b.rgb) << scene << " frame " << k << " differs from reference";
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, PlatformTest,
                         ::testing::Combine(::testing::Values("cube", "teapot", "bunny", "cube_parallel", "lines_2d", "objects",
                                                              "mixed_2d_3d"),
                                            ::testing::Values("lt", "at", "cycle"),
                                            ::testing::Values("float18", "float32", "double")),
                         [](const auto& i) {
                           return std::get<0>(i.param) + "_" + std::get<1>(i.param) + "_" + std::get<2>(i.param);
                         });

// Several objects in a frame: the firmware drains the pipeline before each
// object after the first (two per frame here) to load its world matrix; a
// one-object scene never needs to.
TEST(PlatformTest, EachObjectAfterTheFirstCostsADrain) {
  for (const char* fidelity : {"lt", "at", "cycle"}) {
    const VpRun objects = run_scene_vp("objects", fidelity, "float18", "drain", "--set scene.frames=2");
    EXPECT_GE(objects.stats.at("drain_checks").get<int>(), 2 * 2) << fidelity;
    const VpRun one = run_scene_vp("teapot", fidelity, "float18", "drain");
    EXPECT_EQ(one.stats.at("drain_checks").get<int>(), 0) << fidelity;
  }
}

// scene.primitive: line_strip streams strips through the edge graph (every
// edge once, a STRIP_RESTART between strips): the same lines and pixels as
// the line list at every level, with fewer vertices sent.
TEST(PlatformTest, LineStripDrawsTheLineListsFramesWithFewerVertices) {
  for (const char* scene : {"teapot", "objects"}) {
    const std::string frames = "--set scene.frames=2";
    const VpRun list = run_scene_vp(scene, "reference", "float18", "list", frames);
    const VpRun strip_ref = run_scene_vp(scene, "reference", "float18", "strip", frames + " --set scene.primitive=line_strip");
    for (const VpRun* r : {&strip_ref}) {
      EXPECT_LT(r->stats.at("vertices_in").get<double>(), 0.75 * list.stats.at("vertices_in").get<double>()) << scene;
    }
    for (const char* fidelity : {"lt", "at", "cycle"}) {
      const VpRun t = run_scene_vp(scene, fidelity, "float18", "strip", frames + " --set scene.primitive=line_strip");
      expect_conserved(t.stats, false);
      EXPECT_EQ(t.stats.at("vertices_in"), strip_ref.stats.at("vertices_in")) << scene << " " << fidelity;
      EXPECT_GT(t.stats.at("strip_restarts").get<int>(), 0) << scene << " " << fidelity;
      for (const char* k : {"lines_in", "lines_drawn", "lines_rejected", "pixels_written", "lines_rejected_by_reason"})
        EXPECT_EQ(t.stats.at(k), list.stats.at(k)) << scene << " " << fidelity << " " << k;
      for (int k = 0; k < 2; ++k)
        EXPECT_TRUE(output::read_png((list.dir / output::frame_file_name(k)).string()).rgb ==
                    output::read_png((t.dir / output::frame_file_name(k)).string()).rgb)
            << scene << " " << fidelity << " frame " << k;
    }
  }
}

// ---- display modes ---------------------------------------------------------

output::RgbImage read_frame(const fs::path& dir, const std::string& name) { return output::read_png((dir / name).string()); }

std::vector<std::uint8_t> row_of(const output::RgbImage& img, int y) {
  const auto* p = img.rgb.data() + static_cast<std::size_t>(y) * img.width * 3;
  return std::vector<std::uint8_t>(p, p + static_cast<std::size_t>(img.width) * 3);
}

// display.mode timed, double-buffered: the display shows buffer 1 (black)
// while frame 0 is drawn, then each finished frame whole from the next
// vsync on, so scan-out k (k >= 1) is frame k - 1 as display.mode frame
// captures it; the frames themselves are unchanged.
TEST(DisplayTest, DoubleBufferedTimedScanOutShowsTheFramesOfFrameMode) {
  const std::string anim = "--set scene.frames=4 --set scene.animation.rotate_deg_per_frame=[0,20,0]";
  const VpRun frame = run_scene_vp("cube", "at", "float18", "dbframe", anim);
  for (const char* fidelity : {"lt", "at", "cycle"}) {
    const VpRun timed = run_scene_vp("cube", fidelity, "float18", "dbtimed", anim + " --set display.mode=timed");
    EXPECT_EQ(timed.stats.at("display_mode"), "timed");
    const int shown = timed.stats.at("dvi").at("frames").get<int>();
    ASSERT_GE(shown, 3) << fidelity;  // FRAME_START waits for the swap: frame k + 1 starts after vsync k + 1
    for (int k = 0; k < 4; ++k)
      EXPECT_TRUE(read_frame(frame.dir, output::frame_file_name(k)).rgb == read_frame(timed.dir, output::frame_file_name(k)).rgb)
          << fidelity << " frame " << k;
    const output::RgbImage first = read_frame(timed.dir, "scanout_0000.png");
    EXPECT_TRUE(std::all_of(first.rgb.begin(), first.rgb.end(), [](std::uint8_t v) { return v == 0; })) << fidelity;
    for (int k = 1; k < shown; ++k)
      EXPECT_TRUE(read_frame(timed.dir, fmt::format("scanout_{:04d}.png", k)).rgb ==
                  read_frame(frame.dir, output::frame_file_name(k - 1)).rgb)
          << fidelity << " scan-out " << k;
  }
}

// Single-buffered, the display scans out the buffer being drawn: an animated
// cube drawn ~90 times during one 60 Hz scan-out, so its rows come from
// different frames (and from the clears between them): no drawn frame is
// what the display showed.
TEST(DisplayTest, SingleBufferedTimedScanOutTears) {
  const int frames = 90;
  const std::string extra = fmt::format(
      "--set scene.frames={} --set scene.animation.rotate_deg_per_frame=[0,4,0] --set display.mode=timed "
      "--set display.double_buffer=false",
      frames);
  for (const char* fidelity : {"at", "cycle"}) {
    const VpRun r = run_scene_vp("cube", fidelity, "float18", "tear", extra);
    ASSERT_GE(r.stats.at("dvi").at("frames").get<int>(), 1) << fidelity;
    const output::RgbImage shown = read_frame(r.dir, "scanout_0000.png");
    std::vector<output::RgbImage> drawn;
    for (int k = 0; k < frames; ++k) drawn.push_back(read_frame(r.dir, output::frame_file_name(k)));
    for (int k = 0; k < frames; ++k) EXPECT_FALSE(drawn[k].rgb == shown.rgb) << fidelity << " frame " << k;
    // Each row with content is one drawn frame's row; no one frame has them all.
    const std::vector<std::uint8_t> background(static_cast<std::size_t>(shown.width) * 3, 0);
    std::set<int> all;
    for (int k = 0; k < frames; ++k) all.insert(k);
    int content_rows = 0;
    std::set<int> sources;
    for (int y = 0; y < shown.height; ++y) {
      const auto row = row_of(shown, y);
      if (row == background) continue;
      ++content_rows;
      std::set<int> match;
      for (int k = 0; k < frames; ++k)
        if (row_of(drawn[k], y) == row) match.insert(k);
      if (!match.empty()) sources.insert(*match.begin());
      std::set<int> both;
      std::set_intersection(all.begin(), all.end(), match.begin(), match.end(), std::inserter(both, both.begin()));
      all = both;
    }
    EXPECT_GE(content_rows, 2) << fidelity;
    EXPECT_TRUE(all.empty()) << fidelity << ": one drawn frame holds every row the display showed";
    EXPECT_FALSE(sources.empty()) << fidelity << ": the rows shown are drawn frames' rows";
  }
}

// display.mode off: no DVI elaborated, nothing scanned out, the same frames.
TEST(DisplayTest, OffElaboratesNoDvi) {
  const VpRun frame = run_scene_vp("teapot", "at", "float18", "dispframe");
  const VpRun off = run_scene_vp("teapot", "at", "float18", "dispoff", "--set display.mode=off");
  EXPECT_EQ(off.stats.at("display_mode"), "off");
  for (const auto& m : off.stats.at("modules_elaborated")) EXPECT_NE(m.get<std::string>(), "dvi");
  EXPECT_FALSE(fs::exists(off.dir / "scanout_0000.png"));
  for (int k = 0; k < 2; ++k)
    EXPECT_TRUE(read_frame(frame.dir, output::frame_file_name(k)).rgb == read_frame(off.dir, output::frame_file_name(k)).rgb);
}

// A camera inside the cube: lines clipped and rejected, several frames with
// double buffering, same books and pixels at every level.
TEST(PlatformTest, ClippedAnimatedSceneMatchesReference) {
  const std::string extra =
      "--set scene.camera.eye=[0.3,0.2,0.9] --set scene.camera.near=0.05 --set scene.transform.scale=1.5 "
      "--set scene.frames=3 --set scene.animation.rotate_deg_per_frame=[0,20,0]";
  const VpRun ref = run_scene_vp("cube", "reference", "float18", "clip", extra);
  EXPECT_GT(ref.stats.at("lines_clipped").get<int>(), 0);
  EXPECT_GT(ref.stats.at("lines_rejected").get<int>(), 0);
  for (const char* fidelity : {"lt", "at", "cycle"}) {
    const VpRun t = run_scene_vp("cube", fidelity, "float18", "clip", extra);
    expect_conserved(t.stats);
    EXPECT_EQ(t.stats.at("lines_rejected_by_reason"), ref.stats.at("lines_rejected_by_reason")) << fidelity;
    for (int k = 0; k < 3; ++k)
      EXPECT_TRUE(output::read_png((ref.dir / output::frame_file_name(k)).string()).rgb ==
                  output::read_png((t.dir / output::frame_file_name(k)).string()).rgb)
          << fidelity << " frame " << k;
  }
}

// Time is modelled: the clipper (30 cycles a vertex, not pipelined) bounds
// the bunny. Pipelining it moves the bound to the matrix units (26 cycles a
// vertex): the frame shortens by about 26/30. Pipelining those too leaves the
// CPU's streaming and the rasterizer: the frame more than halves.
TEST(PlatformTest, InitiationIntervalsMoveTheBottleneck) {
  const std::string units = "--set ip.world.ii_cycles=1 --set ip.view.ii_cycles=1 "
                            "--set ip.projection.ii_cycles=1 --set ip.screen.ii_cycles=1";
  for (const char* fidelity : {"lt", "at", "cycle"}) {
    const auto sim = [&](const char* tag, const std::string& extra) {
      return run_scene_vp("bunny", fidelity, "float18", tag, extra).stats.at("sim_time_ns").get<double>();
    };
    const double thesis = sim("ii30", "");
    const double clipper_pipelined = sim("clip1", "--set ip.clipper.ii_cycles=1");
    const double all_pipelined = sim("all1", "--set ip.clipper.ii_cycles=1 " + units);
    EXPECT_LT(clipper_pipelined, 0.95 * thesis) << fidelity;
    EXPECT_GT(clipper_pipelined, 0.80 * thesis) << fidelity << ": the matrix units should bound it next";
    EXPECT_LT(all_pipelined, 0.6 * thesis) << fidelity;
  }
}

// vp run at lt (its progress line observes the register accesses): the
// vertex writes still take the posted-write path, so the CPU syncs its
// quantum keeper only at its interrupt waits and its end and runs ahead of
// simulated time by more than the run loop's 1 ms slice; the slices it
// skips make SystemC say nothing (no "no activity" warning).
TEST(PlatformTest, LooselyTimedCpuRunsAheadQuietly) {
  const fs::path dir = scratch_dir("lt_ahead");
  const VpResult r = run_vp(fmt::format("run '{}' --set platform.fidelity=lt --out '{}'",
                                        repo_path("configs/scenes/bunny.yaml"), (dir / "o").string()),
                            dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find("SystemC"), std::string::npos) << r.err;
  const json s = json::parse(slurp(dir / "o" / "stats.json"));
  EXPECT_GT(s.at("sim_time_ps").get<std::uint64_t>(), 2'000'000'000u) << "more than one slice of 1 ms";
  EXPECT_GT(s.at("cpu").at("writes").get<std::uint64_t>(), 40'000u);
  EXPECT_LE(s.at("cpu").at("syncs").get<std::uint64_t>(), 10u) << "the vertex writes are posted, not transported";
}

TEST(PlatformTest, LogRegsPrintsOneLinePerAccess) {
  const fs::path dir = scratch_dir("logregs");
  const VpResult r = run_vp(fmt::format("run '{}' --set platform.fidelity=lt --log-regs --out '{}'",
                                        repo_path("configs/scenes/cube.yaml"), (dir / "o").string()),
                            dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json s = json::parse(slurp(dir / "o" / "stats.json"));
  const std::uint64_t accesses =
      s.at("cpu").at("reads").get<std::uint64_t>() + s.at("cpu").at("writes").get<std::uint64_t>();
  const std::string log = r.err + r.out;
  std::uint64_t vertex_w = 0;
  for (std::size_t p = 0; (p = log.find("VERTEX_W", p)) != std::string::npos; ++p) ++vertex_w;
  EXPECT_EQ(vertex_w, s.at("vertices_in").get<std::uint64_t>()) << "one line per VERTEX_W write";
  EXPECT_GE(static_cast<std::uint64_t>(count_lines(r.err)), accesses);
}

// --log-regs: one time unit (ns with three decimals) on every line, the
// float registers decoded beside their hex.
TEST(PlatformTest, LogRegsInNanosecondsWithFloatsDecoded) {
  const fs::path dir = scratch_dir("logregs_ns");
  const VpResult r = run_vp(fmt::format("run '{}' --set platform.fidelity=at --log-regs --out '{}'",
                                        repo_path("configs/scenes/cube.yaml"), (dir / "o").string()),
                            dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::regex access(R"(^ *[0-9]+\.[0-9]{3} ns [WR] ([A-Z_0-9]+) +0x([0-9a-f]{8})( \((.*)\))?$)");
  std::istringstream in(r.err);
  std::size_t lines = 0, floats = 0;
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (!std::regex_match(line, m, access)) continue;
    ++lines;
    const std::string reg = m[1];
    const bool is_float = reg.rfind("VERTEX_", 0) == 0 || reg.rfind("MATRIX_DATA", 0) == 0 || reg == "CLIP_ZMIN";
    EXPECT_EQ(m[3].matched, is_float) << line;
    if (!m[3].matched) continue;
    ++floats;
    const std::uint32_t bits = static_cast<std::uint32_t>(std::stoul(m[2].str(), nullptr, 16));
    float f;
    std::memcpy(&f, &bits, sizeof f);
    if (std::isfinite(f)) {
      EXPECT_EQ(std::stof(m[4].str()), f) << line;
    }
  }
  const json s = json::parse(slurp(dir / "o" / "stats.json"));
  EXPECT_EQ(lines, s.at("cpu").at("reads").get<std::size_t>() + s.at("cpu").at("writes").get<std::size_t>())
      << "every access in ns: " << r.err.substr(0, 2000);
  EXPECT_GE(floats, 4 * s.at("vertices_in").get<std::size_t>()) << "x, y, z, w of every vertex";
}

// --log LEVEL and --log MODULE=LEVEL: the cycle engine's counts at debug,
// SystemC's info reports at info, both hidden by default.
TEST(PlatformTest, LogLevelsPerModule) {
  auto run = [](const std::string& name, const std::string& args) {
    const fs::path dir = scratch_dir("log_" + name);
    return run_vp(fmt::format("run '{}' --set platform.fidelity=cycle {} --out '{}'",
                              repo_path("configs/scenes/cube.yaml"), args, (dir / "o").string()),
                  dir);
  };
  const VpResult quiet = run("quiet", "");
  ASSERT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find("cycle: "), std::string::npos) << quiet.err;
  EXPECT_EQ(quiet.err.find("SystemC"), std::string::npos) << quiet.err;
  const VpResult cycle = run("cycle", "--log cycle=debug");
  ASSERT_EQ(cycle.status, 0) << cycle.err;
  EXPECT_TRUE(std::regex_search(cycle.err, std::regex("cycle: [1-9][0-9]* activations, [0-9]+ passes, [0-9]+ evaluations")))
      << cycle.err;
  EXPECT_EQ(cycle.err.find("SystemC"), std::string::npos) << "only module cycle: " << cycle.err;
  const VpResult all = run("all", "--log info --log cycle=off");
  ASSERT_EQ(all.status, 0) << all.err;
  EXPECT_NE(all.err.find("SystemC: Info"), std::string::npos) << "SystemC's info at level info: " << all.err;
  EXPECT_EQ(all.err.find("cycle: "), std::string::npos) << "the later --log wins: " << all.err;
  EXPECT_EQ(all.err.find(" ns W "), std::string::npos) << "register accesses are debug: " << all.err;
}

}  // namespace
}  // namespace gfx::test
