// SPDX-License-Identifier: Apache-2.0
// Numerical extremes end to end: a scene program whose vertices
// sit at the float18 extremes (near 65528, near 2^-14, below it), behind the
// eye, on the eye, on lines crossing the eye plane, NaN and +-infinity, and
// frames whose world matrix makes w = 0, w = -1, w = NaN or scales by 65528,
// with the near plane at 1e-4 (z_min below float18's smallest normal). It is
// run at every fidelity level in every number format, in the perspective
// and the homogeneous clip volumes:
// - reference in this process; lt, at and cycle each in a forked child (one
//   SystemC elaboration per process) running the example firmware
//   (draw_scene.c) through the HAL on the CPU model, against the register
//   bank and the accelerator; a child that does not finish in time is a hang;
// - every line in is drawn or rejected, every rejection counted under a
//   reason of clip_status.h, NaN and infinity lines among them;
// - no pixel lands outside the frame (the reference frame buffer counts
//   writes outside it); the platform's captured frames and pixel counts
//   equal the reference's in the same format, frame by frame.
// And the same from a scene config through `vp run` (scenes/eye_inside_cube.yaml:
// the eye inside the cube, the near plane at 1e-4), every level and format.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "gfx/clipper/clip_status.h"
#include "gfx/config/config.h"
#include "gfx/output/stats.h"
#include "gfx/program/scene_program.h"
#include "gfx/reference/reference_pipeline.h"
#include "gfx/scene/mesh.h"
#include "gfx/top/platform.h"
#include "vp_runner.h"

// libsystemc refers to sc_main; the simulations here start from the tests.
extern "C" int sc_main(int, char*[]) { return 1; }

