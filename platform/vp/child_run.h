// SPDX-License-Identifier: Apache-2.0
// Running `vp` itself in a child process (SystemC elaborates once per
// process, so commands that compare many runs start one process a run),
// through the one child-process runner (gfx/sweep/process.h).
#pragma once

#include <string>
#include <vector>

#include "gfx/sweep/process.h"

namespace gfx::vp {

using ChildResult = sweep::ProcessOutcome;

// self_path() with `args`, without a shell; stdout and stderr together in
// `output`, and what the run cost (wall_s, cpu_s, max_rss_kb). Throws if
// the child cannot be started.
ChildResult run_vp_child(const std::vector<std::string>& args);

}  // namespace gfx::vp
