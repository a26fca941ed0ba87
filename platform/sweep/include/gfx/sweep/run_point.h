// SPDX-License-Identifier: Apache-2.0
// Running one point of a sweep: `vp run BASE --set ... --out DIR/points/<id>`
// as a child process, `repeat` times, each within the time limit; then, if
// the metrics need them, the same point once at the timing reference
// fidelity (timing_error_pct) and once at reference in double
// (pixels_differing); then the metrics from stats.json. The result is also
// written to DIR/points/<id>/result.json, where --merge finds it. With
// repeats, the metrics come from the last run but stats.json's wall_s (and
// speed_ratio) is the median of the runs, like the point's wall time.
#pragma once

#include <string>

#include "gfx/sweep/points.h"
#include "gfx/sweep/results.h"
#include "gfx/sweep/sweep_file.h"

namespace gfx::sweep {

struct RunContext {
  std::string vp;       // the vp executable
  std::string out_dir;  // the sweep's output folder
  std::vector<std::string> vp_args;  // given to every vp run after the overrides (--log LEVEL ...)
};

PointResult run_point(const SweepFile& s, const Point& p, const RunContext& ctx);

// The vp command line (argv) of a point's main run, and of its companion
// runs: the point's overrides then `extra` ("key=value").
std::vector<std::string> vp_run_argv(const SweepFile& s, const Point& p, const RunContext& ctx,
                                     const std::string& out, const std::vector<std::string>& extra = {});

// Pixels that differ between the frame_*.png of two run folders, summed over
// frames; a frame only one folder has counts all its pixels.
std::uint64_t pixels_differing(const std::string& dir_a, const std::string& dir_b);

}  // namespace gfx::sweep