namespace {

namespace fs = std::filesystem;
using gfx::program::ClipKind;
using gfx::program::FloatRows;
using gfx::program::SceneProgram;
using Frames = std::vector<std::vector<std::uint32_t>>;  // RGB 6:6:6, row-major

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr int kWidth = 64, kHeight = 48;

FloatRows identity() {
  FloatRows m{};
  for (int i = 0; i < 4; ++i) m[i][i] = 1.0f;
  return m;
}

gfx::config::Config config_for(const std::string& level, const std::string& format) {
  gfx::config::Config c;
  c.platform.resolution.width = kWidth;
  c.platform.resolution.height = kHeight;
  c.scene.camera.near = 1e-4;  // z_min = -1e-5: below float18's smallest normal 2^-14
  c.scene.camera.far = 10.0;
  c.scene.frames = 1;
  if (level != "reference") {
    for (gfx::config::Fidelity f : {gfx::config::Fidelity::lt, gfx::config::Fidelity::at, gfx::config::Fidelity::cycle})
      if (gfx::config::fidelity_name(f) == level) c.platform.fidelity = f;
  }
  EXPECT_TRUE(gfx::numeric::parse_format(format, c.platform.number_format)) << format;
  return c;
}

// The vertices and lines. World and view are set per frame; positions are
// where the clipper sees them when both are the identity (the canonical
// perspective volume: -1 <= z <= z_min, |x|, |y| <= -z; the eye at 0).
SceneProgram extreme_program(const gfx::config::Config& cfg, ClipKind clip) {
  SceneProgram p = gfx::program::build_program(cfg, gfx::scene::make_cube());
  const float tiny = std::ldexp(1.0f, -14);  // float18's smallest normal
  p.objects.at(0).positions = {
      {0.0f, 0.0f, -0.5f},          // 0 inside
      {0.2f, 0.1f, -0.7f},          // 1 inside
      {0.0f, 0.0f, 0.5f},           // 2 behind the eye
      {-0.3f, 0.2f, 0.3f},          // 3 behind the eye
      {65528.0f, 0.0f, -0.5f},      // 4 near float18's largest
      {65504.0f, -65504.0f, -65504.0f},  // 5
      {tiny, tiny, -tiny},          // 6 near 2^-14
      {1e-6f, -1e-6f, -1e-6f},      // 7 below float18's normals
      {kNaN, 0.0f, -0.5f},          // 8
      {kInf, 0.0f, -0.5f},          // 9
      {0.0f, -kInf, -0.5f},         // 10
      {1e30f, 0.0f, -0.5f},         // 11 beyond float18 (infinite there), finite in float32
      {0.0f, 0.0f, 0.0f},           // 12 the eye
      {1e-30f, 0.0f, -1e-30f},      // 13 underflows in every format but double
      {0.05f, -0.05f, -1e-5f},      // 14 on the near plane
  };
  p.objects.at(0).edges = {{0, 1}, {0, 2}, {2, 3}, {0, 4}, {4, 5}, {5, 1}, {6, 7}, {6, 0}, {8, 0}, {9, 1},
             {10, 0}, {11, 0}, {12, 0}, {12, 2}, {13, 0}, {3, 12}, {1, 11}, {4, 9}, {14, 0}, {14, 3}};
  const gfx::program::FrameSetup base = p.frames.at(0);
  p.frames.clear();
  p.clip = clip;
  auto frame = [&](FloatRows world) {
    gfx::program::FrameSetup f = base;
    f.objects.at(0).world = world;
    f.view = identity();
    if (clip == ClipKind::homogeneous) f.projection = identity();  // the divide by w maps the volume to parallel
    p.frames.push_back(f);
  };
  FloatRows m = identity();
  frame(m);  // w = 1
  m[3] = {0.0f, 0.0f, -1.0f, 0.0f};
  frame(m);  // w = -z: clip space of a perspective camera (the homogeneous volume's case)
  m[3] = {0.0f, 0.0f, 0.0f, 0.0f};
  frame(m);  // w = 0
  m[3] = {0.0f, 0.0f, 0.0f, -1.0f};
  frame(m);  // w = -1
  m[3] = {0.0f, 0.0f, 0.0f, kNaN};
  frame(m);  // w = NaN
  m = identity();
  for (int i = 0; i < 3; ++i) m[i][i] = 65528.0f;
  frame(m);  // everything scaled by 65528: overflows float18
  return p;
}

struct RunResult {
  gfx::output::RunStats stats;
  nlohmann::json stats_json;
  Frames frames;
  std::uint64_t writes_outside_frame = 0;
};

RunResult run_reference(const SceneProgram& p, gfx::numeric::Format format) {
  RunResult r;
  r.stats = gfx::reference::run_reference(p, format, [&](int, const gfx::frame_buffer::FrameBuffer& fb) {
    std::vector<std::uint32_t> px;
    for (int y = 0; y < fb.height(); ++y)
      for (int x = 0; x < fb.width(); ++x) px.push_back(fb.read_pixel(x, y));
    r.frames.push_back(px);
    r.writes_outside_frame = fb.out_of_range_writes();  // cumulative over the frames
  });
  r.stats_json = gfx::output::to_json(r.stats);
  return r;
}

// The platform in a child process; its stats and frames come back as JSON.
RunResult run_platform_in_child(const gfx::config::Config& cfg, const SceneProgram& p, const fs::path& result) {
  fs::remove(result);
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    int status = 3;
    try {
      nlohmann::json frames = nlohmann::json::array();
      const gfx::output::RunStats s =
          gfx::top::run_platform(cfg, p, gfx::top::PlatformOptions{},
                                 [&](int, const gfx::top::DrawnFrame& f) { frames.push_back(f.rgb666); })
              .stats;
      std::ofstream(result) << nlohmann::json{{"stats", gfx::output::to_json(s)}, {"frames", frames}}.dump();
      status = 0;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "child: %s\n", e.what());
    }
    std::fflush(nullptr);
    _exit(status);
  }
  RunResult r;
  if (pid < 0) {
    ADD_FAILURE() << "fork failed";
    return r;
  }
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      ADD_FAILURE() << "the platform did not finish in 120 s: a hang";
      return r;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
      << "the platform's child " << (WIFSIGNALED(status) ? "died of signal " + std::to_string(WTERMSIG(status))
                                                        : "exited " + std::to_string(WEXITSTATUS(status)));
  if (!fs::exists(result)) return r;
  std::ifstream in(result);
  const nlohmann::json j = nlohmann::json::parse(in);
  r.stats_json = j.at("stats");
  r.frames = j.at("frames").get<Frames>();
  return r;
}

struct Case {
  std::string level, format;
  ClipKind clip;
};

std::string clip_name(ClipKind k) { return k == ClipKind::perspective ? "perspective" : "homogeneous"; }

class Extremes : public ::testing::TestWithParam<Case> {};

