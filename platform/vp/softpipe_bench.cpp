// SPDX-License-Identifier: Apache-2.0
#include "softpipe_bench.h"

#include <stdexcept>

#include <fmt/format.h>

#include "bench_util.h"
#include "commands.h"
#include "gfx/sweep/process.h"

namespace gfx::vp {

SoftpipeRuns measure_softpipe(const std::vector<std::string>& scenes,
                              const std::map<std::string, std::filesystem::path>& scene_config,
                              const std::vector<std::string>& overrides, int repeat) {
  SoftpipeRuns r;
  const std::filesystem::path exe = std::filesystem::path(self_path()).parent_path() / "vp-softpipe";
  if (!std::filesystem::exists(exe)) {
    r.note = "vp-softpipe not built (OSMesa not found)";
    return r;
  }
  for (const auto& s : scenes) {
    std::vector<std::string> argv = {exe.string(), scene_config.at(s).string(), "--repeat", std::to_string(repeat)};
    for (const auto& o : overrides) argv.insert(argv.end(), {"--set", o});
    const sweep::ProcessOutcome c = sweep::run_captured(argv);
    if (!c.started) throw std::runtime_error("cannot start " + exe.string() + ": " + c.error);
    if (c.ok()) {
      r.by_scene[s] = nlohmann::ordered_json::parse(bench_util::first_line(c.output));
    } else {
      if (!r.note.empty()) r.note += "; ";
      r.note += fmt::format("{}: vp-softpipe said \"{}\"", s, bench_util::first_line(c.output));
    }
  }
  return r;
}

}  // namespace gfx::vp
