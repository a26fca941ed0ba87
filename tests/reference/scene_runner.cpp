// SPDX-License-Identifier: Apache-2.0
#include "scene_runner.h"

#include <cstdlib>

#include "gfx/config/config.h"
#include "gfx/reference/reference_pipeline.h"
#include "gfx/scene/mesh.h"
#include "gfx/testing/source_dir.h"

namespace gfx::test {

std::string source_path(const std::string& relative) {
  const char* env = std::getenv("GFX_SOURCE_DIR");
  return (env ? std::string(env) : gfx::testing::source_dir()) + "/" + relative;
}

SceneRun run_scene(const std::string& config_relative, numeric::Format format,
                   const std::vector<std::string>& overrides) {
  const config::Config cfg = config::load_config(source_path(config_relative), overrides);
  SceneRun run;
  run.program = program::build_scene_program(cfg);
  run.stats = reference::run_reference(run.program, format, [&](int, const frame_buffer::FrameBuffer& fb) {
    run.frames.push_back(output::RgbImage{fb.width(), fb.height(), fb.to_rgb888()});
  });
  return run;
}

}  // namespace gfx::test
