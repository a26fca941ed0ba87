// SPDX-License-Identifier: Apache-2.0
// `vp bench`'s yardstick: Mesa's softpipe drawing the same edges, measured by
// the vp-softpipe executable built beside vp when OSMesa is found (a separate
// program, so vp itself never loads Mesa).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace gfx::vp {

struct SoftpipeRuns {
  std::map<std::string, nlohmann::ordered_json> by_scene;  // what vp-softpipe printed, per scene
  std::string note;  // why a scene (or all) has none
};

// Each scene's config (with the run's --set overrides) through vp-softpipe,
// `repeat` timed frames each.
SoftpipeRuns measure_softpipe(const std::vector<std::string>& scenes,
                              const std::map<std::string, std::filesystem::path>& scene_config,
                              const std::vector<std::string>& overrides, int repeat);

}  // namespace gfx::vp
