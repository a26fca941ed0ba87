// SPDX-License-Identifier: Apache-2.0
// A stage's timing parameters from the config: its ip.<stage>.* keys
// (config::StageConfig) as the pipeline::StageParams of the timing that the
// accelerator top and the one-unit bench (unit_bench.h) give it.
#pragma once

#include <string>

#include <systemc>

#include "gfx/config/config.h"
#include "gfx/pipeline/stage_timing.h"

namespace gfx::top::detail {

inline sc_core::sc_time period_of(double mhz) { return sc_core::sc_time(1000.0 / mhz, sc_core::SC_NS); }

inline pipeline::StageParams stage_params(const config::Config& cfg, const std::string& stage) {
  const config::StageConfig& s = cfg.ip.stage(stage);
  pipeline::StageParams p;
  p.name = stage;
  p.period = period_of(cfg.platform.clocks.mhz(s.clock));
  p.latency_cycles = static_cast<unsigned>(s.latency_cycles);
  p.ii_cycles = static_cast<unsigned>(s.ii_cycles);
  p.fifo_depth = static_cast<unsigned>(s.fifo_depth);
  p.almost_full = static_cast<unsigned>(s.almost_full);
  return p;
}

}  // namespace gfx::top::detail
