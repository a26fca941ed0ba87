// SPDX-License-Identifier: Apache-2.0
// Fidelity `reference`: no SystemC and no time — the stage kernels called in
// a loop, in the configured number format. In double it gives the golden
// image; it is also the speed ceiling the timed levels are measured against.
#pragma once

#include <functional>

#include "gfx/frame_buffer/frame_buffer.h"
#include "gfx/numeric/number_format.h"
#include "gfx/output/stats.h"
#include "gfx/program/elaboration_plan.h"
#include "gfx/program/scene_program.h"

namespace gfx::reference {

// Called once per frame, after the frame's last line is drawn.
using FrameSink = std::function<void(int frame, const frame_buffer::FrameBuffer& fb)>;

// Every unit elaborated (platform.elaborate: all).
output::RunStats run_reference(const program::SceneProgram& program, numeric::Format format, const FrameSink& sink);
// The units of `plan` only (the same plan as the platform's): a unit left out
// is skipped and has no entry in the stages.
output::RunStats run_reference(const program::SceneProgram& program, numeric::Format format, const FrameSink& sink,
                               const program::ElaborationPlan& plan);

}  // namespace gfx::reference
