// SPDX-License-Identifier: Apache-2.0
// A stage's parameters from the config, as the accelerator top and the
// one-unit bench (unit_bench.h) give them: its ip.<stage>.* keys
// (config::StageConfig) as the pipeline::StageParams of its timing, and the
// Params its module is constructed with; the ZBT's.
#pragma once

#include <algorithm>
#include <string>

#include <systemc>

#include "gfx/clipper/clipper_module.h"
#include "gfx/config/config.h"
#include "gfx/float_to_int/float_to_int_module.h"
#include "gfx/matrix_transform/matrix_unit_module.h"
#include "gfx/pipeline/stage_timing.h"
#include "gfx/rasterizer/rasterizer_module.h"
#include "gfx/zbt/zbt.h"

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

inline zbt::ZbtConfig zbt_config(const config::Config& cfg) {
  zbt::ZbtConfig z;
  z.words = cfg.ip.zbt.words;
  z.clock_period = period_of(cfg.platform.clocks.zbt_mhz);
  return z;
}

// world, view, projection, screen
inline matrix_transform::MatrixUnitParams matrix_unit_params(const config::Config& cfg, const std::string& stage) {
  return {static_cast<unsigned>(cfg.ip.stage(stage).divide_latency_cycles)};
}

inline clipper::ClipperParams clipper_params(const config::Config& cfg) {
  return {cfg.platform.resolution.width, cfg.platform.resolution.height};
}

inline float_to_int::FloatToIntParams float_to_int_params(const config::Config& cfg) {
  return {float_to_int::Resolution{cfg.platform.resolution.width, cfg.platform.resolution.height}};
}

inline rasterizer::RasterizerModule::Params rasterizer_params(const config::Config& cfg) {
  return {cfg.platform.resolution.width, cfg.platform.resolution.height,
          static_cast<unsigned>(std::max(0, cfg.ip.stage("rasterizer").cycles_per_pixel))};
}

}  // namespace gfx::top::detail
