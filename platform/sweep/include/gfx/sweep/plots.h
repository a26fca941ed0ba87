// SPDX-License-Identifier: Apache-2.0
// Plots of a sweep with gnuplot (pngcairo): one PNG per metric, and one for
// the points' wall time, against the first swept key, one line per
// combination of the other dimensions' values, axes labelled with units and a
// legend. Numeric x values give a numeric axis (logarithmic when they span
// 16x or more, ticks at the swept values); others are categories in sweep
// order. A non-numeric metric (bounding_stage) is plotted as categories on y.
// Each plot leaves DIR/plots/<metric>.{dat,gp,png}; the .gp re-plots by hand.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "gfx/sweep/points.h"
#include "gfx/sweep/results.h"
#include "gfx/sweep/sweep_file.h"

namespace gfx::sweep {

struct PlotReport {
  std::vector<std::string> written;   // PNG paths
  std::vector<std::string> problems;  // one line each: a plot not made and why
};

PlotReport write_plots(const SweepFile& s, const std::vector<Point>& points,
                       const std::map<std::string, PointResult>& results, const std::string& out_dir);

// A metric's plot file name: "stages.clipper.busy_cycles" -> "stages.clipper.busy_cycles"
// with anything but [A-Za-z0-9._-] replaced by '_'.
std::string plot_name(const std::string& metric);

}  // namespace gfx::sweep
