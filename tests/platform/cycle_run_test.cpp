// SPDX-License-Identifier: Apache-2.0
// Fidelity cycle end to end (each run its own `vp` process): the idle skip
// changes nothing but the wall time; --vcd writes a VCD that a waveform
// viewer can read; --trace writes Chrome trace-event JSON whose busy time
// adds up to stats.json; both are refused where they cannot be made; and
// `vp unit-bench` measures one unit alone from its configured clock and
// cycles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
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

const std::vector<std::string> kStages = {"input",      "world",  "view",         "clipper",
                                          "projection", "screen", "float_to_int", "rasterizer"};

struct VpRunResult {
  VpResult r;
  fs::path out;
  json stats;
};

VpRunResult vp_run(const std::string& tag, const std::string& config, const std::string& args) {
  const fs::path dir = scratch_dir("cycle_" + tag);
  VpRunResult run;
  run.out = dir / "o";
  run.r = run_vp(fmt::format("run '{}' {} --out '{}'", repo_path(config), args, run.out.string()), dir);
  if (run.r.status == 0) run.stats = json::parse(slurp(run.out / "stats.json"));
  return run;
}

// --- idle skip --------------------------------------------------------------

void expect_same_run(const VpRunResult& a, const VpRunResult& b) {
  ASSERT_EQ(a.r.status, 0) << a.r.err;
  ASSERT_EQ(b.r.status, 0) << b.r.err;
  json sa = a.stats, sb = b.stats;
  for (const char* varies : {"wall_s", "config", "overrides"}) {  // how it was run, not what it did
    sa.erase(varies);
    sb.erase(varies);
  }
  EXPECT_EQ(sa, sb) << "stats.json differs:\n" << json::diff(sa, sb).dump(1);
  const int frames = sa.at("frames").get<int>();
  ASSERT_GT(frames, 0);
  for (int k = 0; k < frames; ++k)
    EXPECT_TRUE(output::read_png((a.out / output::frame_file_name(k)).string()).rgb ==
                output::read_png((b.out / output::frame_file_name(k)).string()).rgb)
        << "frame " << k;
}

TEST(CycleRun, IdleSkipChangesNothingButWallTime) {
  const std::string base = "--set platform.fidelity=cycle --set platform.cycle_skip_idle=";
  const VpRunResult skip = vp_run("bunny_skip", "configs/scenes/bunny.yaml", base + "true");
  const VpRunResult every = vp_run("bunny_every", "configs/scenes/bunny.yaml", base + "false");
  expect_same_run(skip, every);
  EXPECT_GT(skip.stats.at("cycle").at("cpu_write_stall_cycles").get<std::uint64_t>(), 0u) << "the CPU waits for pix_ready";
}

// Several clock domains (matrix 309, clipper 176, raster 170, sys and ZBT
// 169.578 MHz), the DVI scanning out, two frames double-buffered.
TEST(CycleRun, IdleSkipIsExactAcrossClockDomainsAndTimedDisplay) {
  const std::string base =
      "--set platform.fidelity=cycle --set scene.model=cube --set scene.frames=2 --set display.mode=timed "
      "--set platform.number_format=float32 --set platform.cycle_skip_idle=";
  const VpRunResult skip = vp_run("thesis_skip", "configs/thesis_virtex5.yaml", base + "true");
  const VpRunResult every = vp_run("thesis_every", "configs/thesis_virtex5.yaml", base + "false");
  expect_same_run(skip, every);
  EXPECT_GT(skip.stats.at("zbt").at("reads").get<std::uint64_t>(), 0u) << "the DVI reads the ZBT";
}

// --- VCD --------------------------------------------------------------------

struct Vcd {
  std::string timescale;
  std::map<std::string, std::string> id_of;           // scope.name -> identifier
  std::map<std::string, std::vector<std::string>> values;  // identifier -> values in time order
  std::map<std::string, std::vector<std::pair<std::uint64_t, std::string>>> changes;  // identifier -> (time, value)
  std::vector<std::uint64_t> times;
  bool definitions_end = false;
};

