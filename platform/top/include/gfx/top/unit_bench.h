// SPDX-License-Identifier: Apache-2.0
// One unit alone at fidelity cycle, for `vp reproduce-thesis`: a single
// stage module elaborated at its configured clock, latency and initiation
// interval, fed back to back (its input FIFO is never empty after the first
// token; its output is never blocked), in the config's number format.
// Its throughput comes from the simulation: items / (the cycles from the
// first token accepted to the last result out, at the stage's clock).
//
// What is fed: host vertices (input), vertices inside the clip volume
// (world, view, projection, screen with identity matrices and no divide;
// clipper, in pairs that are accepted lines; float_to_int, screen
// positions), lines for the rasterizer: line_pixels 1 gives one-pixel
// lines, more gives horizontal lines of that many pixels (at most the
// frame width), each written through the ZBT's rasterizer port at the ZBT
// clock.
//
// SystemC elaborates once per process: one call per process (vp unit-bench
// runs it in a child process).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "gfx/config/config.h"

namespace gfx::top {

struct UnitThroughput {
  std::string stage;
  std::string clock;        // its clock domain
  double clock_mhz = 0;
  std::size_t items = 0;    // tokens fed: vertices, or lines for the rasterizer
  std::size_t results = 0;  // tokens it passed on (the rasterizer: 0)
  std::uint64_t pixels = 0; // rasterizer: pixels written
  std::uint64_t cycles = 0; // of its clock, first accept to the last result out
  double sim_seconds = 0;   // the same in seconds
  double items_per_second() const { return sim_seconds > 0 ? static_cast<double>(items) / sim_seconds : 0; }
  double pixels_per_second() const { return sim_seconds > 0 ? static_cast<double>(pixels) / sim_seconds : 0; }
};

// Throws config::InputError for an unknown stage, items == 0 or a bad
// line_pixels.
UnitThroughput measure_unit_alone(const config::Config& cfg, const std::string& stage, std::size_t items,
                                  int line_pixels = 1);

}  // namespace gfx::top
