// SPDX-License-Identifier: Apache-2.0
// How far `lt` and `at` are from `cycle` (the timing reference) on the
// standard scenes with the default config: the simulated time of the run
// within 2 % at `at` and within 10 % at `lt` (accuracy bounds, not speed).
// The 70,000-triangle sphere is run with 10,000 triangles
// (scene.model_params.sphere.triangles) to keep the test to a few seconds at
// `at` and `cycle`; it is bound by the same stage (the clipper). Two more
// cases pipeline every unit, so that the rasterizer and the CPU bound (the
// teapot) or the CPU's bus accesses alone (the sphere).
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "vp_runner.h"

namespace gfx::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Scene {
  std::string name, config, args;
};

json run_at(const Scene& s, const std::string& level) {
  const fs::path dir = scratch_dir("accuracy_" + s.name + "_" + level);
  const VpResult r = run_vp(fmt::format("run '{}' {} --set platform.fidelity={} --out '{}'", repo_path(s.config),
                                        s.args, level, (dir / "o").string()),
                            dir);
  EXPECT_EQ(r.status, 0) << r.err;
  return r.status == 0 ? json::parse(slurp(dir / "o" / "stats.json")) : json();
}

void PrintTo(const Scene& s, std::ostream* os) { *os << s.name; }

class TimingAccuracy : public ::testing::TestWithParam<Scene> {};

TEST_P(TimingAccuracy, AtWithinTwoAndLtWithinTenPercentOfCycle) {
  const json cycle = run_at(GetParam(), "cycle"), at = run_at(GetParam(), "at"), lt = run_at(GetParam(), "lt");
  ASSERT_FALSE(cycle.is_null() || at.is_null() || lt.is_null());
  const double ref = cycle.at("sim_time_ns").get<double>();
  ASSERT_GT(ref, 0.0);
  const double at_err = 100.0 * (at.at("sim_time_ns").get<double>() - ref) / ref;
  const double lt_err = 100.0 * (lt.at("sim_time_ns").get<double>() - ref) / ref;
  EXPECT_LE(std::fabs(at_err), 2.0) << "at " << at_err << " % off cycle";
  EXPECT_LE(std::fabs(lt_err), 10.0) << "lt " << lt_err << " % off cycle";
  // The same work at every level.
  EXPECT_EQ(lt.at("pixels_written"), cycle.at("pixels_written"));
  EXPECT_EQ(at.at("lines_drawn"), cycle.at("lines_drawn"));
}

INSTANTIATE_TEST_SUITE_P(
    StandardScenes, TimingAccuracy,
    ::testing::Values(Scene{"cube", "configs/scenes/cube.yaml", ""}, Scene{"teapot", "configs/scenes/teapot.yaml", ""},
                      Scene{"bunny", "configs/scenes/bunny.yaml", ""},
                      Scene{"sphere10k", "configs/scenes/sphere70k.yaml",
                            "--set scene.model_params.sphere.triangles=10000"},
                      // Every unit pipelined: the rasterizer bounds and the CPU's writes,
                      // held during the frame clear, starve it afterwards.
                      Scene{"teapot_pipelined", "configs/scenes/teapot.yaml",
                            "--set ip.world.ii_cycles=1 --set ip.view.ii_cycles=1 --set ip.clipper.ii_cycles=1 "
                            "--set ip.projection.ii_cycles=1 --set ip.screen.ii_cycles=1"},
                      // Every unit pipelined on a mesh: the CPU's bus accesses (2 bus cycles
                      // each) bound the frame, so every vertex write's crossing into the
                      // input's clock counts (it was 2.8 % at `lt` and `at` while only
                      // `cycle` charged it).
                      Scene{"sphere10k_cpu_bound", "configs/scenes/sphere70k.yaml",
                            "--set scene.model_params.sphere.triangles=10000 --set platform.cpu.bus_cycles_per_access=2 "
                            "--set ip.world.ii_cycles=1 --set ip.view.ii_cycles=1 --set ip.clipper.ii_cycles=1 "
                            "--set ip.projection.ii_cycles=1 --set ip.screen.ii_cycles=1"}),
    [](const ::testing::TestParamInfo<Scene>& i) { return i.param.name; });

// The teapot's frame clear fills the FIFOs: at `lt` too the clipper (the
// bound) now waits for room downstream, as it does at `cycle`.
TEST(TimingAccuracyLt, TheFrameClearBackPressuresTheClipper) {
  const json lt = run_at(Scene{"teapot_stall", "configs/scenes/teapot.yaml", ""}, "lt");
  ASSERT_FALSE(lt.is_null());
  for (const json& s : lt.at("stages"))
    if (s.at("name") == "clipper") {
      // Two frames, each a clear of 38,400 ZBT words, less what the FIFOs
      // after the clipper hold.
      EXPECT_GT(s.at("stall_out_cycles").get<std::uint64_t>(), 60000u) << s.dump();
      EXPECT_LE(s.at("max_fifo_occupancy").get<std::uint64_t>(), 14u) << "bounded by almost_full";
    }
}

}  // namespace
}  // namespace gfx::test