Vcd parse_vcd(const std::string& text) {
  Vcd v;
  std::istringstream in(text);
  std::vector<std::string> scope;
  std::string tok;
  while (in >> tok) {
    if (tok == "$timescale") {
      std::string t;
      while (in >> t && t != "$end") v.timescale += t;
    } else if (tok == "$scope") {
      std::string kind, name, end;
      in >> kind >> name >> end;
      scope.push_back(name);
    } else if (tok == "$upscope") {
      std::string end;
      in >> end;
      if (!scope.empty()) scope.pop_back();
    } else if (tok == "$var") {
      std::string type, width, id, name, t;
      in >> type >> width >> id >> name;
      while (in >> t && t != "$end") {
      }
      std::string full;
      for (std::size_t k = 1; k < scope.size(); ++k) full += scope[k] + ".";  // below the top scope
      v.id_of[full + name] = id;
    } else if (tok == "$enddefinitions") {
      v.definitions_end = true;
    } else if (tok[0] == '$') {
      if (tok != "$dumpvars" && tok != "$end")
        while (in >> tok && tok != "$end") {
        }
    } else if (tok[0] == '#') {
      v.times.push_back(std::stoull(tok.substr(1)));
    } else if (tok[0] == 'b' || tok[0] == 'r') {
      std::string id;
      in >> id;
      v.values[id].push_back(tok.substr(1));
      v.changes[id].emplace_back(v.times.empty() ? 0 : v.times.back(), tok.substr(1));
    } else {
      v.values[tok.substr(1)].push_back(tok.substr(0, 1));
      v.changes[tok.substr(1)].emplace_back(v.times.empty() ? 0 : v.times.back(), tok.substr(0, 1));
    }
  }
  return v;
}

std::set<std::string> distinct(const std::vector<std::string>& v) { return {v.begin(), v.end()}; }

TEST(CycleRun, VcdHasTheHandshakesFifoLevelsAndZbtGrants) {
  const fs::path dir = scratch_dir("cycle_vcd");
  const fs::path vcd = dir / "cube.vcd";
  const VpResult r = run_vp(fmt::format("run '{}' --set platform.fidelity=cycle --vcd '{}' --out '{}'",
                                        repo_path("configs/scenes/cube.yaml"), vcd.string(), (dir / "o").string()),
                            dir);
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_TRUE(fs::exists(vcd));
  const Vcd v = parse_vcd(slurp(vcd));
  EXPECT_EQ(v.timescale, "1ps");
  EXPECT_TRUE(v.definitions_end);
  for (const std::string& s : kStages)
    for (const char* sig : {"fifo_level", "in_ready", "out_valid", "busy", "stall_out"})
      EXPECT_TRUE(v.id_of.count(s + "." + sig)) << s << "." << sig << " has no $var";
  for (const char* sig : {"cpu.pix_valid", "zbt.granted", "zbt.rasterizer_accesses", "zbt.clear_accesses"})
    EXPECT_TRUE(v.id_of.count(sig)) << sig;
  ASSERT_GT(v.times.size(), 10u);
  for (std::size_t k = 1; k < v.times.size(); ++k) ASSERT_LT(v.times[k - 1], v.times[k]) << "time goes forward";
  // Signals that must toggle on the cube: the clipper works and stops, the
  // CPU's writes come and go, the ZBT is granted and free, a FIFO fills.
  for (const char* sig : {"clipper.busy", "world.out_valid", "cpu.pix_valid", "zbt.granted"}) {
    ASSERT_TRUE(v.id_of.count(sig)) << sig;
    const auto it = v.values.find(v.id_of.at(sig));
    ASSERT_NE(it, v.values.end()) << sig << " never has a value";
    EXPECT_EQ(distinct(it->second), (std::set<std::string>{"0", "1"})) << sig << " does not toggle";
    EXPECT_GE(it->second.size(), 3u) << sig;
  }
  EXPECT_GT(v.values.at(v.id_of.at("world.fifo_level")).size(), 2u);
}

