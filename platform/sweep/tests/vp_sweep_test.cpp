// SPDX-License-Identifier: Apache-2.0
// `vp sweep` end to end, on tiny sweeps of the cube scene (reference and lt
// fidelity, 2-4 points): failing points are recorded and the others go on,
// resume, results.csv deterministic but for wall time, plots, and the GNU
// parallel path (--list | parallel, then --merge) giving the same CSV.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gfx/sweep/results.h"
#include "gfx/testing/source_dir.h"

namespace gfx::sweep {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kCube = gfx::testing::source_dir() + "/configs/scenes/cube.yaml";

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / fmt::format("gfx_vp_sweep_test_{}_{}", name, ::getpid());
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

struct Shell {
  int status = -1;
  std::string out, err;
};

// Runs a shell command line; VP stands for the vp binary.
Shell sh(const std::string& command, const fs::path& dir) {
  std::string cmd = command;
  for (std::size_t at; (at = cmd.find("VP ")) != std::string::npos;) cmd.replace(at, 2, std::string("'") + VP_BINARY + "'");
  const fs::path out = dir / "sh.out", err = dir / "sh.err";
  const int raw = std::system(fmt::format("( {} ) >'{}' 2>'{}' </dev/null", cmd, out.string(), err.string()).c_str());
  return Shell{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

using Rows = std::vector<std::vector<std::string>>;

Rows csv(const fs::path& p) { return parse_csv(slurp(p)); }

// The CSV without its wall-time column.
Rows without_wall_time(Rows rows) {
  if (rows.empty()) return rows;
  const auto it = std::find(rows[0].begin(), rows[0].end(), "point_wall_s");
  const auto col = it - rows[0].begin();
  for (auto& r : rows)
    if (col < static_cast<long>(r.size())) r.erase(r.begin() + col);
  return rows;
}

int column(const Rows& rows, const std::string& name) {
  const auto it = std::find(rows[0].begin(), rows[0].end(), name);
  return it == rows[0].end() ? -1 : static_cast<int>(it - rows[0].begin());
}

// Four points at lt: clipper pipelined or not x two number formats.
std::string four_point_sweep() {
  return "base: " + kCube + "\n"
         "set: {platform.fidelity: lt}\n"
         "grid:\n"
         "  ip.clipper.ii_cycles: [1, 30]\n"
         "  platform.number_format: [float18, double]\n"
         "metrics: [frames_per_s, sim_time_ns, stages.clipper.busy_cycles, bounding_stage, pixels_differing]\n";
}

TEST(VpSweep, FailingPointsAreRecordedAndTheOthersGoOn) {
  const fs::path dir = scratch("failing");
  // p000 runs; p001's model does not exist (vp run exits 2); p002 draws
  // 20,000 frames (minutes) and passes the 2 s limit; p003 runs.
  write(dir / "s.yaml", "base: " + kCube + "\n"
                        "zip:\n"
                        "  scene.model: [cube, missing.obj, cube, cube]\n"
                        "  scene.frames: [1, 1, 20000, 1]\n"
                        "metrics: [lines_drawn, pixels_written]\n"
                        "time_limit_s: 2\n");
  const Shell r = sh("cd '" + dir.string() + "' && VP sweep s.yaml --out out -j 2", dir);
  EXPECT_EQ(r.status, 1) << r.err;  // some point failed
  EXPECT_THAT(r.err, HasSubstr("p001 failed"));
  const Rows rows = csv(dir / "out" / "results.csv");
  ASSERT_EQ(rows.size(), 5u) << slurp(dir / "out" / "results.csv");
  const int status = column(rows, "status"), reason = column(rows, "reason"), drawn = column(rows, "lines_drawn");
  EXPECT_EQ(rows[1][status], "ok");
  EXPECT_EQ(rows[1][drawn], "12");
  EXPECT_EQ(rows[2][status], "failed");
  EXPECT_THAT(rows[2][reason], HasSubstr("exit status 2: "));
  EXPECT_THAT(rows[2][reason], HasSubstr("missing.obj"));
  EXPECT_EQ(rows[2][drawn], "");
  EXPECT_EQ(rows[3][status], "failed");
  EXPECT_EQ(rows[3][reason], "time limit of 2 s passed (killed)");
  EXPECT_EQ(rows[4][status], "ok");
  EXPECT_EQ(rows[4][0], "p003");
  EXPECT_EQ(rows[4][drawn], "12");
}

TEST(VpSweep, SameSweepSameCsvButWallTime) {
  const fs::path dir = scratch("determinism");
  write(dir / "s.yaml", four_point_sweep());
  const Shell a = sh("VP sweep '" + (dir / "s.yaml").string() + "' --out '" + (dir / "a").string() + "' -j 2", dir);
  ASSERT_EQ(a.status, 0) << a.err;
  const Shell b = sh("VP sweep '" + (dir / "s.yaml").string() + "' --out '" + (dir / "b").string() + "' -j 1", dir);
  ASSERT_EQ(b.status, 0) << b.err;
  const Rows ra = csv(dir / "a" / "results.csv"), rb = csv(dir / "b" / "results.csv");
  ASSERT_EQ(ra.size(), 5u);
  EXPECT_EQ(without_wall_time(ra), without_wall_time(rb));
  // The values are the platform's: a clipper with ii 30 is busy 30 cycles
  // per vertex (24 vertices), a pipelined one 1.
  const int busy = column(ra, "stages.clipper.busy_cycles"), key = column(ra, "ip.clipper.ii_cycles");
  for (std::size_t i = 1; i < ra.size(); ++i) EXPECT_EQ(ra[i][busy], ra[i][key] == "1" ? "24" : "720");
  EXPECT_EQ(ra[1][column(ra, "pixels_differing")], rb[1][column(rb, "pixels_differing")]);
  EXPECT_EQ(ra[2][column(ra, "pixels_differing")], "0");  // double at lt = reference in double
  EXPECT_FALSE(ra[1][column(ra, "frames_per_s")].empty());
  // One plot per metric and one of the wall time, as PNG.
  for (const char* m : {"frames_per_s", "sim_time_ns", "stages.clipper.busy_cycles", "bounding_stage",
                        "pixels_differing", "point_wall_s"}) {
    const std::string png = slurp(dir / "a" / "plots" / (std::string(m) + ".png"));
    EXPECT_EQ(png.substr(0, 4), "\x89PNG") << m;
  }
}

TEST(VpSweep, ResumeSkipsThePointsAlreadyOk) {
  const fs::path dir = scratch("resume");
  write(dir / "s.yaml", "base: " + kCube + "\n"
                        "grid:\n  scene.camera.fov_y_deg: [40, 50]\n"
                        "metrics: [pixels_written]\n");
  const std::string sweep = "VP sweep '" + (dir / "s.yaml").string() + "' --out '" + (dir / "out").string() + "'";
  ASSERT_EQ(sh(sweep, dir).status, 0);
  const fs::path results = dir / "out" / "results.csv";
  const Rows first = csv(results);
  ASSERT_EQ(first.size(), 3u);
  // Forget p000's run (only results.csv remembers it) and mark p001 failed.
  fs::remove_all(dir / "out" / "points" / "p000");
  std::string text = slurp(results);
  const std::size_t at = text.find(",ok,", text.find("p001"));
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 4, ",failed,");
  write(results, text);

  const Shell r = sh(sweep + " --resume", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("1 run, 1 resumed"));
  EXPECT_FALSE(fs::exists(dir / "out" / "points" / "p000"));  // skipped
  EXPECT_TRUE(fs::exists(dir / "out" / "points" / "p001" / "result.json"));  // run again
  const Rows second = csv(results);
  EXPECT_EQ(second[1], first[1]);  // p000's row kept as it was, wall time included
  EXPECT_EQ(without_wall_time(second), without_wall_time(first));
}

TEST(VpSweep, GnuParallelThenMergeGivesTheSameCsv) {
  const fs::path dir = scratch("parallel");
  write(dir / "s.yaml", four_point_sweep());
  const std::string sweep = "VP sweep '" + (dir / "s.yaml").string() + "'";
  const Shell list = sh(sweep + " --list --out '" + (dir / "remote").string() + "'", dir);
  ASSERT_EQ(list.status, 0) << list.err;
  EXPECT_EQ(std::count(list.out.begin(), list.out.end(), '\n'), 4);
  EXPECT_THAT(list.out, HasSubstr(" sweep "));
  EXPECT_THAT(list.out, HasSubstr(" --point p003 --out "));
  write(dir / "points.txt", list.out);

  const Shell par = sh("parallel --will-cite -j2 < '" + (dir / "points.txt").string() + "'", dir);
  ASSERT_EQ(par.status, 0) << par.out << par.err;
  const Shell merged = sh(sweep + " --merge '" + (dir / "remote").string() + "' --out '" + (dir / "merged").string() + "'", dir);
  ASSERT_EQ(merged.status, 0) << merged.err;
  EXPECT_TRUE(fs::exists(dir / "merged" / "plots" / "frames_per_s.png"));

  const Shell local = sh(sweep + " --out '" + (dir / "local").string() + "'", dir);
  ASSERT_EQ(local.status, 0) << local.err;
  const Rows a = csv(dir / "merged" / "results.csv"), b = csv(dir / "local" / "results.csv");
  ASSERT_EQ(a.size(), 5u);
  EXPECT_EQ(without_wall_time(a), without_wall_time(b));

  // A point nobody ran is in the merged CSV as missing, and the exit status says so.
  fs::remove(dir / "remote" / "points" / "p002" / "result.json");
  const Shell partial = sh(sweep + " --merge '" + (dir / "remote").string() + "'", dir);
  EXPECT_EQ(partial.status, 1);
  const Rows c = csv(dir / "remote" / "results.csv");
  ASSERT_EQ(c.size(), 5u);
  EXPECT_EQ(c[3][column(c, "status")], "missing");
}

// Ctrl-C (here SIGINT from outside) stops the sweep: the points done are in
// results.csv, it says how to go on, and --resume runs the rest.
TEST(VpSweep, AnInterruptSaysResumeAndResumeFinishes) {
  const fs::path dir = scratch("interrupt");
  std::string clocks;
  for (int i = 0; i < 40; ++i) clocks += (i ? ", " : "") + std::to_string(100 + i);
  write(dir / "s.yaml", "base: " + kCube + "\nset: {platform.fidelity: lt}\nmetrics: [frames_per_s]\ngrid:\n"
                        "  platform.clocks.sys_mhz: [" + clocks + "]\n");
  const std::string out = (dir / "out").string();
  // Started in the background; interrupted once the first point is in.
  const Shell r = sh("VP sweep '" + (dir / "s.yaml").string() + "' -j 1 --out '" + out + "' & pid=$!; "
                     "i=0; until grep -q ',ok,' '" + out + "/results.csv' 2>/dev/null || [ $i -ge 6000 ]; do sleep 0.01; i=$((i+1)); done; "
                     "kill -INT $pid; wait $pid; echo \"exit $?\"",
                     dir);
  EXPECT_THAT(r.out, HasSubstr("exit 130"));
  EXPECT_THAT(r.err, HasSubstr("vp sweep: interrupted (Ctrl-C) with "));
  EXPECT_THAT(r.err, HasSubstr("--resume"));
  const Rows done = csv(dir / "out" / "results.csv");
  const int status = column(done, "status");
  std::size_t ok = 0;
  for (std::size_t i = 1; i < done.size(); ++i) ok += done[i][status] == "ok";
  EXPECT_GE(ok, 1u);
  EXPECT_LT(ok, 40u);
  for (std::size_t i = 1; i < done.size(); ++i) EXPECT_NE(done[i][status], "failed") << "an interrupted point is not a failure";

  const Shell resumed = sh("VP sweep '" + (dir / "s.yaml").string() + "' -j 2 --resume --out '" + out + "'", dir);
  EXPECT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_THAT(resumed.out, HasSubstr(fmt::format("{} run, {} resumed", 40 - ok, ok)));
}

TEST(VpSweep, BadInputExitsTwoWithOneLine) {
  const fs::path dir = scratch("bad");
  write(dir / "s.yaml", "base: " + kCube + "\nmetrics: [frames_per_s]\ngrid:\n  ip.clipper.ii_cycles: [1, many]\n");
  const Shell r = sh("VP sweep '" + (dir / "s.yaml").string() + "' --out '" + (dir / "out").string() + "'", dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr((dir / "s.yaml").string() + ":4: ip.clipper.ii_cycles: expected an integer"));
  EXPECT_FALSE(fs::exists(dir / "out"));

  write(dir / "ok.yaml", "base: " + kCube + "\nmetrics: [frames_per_s]\n");
  const Shell p = sh("VP sweep '" + (dir / "ok.yaml").string() + "' --point p007", dir);
  EXPECT_EQ(p.status, 2);
  EXPECT_THAT(p.err, HasSubstr("no such point"));
}

}  // namespace
}  // namespace gfx::sweep
