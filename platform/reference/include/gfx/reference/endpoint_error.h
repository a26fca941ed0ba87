// SPDX-License-Identifier: Apache-2.0
// What a number format gets wrong geometrically: every line's screen-space
// endpoints computed in the format and in double, through the same stage
// kernels as the pipeline (before float to integer), compared in pixels.
#pragma once

#include <cstdint>

#include "gfx/numeric/number_format.h"
#include "gfx/program/scene_program.h"

namespace gfx::reference {

struct EndpointError {
  double max_px = 0.0;                 // largest |dx| or |dy| over all compared endpoints
  std::uint64_t lines_compared = 0;    // drawn in both formats
  std::uint64_t lines_disagreeing = 0; // drawn in one format, rejected in the other
};

EndpointError endpoint_error_vs_double(const program::SceneProgram& program, numeric::Format format);

}  // namespace gfx::reference