// Time (ps) a 1-bit signal is 1, up to `end`.
std::uint64_t time_high(const Vcd& v, const std::string& signal, std::uint64_t end) {
  const auto& c = v.changes.at(v.id_of.at(signal));
  std::uint64_t high = 0, since = 0;
  bool on = false;
  for (const auto& [t, value] : c) {
    if (on && value == "0") high += t - since;
    if (!on && value == "1") since = t;
    on = value == "1";
  }
  return on ? high + end - since : high;
}

// `busy` is high while a stage works on a token and not while it is frozen
// by back-pressure, so its time adds up to stats.json's busy_cycles (the
// clipper and projection of this scene read 200 % more before, frozen
// in the middle of their initiation interval).
TEST(CycleRun, VcdBusyIsStatsBusyAndEachDomainHasAClock) {
  const fs::path dir = scratch_dir("cycle_vcd_busy");
  const fs::path vcd = dir / "sphere.vcd";
  const VpResult r = run_vp(fmt::format("run '{}' --set platform.fidelity=cycle --set scene.model=sphere "
                                        "--set scene.model_params.sphere.triangles=200 --set ip.clipper.clock=clipper "
                                        "--vcd '{}' --out '{}'",
                                        repo_path("configs/scenes/cube.yaml"), vcd.string(), (dir / "o").string()),
                            dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.find("Info"), std::string::npos) << "SystemC's info reports stay out of the output: " << r.out;
  EXPECT_EQ(r.err.find("Info"), std::string::npos) << r.err;
  const json stats = json::parse(slurp(dir / "o" / "stats.json"));
  const Vcd v = parse_vcd(slurp(vcd));
  const std::uint64_t end = stats.at("sim_time_ps");
  std::uint64_t stalled = 0;
  for (const json& st : stats.at("stages")) {
    const std::string name = st.at("name");
    const double period_ps = 1e6 / st.at("clock_mhz").get<double>();
    const double vcd_busy = static_cast<double>(time_high(v, name + ".busy", end)) / period_ps;
    const double busy = st.at("busy_cycles").get<double>();
    EXPECT_NEAR(vcd_busy, busy, 0.005 * busy + 1) << name;
    stalled += st.at("stall_out_cycles").get<std::uint64_t>();
  }
  EXPECT_GT(stalled, 0u) << "the scene back-pressures its stages";
  // clk.<domain>: rising every period from time 0.
  for (const auto& [domain, mhz] : std::map<std::string, double>{{"sys", 169.578}, {"clipper", 176.0}, {"zbt", 169.578},
                                                                 {"cpu", 100.0}}) {
    ASSERT_TRUE(v.id_of.count("clk." + domain)) << domain;
    const auto& c = v.changes.at(v.id_of.at("clk." + domain));
    std::vector<std::uint64_t> rising;
    for (const auto& [t, value] : c)
      if (value == "1") rising.push_back(t);
    ASSERT_GT(rising.size(), 100u) << domain;
    EXPECT_EQ(rising.front(), 0u) << domain;
    EXPECT_NEAR(static_cast<double>(rising[100] - rising[0]) / 100.0, 1e6 / mhz, 1.0) << domain;
  }
  EXPECT_FALSE(v.id_of.count("clk.vga")) << "no timed display, no pixel clock";
}

TEST(CycleRun, VcdAndTraceAreRefusedWhereTheyCannotBeMade) {
  const VpRunResult vcd_at = vp_run("vcd_at", "configs/scenes/cube.yaml", "--set platform.fidelity=at --vcd /tmp/never.vcd");
  EXPECT_EQ(vcd_at.r.status, 2);
  EXPECT_NE(vcd_at.r.err.find("--vcd needs platform.fidelity=cycle"), std::string::npos) << vcd_at.r.err;
  const VpRunResult trace_lt =
      vp_run("trace_lt", "configs/scenes/cube.yaml", "--set platform.fidelity=lt --trace /tmp/never.json");
  EXPECT_EQ(trace_lt.r.status, 2);
  EXPECT_NE(trace_lt.r.err.find("--trace needs platform.fidelity=at or cycle"), std::string::npos) << trace_lt.r.err;
}

