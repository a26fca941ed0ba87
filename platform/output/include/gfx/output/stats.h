// SPDX-License-Identifier: Apache-2.0
// What a run counts, whatever its fidelity, and its stats.json form
// (docs/stats.md names every field). Conservation: lines_in = lines_drawn +
// lines_rejected, and every rejection is counted under its reason.
//
// Every key is present at every level: a field that does not apply to a run
// (busy cycles at `reference`, the cycle-level counts at `lt`) is 0, "" or
// empty, so a consumer never has to ask whether a key exists.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gfx/numeric/float_flags.h"

namespace gfx::output {

struct StageStats {
  std::string name;
  double clock_mhz = 0.0;  // the stage's clock domain (ip.<stage>.clock) as configured
  std::uint64_t items_in = 0;
  std::uint64_t items_out = 0;
  // Timing fields; 0 at `reference` fidelity (no time).
  std::uint64_t busy_cycles = 0;
  std::uint64_t stall_in_cycles = 0;
  std::uint64_t stall_out_cycles = 0;
  std::uint64_t max_fifo_occupancy = 0;
  numeric::FloatFlags float_exceptions;
};

struct ZbtStats {
  std::uint64_t reads = 0;
  std::uint64_t writes = 0;
  std::uint64_t conflict_cycles = 0;
};

struct DviStats {
  std::uint64_t frames = 0;
  std::uint64_t underruns = 0;
};

struct RunStats {
  std::string fidelity;
  std::string number_format;
  int frames = 0;
  bool timed = false;  // whether the level models time (all but reference)
  std::uint64_t sim_time_ps = 0;  // simulated time at the end of the run
  // Simulated time at which each frame was captured (its end); stats.json
  // gives the differences, frame_times_ns. Empty at `reference`.
  std::vector<std::uint64_t> frame_end_ps;
  double wall_s = 0.0;
  std::uint64_t vertices_in = 0;
  std::uint64_t lines_in = 0;
  std::uint64_t lines_rejected = 0;
  std::uint64_t lines_clipped = 0;  // clipped and then drawn
  std::uint64_t lines_drawn = 0;
  std::uint64_t pixels_written = 0;
  std::map<std::string, std::uint64_t> lines_rejected_by_reason;
  // Screen coordinates outside the viewport that float to int saturated.
  std::uint64_t coordinates_saturated = 0;
  numeric::FloatFlags float_exceptions;
  std::vector<StageStats> stages;
  std::optional<ZbtStats> zbt;  // absent: 0 in stats.json (no ZBT at reference)
  std::optional<DviStats> dvi;
  std::vector<std::string> modules_elaborated;
  // The explorer's view (vp run fills these): the unit with the most busy
  // time (gfx/sweep/metrics.h says how it is weighed) and that time as a
  // percentage of the simulated time; what ran, and how.
  std::string bounding_stage;
  double bounding_stage_busy_pct = 0.0;
  std::string config_path;             // the config file as given to vp run
  std::vector<std::string> overrides;  // its --set KEY=VALUE, in order
  std::string version;                 // vp's version
  nlohmann::json extra = nlohmann::json::object();  // level-specific additions

  StageStats& stage(const std::string& name);  // find or append
  void count_rejection(const std::string& reason, std::uint64_t n = 1);
  double sim_time_ns() const { return static_cast<double>(sim_time_ps) / 1000.0; }
  double frames_per_s() const;  // simulated: frames / sim time (0 without time)
};

// The clipper's reasons for rejecting a line (ip/clipper clip_status.h,
// reason_name of the rejected_* outcomes): each is a key of
// lines_rejected_by_reason, 0 when no line had it.
inline constexpr const char* kRejectionReasons[] = {"rejected_outside", "rejected_non_finite",
                                                    "rejected_clipped_away", "rejected_overflow"};

// The keys that platform levels add through RunStats::extra, with the value
// they have where they do not apply (to_json starts from these, so every
// key is in every stats.json).
const nlohmann::json& extra_defaults();

nlohmann::json to_json(const numeric::FloatFlags& f);
nlohmann::json to_json(const RunStats& s);
void write_stats(const std::string& path, const RunStats& s);

}  // namespace gfx::output
