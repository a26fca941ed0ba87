// SPDX-License-Identifier: Apache-2.0
// Test helper: run a config from configs/ through the reference pipeline and
// keep its frames.
#pragma once

#include <string>
#include <vector>

#include "gfx/numeric/number_format.h"
#include "gfx/output/png.h"
#include "gfx/output/stats.h"
#include "gfx/program/scene_program.h"

namespace gfx::test {

std::string source_path(const std::string& relative);  // under the repo

struct SceneRun {
  program::SceneProgram program;
  output::RunStats stats;
  std::vector<output::RgbImage> frames;
};

SceneRun run_scene(const std::string& config_relative, numeric::Format format,
                   const std::vector<std::string>& overrides = {});

}  // namespace gfx::test
