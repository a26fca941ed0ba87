// SPDX-License-Identifier: Apache-2.0
// Metrics of a sweep point, taken from its stats.json (docs/stats.md):
//
// - any field by dotted path: `sim_time_ns`, `zbt.conflict_cycles`,
//   `cpu.writes`, `lines_rejected_by_reason.<reason>`; `stages.<name>.<field>`
//   addresses the stage list by the stage's name (`stages.clipper.stall_out_cycles`).
// - derived, from simulated time (sim_time_ns), i.e. simulated throughput:
//   vertices_per_s (vertices_in), lines_per_s (lines_in), pixels_per_s
//   (pixels_written), frames_per_s (frames); speed_ratio = simulated seconds
//   per wall second of the simulation (stats.json wall_s).
// - bounding_stage: the unit with the most busy time, where a stage's busy
//   time is its busy_cycles at its own clock (ip.<stage>.clock) and the CPU's
//   ("cpu") is cpu.cycles (RV32: instructions x platform.cpu.cpi plus the bus
//   accesses' cycles; host firmware: the bus accesses' cycles) at
//   platform.clocks.cpu_mhz; without cpu.cycles, (cpu.reads + cpu.writes)
//   times platform.cpu.bus_cycles_per_access. Exact ties
//   are joined with '+' in pipeline order ("world+view+projection+screen").
//   bounding_stage_busy_pct: that busy time as a percentage of the simulated
//   time (near 100: the unit bounds the frame; well below: nothing is saturated).
// - timing_error_pct: 100 (sim_time_ns - ref) / ref, ref the sim_time_ns of
//   the same point at the sweep's timing_reference fidelity (a second run).
// - pixels_differing: pixels, summed over all frames, that differ from the
//   same point at reference fidelity in double (a second run).
//
// Fields of stats.json keep its text (doubles in shortest round-trip form);
// derived metrics have 7 significant digits.
//
// A metric a run does not have (busy cycles at reference fidelity, a rate
// with no simulated time) is an empty CSV cell, not an error.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gfx/config/config.h"

namespace gfx::sweep {

// The derived metrics' names.
const std::vector<std::string>& derived_metrics();

// "" if `name` is a known metric, otherwise why not (with a suggestion).
std::string check_metric(const std::string& name);

bool needs_double_reference(const std::vector<std::string>& metrics);  // pixels_differing
bool needs_timing_reference(const std::vector<std::string>& metrics);  // timing_error_pct

struct MetricInputs {
  const nlohmann::json* stats = nullptr;
  const config::Config* config = nullptr;        // the point's effective config
  std::optional<double> reference_sim_time_ns;   // timing_error_pct
  std::optional<std::uint64_t> pixels_differing; // pixels_differing
};

// The metric's value as CSV text, "" when the run has none.
std::string evaluate_metric(const std::string& name, const MetricInputs& in);

// The unit with the most busy time (see above); name "" when the stats have
// no per-stage busy cycles.
struct BoundingUnit {
  std::string name;
  double busy_ns = 0.0;
};
BoundingUnit bounding_unit(const nlohmann::json& stats, const config::Config& cfg);

// Axis labels: the unit of a metric ("frames/s", "cycles", "%") and of a
// swept key ("MHz", "ns", "FIFO entries"); "" when it has none.
std::string metric_unit(const std::string& name);
std::string key_unit(const std::string& key);

// Numbers as CSV text: integers exactly, others to 7 significant digits
// (shortest form), so the text is stable across runs and machines.
std::string format_number(double v);

}  // namespace gfx::sweep
