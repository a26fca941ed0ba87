// SPDX-License-Identifier: Apache-2.0
// What `vp run` leaves in its output folder besides the frames: the folder
// checked before the run and cleared of the earlier run's frames, the
// effective config (config.yaml, which `vp run` takes back as it is), and
// stats.json with the explorer's fields (bounding stage, frames/s, what ran).
#pragma once

#include <string>
#include <vector>

#include "gfx/config/config.h"
#include "gfx/output/stats.h"
#include "gfx/program/scene_program.h"

namespace gfx::vp {

// The config with its --set overrides, and the scene program it draws; on
// bad input prints its one line and returns false (exit status 2).
bool load_config_and_scene(const std::string& config, const std::vector<std::string>& overrides, config::Config& cfg,
                           program::SceneProgram& prog);

// vp's version (the project's, from CMake).
const char* version();

// "" if `dir` exists or was made and can be written; otherwise why not.
std::string prepare_out_dir(const std::string& dir);

// "" if a file can be written at `path` (made or replaced; nothing is left
// behind by asking); otherwise why not ("Permission denied", "is a folder").
std::string cannot_write(const std::string& path);

// The file `vp run --vcd FILE` writes: FILE if it ends in .vcd, else FILE.vcd
// (SystemC adds the extension).
std::string vcd_file(const std::string& option);

// Removes what an earlier run wrote into `dir` and this one will not
// overwrite: frame_NNNN.png and scanout_NNNN.png (no other file). Returns
// how many files went.
int remove_earlier_frames(const std::string& dir);

// The effective config as YAML that `vp run` accepts as it is and that
// reproduces the run: every key, with its description; files (scene.model,
// ...) as absolute paths, so the copy works from any folder. The header
// says where it came from.
std::string effective_config_yaml(const config::Config& cfg, const std::vector<std::string>& overrides);

// Fills what the levels do not: each stage's clock, the bounding stage and
// its busy percentage, the config path, the overrides and the version.
void add_run_facts(output::RunStats& stats, const config::Config& cfg, const std::vector<std::string>& overrides);

}  // namespace gfx::vp
