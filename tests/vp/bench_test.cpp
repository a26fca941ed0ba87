// SPDX-License-Identifier: Apache-2.0
// `vp bench`: its frames/s is the wall clock's, and says so (bench.json's
// wall_frames_per_s and bench.md's "frames per wall s" column), beside the
// simulated time. One small point keeps it fast.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "vp_runner.h"

namespace gfx::test {
namespace {

using nlohmann::json;

TEST(VpBench, FramesPerSecondIsNamedWallClock) {
  const auto dir = scratch_dir("bench_wall_fps");
  const VpResult r = run_vp(fmt::format("bench --scenes cube --levels lt --formats float32 --isas host --repeat 1 "
                                        "--out '{}'",
                                        (dir / "b").string()),
                            dir);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const json b = json::parse(slurp(dir / "b" / "bench.json"));
  const json& p = b.at("results").at(0);
  EXPECT_FALSE(p.contains("frames_per_s")) << "a bare frames_per_s reads as simulated (stats.json's)";
  const double wall_fps = p.at("wall_frames_per_s").get<double>();
  EXPECT_NEAR(wall_fps, p.at("frames").get<double>() / p.at("wall_s").get<double>(), 1e-9 * wall_fps);
  const std::string md = slurp(dir / "b" / "bench.md");
  EXPECT_NE(md.find("| frames per wall s |"), std::string::npos) << md;
  EXPECT_EQ(md.find("| frames/s |"), std::string::npos) << md;
}

}  // namespace
}  // namespace gfx::test
