// SPDX-License-Identifier: Apache-2.0
// Metrics from a stats.json: dotted paths, stages by name, derived rates,
// the bounding unit (busy time at each unit's own clock, the CPU included).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gfx/sweep/metrics.h"

namespace gfx::sweep {
namespace {

using nlohmann::json;

json stage(const std::string& name, int busy) {
  return {{"name", name}, {"items_in", 24}, {"items_out", 24}, {"busy_cycles", busy}, {"stall_in_cycles", 5},
          {"stall_out_cycles", 7}, {"max_fifo_occupancy", 3}};
}

json timed_stats() {
  return {{"fidelity", "at"},
          {"frames", 2},
          {"sim_time_ns", 1e6},
          {"wall_s", 0.5},
          {"vertices_in", 4000},
          {"lines_in", 2000},
          {"pixels_written", 30000},
          {"lines_rejected_by_reason", {{"outside", 3}}},
          {"zbt", {{"reads", 0}, {"writes", 38400}, {"conflict_cycles", 0}}},
          {"cpu", {{"reads", 4}, {"writes", 96}}},
          {"modules_elaborated", {"cpu", "world"}},
          {"stages", {stage("world", 2600), stage("clipper", 3000), stage("rasterizer", 1000)}}};
}

std::string eval(const std::string& metric, const json& stats, const config::Config& cfg = config::Config{}) {
  MetricInputs in;
  in.stats = &stats;
  in.config = &cfg;
  return evaluate_metric(metric, in);
}

TEST(Metrics, FieldsByDottedPathAndStagesByName) {
  const json s = timed_stats();
  EXPECT_EQ(eval("stages.clipper.busy_cycles", s), "3000");
  EXPECT_EQ(eval("stages.world.stall_out_cycles", s), "7");
  EXPECT_EQ(eval("zbt.writes", s), "38400");
  EXPECT_EQ(eval("sim_time_ns", s), "1000000");
  EXPECT_EQ(eval("fidelity", s), "at");
  EXPECT_EQ(eval("modules_elaborated", s), "cpu+world");
  EXPECT_EQ(eval("lines_rejected_by_reason.outside", s), "3");
  EXPECT_EQ(eval("lines_rejected_by_reason.behind_eye", s), "0");  // a reason that did not occur
  EXPECT_EQ(eval("stages.projection.busy_cycles", s), "");          // not in this run
  EXPECT_EQ(eval("dvi.underruns", s), "");
}

TEST(Metrics, RatesPerSimulatedSecond) {
  const json s = timed_stats();
  EXPECT_EQ(eval("frames_per_s", s), "2000");
  EXPECT_EQ(eval("vertices_per_s", s), "4000000");
  EXPECT_EQ(eval("lines_per_s", s), "2000000");
  EXPECT_EQ(eval("pixels_per_s", s), "30000000");
  EXPECT_EQ(eval("speed_ratio", s), "0.002");
  json untimed = timed_stats();
  untimed["sim_time_ns"] = 0.0;  // reference fidelity has no time
  EXPECT_EQ(eval("frames_per_s", untimed), "");
  EXPECT_EQ(eval("bounding_stage_busy_pct", untimed), "");
}

TEST(Metrics, BoundingStageIsTheMostBusyTime) {
  const json s = timed_stats();
  EXPECT_EQ(eval("bounding_stage", s), "clipper");
  // 3000 cycles at 169.578 MHz = 17690.7 ns of 1e6 ns.
  EXPECT_EQ(eval("bounding_stage_busy_pct", s), "1.769097");
}

TEST(Metrics, BoundingStageUsesEachStagesClock) {
  // The clipper at its own 309 MHz: 3000 cycles take less than world's 2600 at 169.578 MHz.
  config::Config cfg;
  cfg.ip.stage("clipper").clock = "matrix";
  EXPECT_EQ(eval("bounding_stage", timed_stats(), cfg), "world");
}

TEST(Metrics, BoundingStageTiesAreJoinedInPipelineOrder) {
  json s = timed_stats();
  s["stages"] = {stage("world", 2600), stage("view", 2600), stage("clipper", 100)};
  EXPECT_EQ(eval("bounding_stage", s), "world+view");
}

TEST(Metrics, TheCpusStreamingCanBound) {
  // 100 accesses x 2 bus cycles at 100 MHz = 2000 ns; 3000 accesses = 60000 ns.
  json s = timed_stats();
  s["cpu"] = {{"reads", 0}, {"writes", 3000}};
  EXPECT_EQ(eval("bounding_stage", s), "cpu");
  config::Config cfg;
  cfg.platform.cpu.bus_cycles_per_access = 1;
  s["cpu"]["writes"] = 500;  // 5000 ns < the clipper's 17690 ns
  EXPECT_EQ(eval("bounding_stage", s, cfg), "clipper");
}

TEST(Metrics, AnRv32CpusInstructionsCountInItsBusyTime) {
  // cpu.cycles (instructions x CPI + bus cycles) at 100 MHz: 3000 cycles =
  // 30000 ns, more than the clipper's 17690 ns, though only 100 accesses.
  json s = timed_stats();
  s["cpu"] = {{"reads", 0}, {"writes", 100}, {"cycles", 3000}};
  EXPECT_EQ(eval("bounding_stage", s), "cpu");
  s["cpu"]["cycles"] = 1000;
  EXPECT_EQ(eval("bounding_stage", s), "clipper");
}

TEST(Metrics, NoBusyCyclesNoBoundingStage) {
  json s = timed_stats();
  s["stages"] = {{{"name", "world"}, {"items_in", 2}, {"items_out", 2}}};  // reference fidelity
  EXPECT_EQ(eval("bounding_stage", s), "");
}

TEST(Metrics, AgainstReferenceRuns) {
  const json s = timed_stats();
  const config::Config cfg;
  MetricInputs in;
  in.stats = &s;
  in.config = &cfg;
  EXPECT_EQ(evaluate_metric("timing_error_pct", in), "");
  EXPECT_EQ(evaluate_metric("pixels_differing", in), "");
  in.reference_sim_time_ns = 8e5;
  in.pixels_differing = 17;
  EXPECT_EQ(evaluate_metric("timing_error_pct", in), "25");
  EXPECT_EQ(evaluate_metric("pixels_differing", in), "17");
}

TEST(Metrics, CheckNames) {
  for (const char* ok : {"frames_per_s", "bounding_stage", "stages.rasterizer.max_fifo_occupancy", "zbt.conflict_cycles",
                         "cpu.writes", "float_exceptions.overflow", "stages.clipper.float_exceptions.invalid",
                         "lines_rejected_by_reason.anything", "dvi.underruns", "number_format"})
    EXPECT_EQ(check_metric(ok), "") << ok;
  EXPECT_THAT(check_metric("pixel_per_s"), ::testing::HasSubstr("did you mean pixels_per_s?"));
  EXPECT_THAT(check_metric("zbt"), ::testing::HasSubstr("a section of stats.json"));
  EXPECT_THAT(check_metric("throughput"), ::testing::HasSubstr("unknown metric"));
  EXPECT_TRUE(needs_double_reference({"sim_time_ns", "pixels_differing"}));
  EXPECT_FALSE(needs_timing_reference({"sim_time_ns", "pixels_differing"}));
}

TEST(Metrics, Units) {
  EXPECT_EQ(metric_unit("frames_per_s"), "frames/s, simulated");
  EXPECT_EQ(metric_unit("stages.clipper.stall_out_cycles"), "cycles");
  EXPECT_EQ(metric_unit("stages.clipper.max_fifo_occupancy"), "FIFO entries");
  EXPECT_EQ(key_unit("platform.clocks.sys_mhz"), "MHz");
  EXPECT_EQ(key_unit("platform.quantum_ns"), "ns");
  EXPECT_EQ(key_unit("ip.clipper.ii_cycles"), "cycles");
  EXPECT_EQ(key_unit("platform.number_format"), "");
}

TEST(Metrics, NumberText) {
  EXPECT_EQ(format_number(42.0), "42");
  EXPECT_EQ(format_number(26.764031234), "26.76403");
  EXPECT_EQ(format_number(5617340.25), "5617340");
  EXPECT_EQ(format_number(-0.125), "-0.125");
}

}  // namespace
}  // namespace gfx::sweep
