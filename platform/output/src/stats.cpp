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

nlohmann::json to_json(const numeric::FloatFlags& f) {
  return {{"overflow", f.overflow}, {"underflow", f.underflow}, {"invalid", f.invalid}, {"div_by_zero", f.div_by_zero}};
}

nlohmann::json to_json(const RunStats& s) {
  nlohmann::json j;
  j["fidelity"] = s.fidelity;
  j["number_format"] = s.number_format;
  j["frames"] = s.frames;
  j["sim_time_ns"] = s.sim_time_ns;
  j["wall_s"] = s.wall_s;
  j["vertices_in"] = s.vertices_in;
  j["lines_in"] = s.lines_in;
  j["lines_rejected"] = s.lines_rejected;
  j["lines_rejected_by_reason"] = s.lines_rejected_by_reason;
  j["lines_clipped"] = s.lines_clipped;
  j["lines_drawn"] = s.lines_drawn;
  j["pixels_written"] = s.pixels_written;
  j["coordinates_saturated"] = s.coordinates_saturated;
  j["float_exceptions"] = to_json(s.float_exceptions);
  nlohmann::json stages = nlohmann::json::array();
  for (const auto& st : s.stages) {
    nlohmann::json e;
    e["name"] = st.name;
    e["items_in"] = st.items_in;
    e["items_out"] = st.items_out;
    if (s.timed) {
      e["busy_cycles"] = st.busy_cycles;
      e["stall_in_cycles"] = st.stall_in_cycles;
      e["stall_out_cycles"] = st.stall_out_cycles;
      e["max_fifo_occupancy"] = st.max_fifo_occupancy;
    }
    e["float_exceptions"] = to_json(st.float_exceptions);
    stages.push_back(std::move(e));
  }
  j["stages"] = std::move(stages);
  if (s.zbt) j["zbt"] = {{"reads", s.zbt->reads}, {"writes", s.zbt->writes}, {"conflict_cycles", s.zbt->conflict_cycles}};
  if (s.dvi) j["dvi"] = {{"frames", s.dvi->frames}, {"underruns", s.dvi->underruns}};
  j["modules_elaborated"] = s.modules_elaborated;
  for (auto it = s.extra.begin(); it != s.extra.end(); ++it) j[it.key()] = it.value();
  return j;
}

void write_stats(const std::string& path, const RunStats& s) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error(fmt::format("{}: cannot open for writing", path));
  f << to_json(s).dump(2) << '\n';
  if (!f) throw std::runtime_error(fmt::format("{}: write failed", path));
}

}  // namespace gfx::output
