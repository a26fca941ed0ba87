// SPDX-License-Identifier: Apache-2.0
#include "gfx/output/stats.h"

#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

namespace gfx::output {

StageStats& RunStats::stage(const std::string& name) {
  for (auto& s : stages)
    if (s.name == name) return s;
  stages.push_back(StageStats{});
  stages.back().name = name;
  return stages.back();
}

void RunStats::count_rejection(const std::string& reason, std::uint64_t n) {
  lines_rejected += n;
  lines_rejected_by_reason[reason] += n;
}

double RunStats::frames_per_s() const {
  return sim_time_ps > 0 ? static_cast<double>(frames) / (static_cast<double>(sim_time_ps) * 1e-12) : 0.0;
}

const nlohmann::json& extra_defaults() {
  // Built key by key from lists. The object sorts its keys, so the order
  // here is not the output's.
  static const nlohmann::json d = [] {
    nlohmann::json j = nlohmann::json::object();
    for (const char* k : {
        "/display_mode", "/elaborate", "/elaborate_why", "/stopped", "/stop_message", "/cpu/isa", "/cpu/firmware"})
      j[nlohmann::json::json_pointer(k)] = "";
    for (const char* k : {
        "/cpu/instructions", "/cpu/cycles", "/cpu/bus_wait_ns", "/cpu/irq_wait_ns", "/cpu/exit_code", "/cpu/reads",
        "/cpu/writes", "/cpu/bus_errors", "/cpu/irq_waits", "/cpu/syncs", "/vertices_unpaired", "/drain_checks",
        "/strip_restarts", "/zbt_storage/words", "/zbt_storage/page_words", "/zbt_storage/pages_allocated",
        "/zbt_storage/bytes_allocated", "/zbt_storage/bytes_if_allocated_whole", "/cycle/zbt_granted_cycles",
        "/cycle/cpu_write_stall_cycles"})
      j[nlohmann::json::json_pointer(k)] = 0;
    j[nlohmann::json::json_pointer("/units_left_out")] = nlohmann::json::array();
    return j;
  }();
  return d;
}

nlohmann::json to_json(const numeric::FloatFlags& f) {
  return {{"overflow", f.overflow}, {"underflow", f.underflow}, {"invalid", f.invalid}, {"div_by_zero", f.div_by_zero}};
}

nlohmann::json to_json(const RunStats& s) {
  nlohmann::json j = extra_defaults();
  j.merge_patch(s.extra);
  j["version"] = s.version;
  j["config"] = s.config_path;
  j["overrides"] = s.overrides;
  j["fidelity"] = s.fidelity;
  j["number_format"] = s.number_format;
  j["frames"] = s.frames;
  j["sim_time_ps"] = s.sim_time_ps;
  j["sim_time_ns"] = s.sim_time_ns();
  nlohmann::json frame_times = nlohmann::json::array();
  std::uint64_t previous = 0;
  for (std::uint64_t end : s.frame_end_ps) {
    frame_times.push_back(static_cast<double>(end - previous) / 1000.0);
    previous = end;
  }
  j["frame_times_ns"] = std::move(frame_times);
  j["frames_per_s"] = s.frames_per_s();
  j["bounding_stage"] = s.bounding_stage;
  j["bounding_stage_busy_pct"] = s.bounding_stage_busy_pct;
  j["wall_s"] = s.wall_s;
  j["vertices_in"] = s.vertices_in;
  j["lines_in"] = s.lines_in;
  j["lines_rejected"] = s.lines_rejected;
  nlohmann::json reasons = nlohmann::json::object();
  for (const char* r : kRejectionReasons) reasons[r] = 0;
  for (const auto& [reason, n] : s.lines_rejected_by_reason) reasons[reason] = n;
  j["lines_rejected_by_reason"] = std::move(reasons);
  j["lines_clipped"] = s.lines_clipped;
  j["lines_drawn"] = s.lines_drawn;
  j["pixels_written"] = s.pixels_written;
  j["coordinates_saturated"] = s.coordinates_saturated;
  j["float_exceptions"] = to_json(s.float_exceptions);
  nlohmann::json stages = nlohmann::json::array();
  for (const auto& st : s.stages) {
    nlohmann::json e;
    e["name"] = st.name;
    e["clock_mhz"] = st.clock_mhz;
    e["items_in"] = st.items_in;
    e["items_out"] = st.items_out;
    e["busy_cycles"] = st.busy_cycles;
    e["stall_in_cycles"] = st.stall_in_cycles;
    e["stall_out_cycles"] = st.stall_out_cycles;
    e["max_fifo_occupancy"] = st.max_fifo_occupancy;
    e["float_exceptions"] = to_json(st.float_exceptions);
    stages.push_back(std::move(e));
  }
  j["stages"] = std::move(stages);
  const ZbtStats z = s.zbt.value_or(ZbtStats{});
  j["zbt"] = {{"reads", z.reads}, {"writes", z.writes}, {"conflict_cycles", z.conflict_cycles}};
  const DviStats d = s.dvi.value_or(DviStats{});
  j["dvi"] = {{"frames", d.frames}, {"underruns", d.underruns}};
  j["modules_elaborated"] = s.modules_elaborated;
  return j;
}

void write_stats(const std::string& path, const RunStats& s) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error(fmt::format("{}: cannot open for writing", path));
  f << to_json(s).dump(2) << '\n';
  if (!f) throw std::runtime_error(fmt::format("{}: write failed", path));
}

}  // namespace gfx::output