// --- Chrome trace -----------------------------------------------------------

class TraceTest : public ::testing::TestWithParam<std::string> {};

TEST_P(TraceTest, OneTrackPerStageAndFifoEventsOrderedBusyAddsUp) {
  const std::string level = GetParam();
  const fs::path dir = scratch_dir("trace_" + level);
  const fs::path file = dir / "trace.json";
  const VpResult r =
      run_vp(fmt::format("run '{}' --set platform.fidelity={} --set scene.model=sphere "
                         "--set scene.model_params.sphere.triangles=200 --trace '{}' --out '{}'",
                         repo_path("configs/scenes/cube.yaml"), level, file.string(), (dir / "o").string()),
             dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json stats = json::parse(slurp(dir / "o" / "stats.json"));
  const json t = json::parse(slurp(file));
  ASSERT_TRUE(t.contains("traceEvents"));
  EXPECT_FALSE(t.at("otherData").at("truncated").get<bool>());
  EXPECT_EQ(t.at("otherData").at("fidelity"), level);

  std::map<int, std::string> stage_tid, fifo_tid, other_tid;
  std::map<std::string, std::uint64_t> busy;
  std::map<std::string, std::uint64_t> items_named;  // stage -> busy slices named "<noun> <n>"
  std::map<std::string, double> busy_us;
  std::set<int> counters_seen;
  std::map<std::string, std::size_t> other_slices;
  double last_ts = -1;
  std::size_t stalls = 0;
  for (const json& e : t.at("traceEvents")) {
    const std::string ph = e.at("ph");
    if (ph == "M") {
      if (e.at("name") != "thread_name") continue;
      const std::string name = e.at("args").at("name");
      const int tid = e.at("tid");
      if (name.size() > 5 && name.compare(name.size() - 5, 5, " fifo") == 0) fifo_tid[tid] = name.substr(0, name.size() - 5);
      else if (std::find(kStages.begin(), kStages.end(), name) != kStages.end()) stage_tid[tid] = name;
      else other_tid[tid] = name;
      continue;
    }
    const double ts = e.at("ts");
    EXPECT_GE(ts, last_ts) << "events ordered by time";
    last_ts = ts;
    const int tid = e.at("tid");
    if (ph == "X" && other_tid.count(tid)) {
      ++other_slices[other_tid[tid]];
    } else if (ph == "X") {
      ASSERT_TRUE(stage_tid.count(tid)) << "an interval on a track that is not a stage: " << e.dump();
      EXPECT_GE(e.at("dur").get<double>(), 0.0);
      if (e.at("cat") == "busy") {
        const std::string& stage = stage_tid[tid];
        busy[stage] += e.at("args").at("cycles").get<std::uint64_t>();
        busy_us[stage] += e.at("dur").get<double>();
        const std::string noun = stage == "rasterizer" ? "line " : "vertex ";
        const std::string n = e.at("name");
        if (n.rfind(noun, 0) == 0 && n.find_first_not_of("0123456789", noun.size()) == std::string::npos)
          ++items_named[stage];
      } else {
        ++stalls;
      }
    } else if (ph == "C") {
      ASSERT_TRUE(fifo_tid.count(tid)) << "a counter on a track that is not a FIFO: " << e.dump();
      counters_seen.insert(tid);
    }
  }
  std::set<std::string> stage_names, fifo_names;
  for (const auto& [tid, n] : stage_tid) stage_names.insert(n);
  for (const auto& [tid, n] : fifo_tid) fifo_names.insert(n);
  EXPECT_EQ(stage_names, std::set<std::string>(kStages.begin(), kStages.end()));
  EXPECT_EQ(fifo_names, std::set<std::string>(kStages.begin(), kStages.end()));
  EXPECT_EQ(counters_seen.size(), kStages.size()) << "every FIFO has a level";
  // The CPU's bus accesses and the ZBT's grants have tracks of their own.
  EXPECT_GE(other_slices["cpu"], stats.at("cpu").at("reads").get<std::size_t>() + stats.at("cpu").at("writes").get<std::size_t>())
      << "every bus access";
  EXPECT_GT(other_slices["zbt rasterizer"], 0u);
  EXPECT_EQ(other_slices["zbt clear"], 1u) << "one frame, one clear burst";
  EXPECT_GT(stalls, 0u) << "the frame clear back-pressures the pipeline";
  const double period_us = 1.0 / 169.578;  // every stage on sys_clk in the default config
  for (const json& st : stats.at("stages")) {
    const std::string name = st.at("name");
    EXPECT_EQ(busy[name], st.at("busy_cycles").get<std::uint64_t>()) << name;
    EXPECT_EQ(items_named[name], st.at("items_in").get<std::uint64_t>()) << name << ": an item is named by its number";
    EXPECT_NEAR(busy_us[name], static_cast<double>(busy[name]) * period_us, 1e-3 * busy_us[name] + 1e-3) << name;
  }
}

INSTANTIATE_TEST_SUITE_P(Levels, TraceTest, ::testing::Values("at", "cycle"));

TEST(CycleRun, TraceStopsAtItsCapAndSaysSo) {
  const fs::path dir = scratch_dir("trace_cap");
  const fs::path file = dir / "trace.json";
  const VpResult r = run_vp(fmt::format("run '{}' --set platform.fidelity=cycle --trace '{}' --trace-max-events 50 "
                                        "--out '{}'",
                                        repo_path("configs/scenes/cube.yaml"), file.string(), (dir / "o").string()),
                            dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json t = json::parse(slurp(file));
  EXPECT_TRUE(t.at("otherData").at("truncated").get<bool>());
  EXPECT_GT(t.at("otherData").at("events_dropped").get<std::uint64_t>(), 0u);
  std::size_t kept = 0;
  bool note = false;
  for (const json& e : t.at("traceEvents")) {
    if (e.at("ph") == "X" || e.at("ph") == "C") ++kept;
    if (e.at("name") == "trace truncated") note = true;
  }
  EXPECT_EQ(kept, 50u);
  EXPECT_TRUE(note);
  EXPECT_NE(r.err.find("vp run: --trace " + file.string() + ": cut after 50 events (--trace-max-events): it covers"),
            std::string::npos)
      << "the cut is said: " << r.err;
}

// --trace-window keeps what overlaps the window (the FIFOs' levels as they
// were when it opened); --trace-stages keeps only the tracks named.
TEST(CycleRun, TraceWindowAndStages) {
  for (const char* level : {"at", "cycle"}) {
    const fs::path dir = scratch_dir(std::string("trace_window_") + level);
    const fs::path file = dir / "w.json";
    const VpResult r = run_vp(fmt::format("run '{}' --set platform.fidelity={} --set scene.model=sphere "
                                          "--set scene.model_params.sphere.triangles=200 --trace '{}' "
                                          "--trace-window 100:150 --out '{}'",
                                          repo_path("configs/scenes/cube.yaml"), level, file.string(),
                                          (dir / "o").string()),
                              dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const json t = json::parse(slurp(file));
    std::size_t x = 0;
    std::set<int> levels_at_start;
    for (const json& e : t.at("traceEvents")) {
      if (e.at("ph") == "X") {
        ++x;
        EXPECT_GE(e.at("ts").get<double>() + e.at("dur").get<double>(), 100.0) << e.dump();
        EXPECT_LE(e.at("ts").get<double>(), 150.0) << e.dump();
      } else if (e.at("ph") == "C") {
        EXPECT_GE(e.at("ts").get<double>(), 100.0) << e.dump();
        EXPECT_LE(e.at("ts").get<double>(), 150.0) << e.dump();
        if (e.at("ts").get<double>() == 100.0) levels_at_start.insert(e.at("tid").get<int>());
      }
    }
    EXPECT_GT(x, 0u) << level;
    EXPECT_EQ(levels_at_start.size(), kStages.size()) << level << ": every FIFO's level when the window opens";
    EXPECT_EQ(t.at("otherData").at("window_start_us"), 100.0);

    const fs::path only = dir / "s.json";
    const VpResult s = run_vp(fmt::format("run '{}' --set platform.fidelity={} --trace '{}' --trace-stages clipper,zbt "
                                          "--out '{}'",
                                          repo_path("configs/scenes/cube.yaml"), level, only.string(),
                                          (dir / "o2").string()),
                              dir);
    ASSERT_EQ(s.status, 0) << s.err;
    std::set<std::string> tracks;
    std::size_t events = 0;
    const json st = json::parse(slurp(only));
    for (const json& e : st.at("traceEvents")) {
      if (e.at("name") == "thread_name") tracks.insert(e.at("args").at("name").get<std::string>());
      events += e.at("ph") != "M";
    }
    EXPECT_EQ(tracks, (std::set<std::string>{"clipper", "clipper fifo", "zbt dvi", "zbt cpu", "zbt rasterizer",
                                             "zbt clear"}))
        << level;
    EXPECT_GT(events, 24u) << level;
  }
}

// --- one unit alone ---------------------------------------------------------

json unit_bench(const std::string& tag, const std::string& args, int expect_status = 0) {
  const fs::path dir = scratch_dir("unit_" + tag);
  const VpResult r = run_vp(fmt::format("unit-bench '{}' {}", repo_path("configs/thesis_virtex5.yaml"), args), dir);
  EXPECT_EQ(r.status, expect_status) << r.err;
  return r.status == 0 ? json::parse(r.out) : json();
}

TEST(UnitBench, ThroughputFollowsTheConfiguredClockAndCycles) {
  const json world = unit_bench("world", "--stage world --items 1000");
  EXPECT_EQ(world.at("cycles").get<std::uint64_t>(), 26u * 1000u);
  EXPECT_NEAR(world.at("items_per_second").get<double>(), 309e6 / 26, 309e6 / 26 * 1e-3);  // a period of whole ps  // thesis: 11.88 M vertices/s
  const json slower = unit_bench("world200", "--stage world --items 1000 --set platform.clocks.matrix_mhz=200");
  EXPECT_NEAR(slower.at("items_per_second").get<double>(), 200e6 / 26, 200e6 / 26 * 1e-3);
  const json multiplier =
      unit_bench("world23", "--stage world --items 1000 --set ip.world.latency_cycles=23 --set ip.world.ii_cycles=23");
  EXPECT_NEAR(multiplier.at("items_per_second").get<double>(), 309e6 / 23, 309e6 / 23 * 1e-3);  // thesis: 13.43 M vertices/s
  const json clipper = unit_bench("clipper", "--stage clipper --items 1000");
  EXPECT_NEAR(clipper.at("items_per_second").get<double>(), 176e6 / 30, 176e6 / 30 * 1e-3);  // 5.87 M vertices/s
  EXPECT_EQ(clipper.at("results").get<std::uint64_t>(), 1000u) << "every pair an accepted line";
}

TEST(UnitBench, RasterizerOnePixelLinesAndLongLines) {
  const json dots = unit_bench("dots", "--stage rasterizer --items 500");
  EXPECT_EQ(dots.at("pixels").get<std::uint64_t>(), 500u);
  const double per_line = dots.at("cycles").get<double>() / 500.0;
  EXPECT_GE(per_line, 11.0) << "10 cycles of set-up and one pixel";
  EXPECT_LE(per_line, 13.0);
  const json lines = unit_bench("lines", "--stage rasterizer --items 200 --line-pixels 320");
  EXPECT_EQ(lines.at("pixels").get<std::uint64_t>(), 200u * 320u);
  EXPECT_GT(lines.at("pixels_per_second").get<double>(), 100e6) << "thesis: more than 100 M pixels/s";
  EXPECT_LE(lines.at("pixels_per_second").get<double>(), 169.578e6 * 1.0001) << "one ZBT write a ZBT cycle";
  unit_bench("bad", "--stage nonesuch", 2);
  unit_bench("bad_pixels", "--stage rasterizer --line-pixels 9999", 2);
}

}  // namespace
}  // namespace gfx::test
