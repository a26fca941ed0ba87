// What a run counts, whatever its fidelity, and its stats.json form
// (DESIGN.md section 5). Conservation: lines_in = lines_drawn +
// lines_rejected, and every rejection is counted under its reason.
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
  std::uint64_t items_in = 0;
  std::uint64_t items_out = 0;
  // Timing fields; absent from stats.json at `reference` fidelity (no time).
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
  double sim_time_ns = 0.0;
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
  std::optional<ZbtStats> zbt;
  std::optional<DviStats> dvi;
  std::vector<std::string> modules_elaborated;
  nlohmann::json extra = nlohmann::json::object();  // level-specific additions

  StageStats& stage(const std::string& name);  // find or append
  void count_rejection(const std::string& reason, std::uint64_t n = 1);
};

nlohmann::json to_json(const numeric::FloatFlags& f);
nlohmann::json to_json(const RunStats& s);
void write_stats(const std::string& path, const RunStats& s);

}  // namespace gfx::output