TEST_P(Extremes, NoHangNoCrashEveryLineCountedNothingOutsideTheFrame) {
  const Case c = GetParam();
  const gfx::config::Config cfg = config_for(c.level, c.format);
  const SceneProgram p = extreme_program(cfg, c.clip);
  ASSERT_LT(p.z_min, 0.0f);
  ASSERT_GT(p.z_min, -std::ldexp(1.0f, -14)) << "the near plane should be below float18's normals";

  const RunResult ref = run_reference(p, cfg.platform.number_format);
  EXPECT_EQ(ref.writes_outside_frame, 0u);
  const RunResult run = c.level == "reference"
                      ? ref
                      : run_platform_in_child(cfg, p,
                                              fs::path(::testing::TempDir()) /
                                                  fmt::format("extremes_{}_{}_{}_{}.json", c.level, c.format,
                                                              clip_name(c.clip), getpid()));
  const nlohmann::json& s = run.stats_json;
  ASSERT_TRUE(s.is_object()) << "no stats";

  // Conservation: every line in is drawn or rejected under a reason.
  const std::uint64_t lines = p.edges() * p.frames.size();
  EXPECT_EQ(s.at("lines_in").get<std::uint64_t>(), lines);
  EXPECT_EQ(s.at("vertices_in").get<std::uint64_t>(), 2 * lines);
  const auto drawn = s.at("lines_drawn").get<std::uint64_t>(), rejected = s.at("lines_rejected").get<std::uint64_t>();
  EXPECT_EQ(drawn + rejected, lines);
  EXPECT_LE(s.at("lines_clipped").get<std::uint64_t>(), drawn);
  std::set<std::string> reasons;
  for (gfx::clipper::ClipStatus st : gfx::clipper::kAllClipStatuses)
    if (!gfx::clipper::is_drawn(st)) reasons.insert(std::string(gfx::clipper::reason_name(st)));
  std::uint64_t by_reason = 0;
  for (const auto& [reason, n] : s.at("lines_rejected_by_reason").items()) {
    EXPECT_TRUE(reasons.count(reason)) << "unknown reason " << reason;
    by_reason += n.get<std::uint64_t>();
  }
  EXPECT_EQ(by_reason, rejected);
  // The NaN and infinity lines of every frame, and the whole NaN-w frame.
  EXPECT_GE(s.at("lines_rejected_by_reason").value("rejected_non_finite", std::uint64_t{0}),
            4 * (p.frames.size() - 1) + p.edges());
  EXPECT_GT(drawn, 0u);

  // Frames: as many as programmed, each the reference's, inside the frame.
  ASSERT_EQ(run.frames.size(), p.frames.size());
  for (std::size_t k = 0; k < run.frames.size(); ++k) {
    ASSERT_EQ(run.frames[k].size(), static_cast<std::size_t>(kWidth * kHeight)) << "frame " << k;
    EXPECT_TRUE(run.frames[k] == ref.frames[k]) << "frame " << k << " differs from reference in " << c.format;
  }
  EXPECT_EQ(s.at("pixels_written"), ref.stats_json.at("pixels_written"));
  EXPECT_EQ(s.at("lines_rejected_by_reason"), ref.stats_json.at("lines_rejected_by_reason"));
  EXPECT_EQ(s.at("lines_clipped"), ref.stats_json.at("lines_clipped"));
}

std::vector<Case> cases() {
  std::vector<Case> v;
  for (ClipKind clip : {ClipKind::perspective, ClipKind::homogeneous})
    for (const char* format : {"float18", "float32", "double"})
      for (const char* level : {"reference", "lt", "at", "cycle"}) v.push_back({level, format, clip});
  return v;
}

INSTANTIATE_TEST_SUITE_P(EveryLevelAndFormat, Extremes, ::testing::ValuesIn(cases()), [](const auto& info) {
  return info.param.level + "_" + info.param.format + "_" + clip_name(info.param.clip);
});


// The same limits from a scene config through `vp run`: the eye inside the
// cube, the near plane at 1e-4; every level and format finishes, conserves
// lines and gives, per format, the reference level's frames.
class EyeInsideTheMesh : public ::testing::TestWithParam<std::string> {};

TEST_P(EyeInsideTheMesh, EveryLevelDrawsTheReferenceFrames) {
  const std::string format = GetParam();
  const fs::path dir = gfx::test::scratch_dir("eye_inside_" + format);
  std::string reference_frames;
  for (const char* level : {"reference", "lt", "at", "cycle"}) {
    SCOPED_TRACE(level);
    const fs::path out = dir / level;
    const gfx::test::VpResult r = gfx::test::run_vp(
        fmt::format("run '{}' --set platform.fidelity={} --set platform.number_format={} --out '{}'",
                    gfx::test::repo_path("tests/reliability/scenes/eye_inside_cube.yaml"), level, format,
                    out.string()),
        dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json s = nlohmann::json::parse(gfx::test::slurp(out / "stats.json"));
    const auto lines = s.at("lines_in").get<std::uint64_t>();
    EXPECT_EQ(lines, 3u * 12u);
    EXPECT_EQ(s.at("lines_drawn").get<std::uint64_t>() + s.at("lines_rejected").get<std::uint64_t>(), lines);
    std::uint64_t by_reason = 0;
    for (const auto& [reason, n] : s.at("lines_rejected_by_reason").items()) by_reason += n.get<std::uint64_t>();
    EXPECT_EQ(by_reason, s.at("lines_rejected").get<std::uint64_t>());
    EXPECT_GT(s.at("lines_clipped").get<std::uint64_t>(), 0u) << "the eye is inside: lines should be clipped";
    std::string frames;
    for (int k = 0; k < 3; ++k) frames += gfx::test::slurp(out / fmt::format("frame_{:04d}.png", k));
    if (reference_frames.empty()) reference_frames = frames;
    EXPECT_TRUE(frames == reference_frames) << "frames differ from the reference level's";
  }
}

INSTANTIATE_TEST_SUITE_P(EveryFormat, EyeInsideTheMesh, ::testing::Values("float18", "float32", "double"));

}  // namespace
