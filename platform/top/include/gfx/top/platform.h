// Fidelity `lt`, `at` and `cycle`: the whole virtual platform elaborated from a config
// — the MicroBlaze-like CPU running the example firmware through the HAL, the
// register bank, the accelerator (stage modules on TLM FIFOs), the ZBT — run
// to the end of the firmware.
#pragma once

#include <functional>
#include <string>

#include "gfx/config/config.h"
#include "gfx/output/stats.h"
#include "gfx/program/scene_program.h"
#include "gfx/top/accelerator.h"

namespace gfx::top {

struct PlatformOptions {
  bool log_registers = false;  // vp run --log-regs: one line per register access
  std::string vcd_path;        // vp run --vcd FILE (fidelity cycle; FILE without .vcd is given to SystemC)
  std::string trace_path;      // vp run --trace FILE.json (fidelity at and cycle)
  std::size_t trace_max_events = pipeline::TraceRecorder::kDefaultMaxEvents;
  // display.mode timed: each frame the display scanned out (vp run writes
  // them as scanout_NNNN.png).
  std::function<void(const dvi::CapturedFrame&)> scan_out;
  // Called every few thousand register accesses with the vertices streamed
  // so far (vp run's progress inside a long frame).
  std::function<void(std::uint64_t vertices_in)> on_progress;
};

using CapturedFrameSink = std::function<void(int frame, const CapturedFrame& f)>;

// One simulation per process (SystemC elaborates once). Throws
// config::InputError for a config the platform cannot be built from.
output::RunStats run_platform(const config::Config& cfg, const program::SceneProgram& program,
                              const PlatformOptions& options, const CapturedFrameSink& sink);

// The level that `platform.fidelity` picks for the stage modules and the CPU:
// the one place a fidelity name becomes timing.
pipeline::TimingLevel timing_level(config::Fidelity f);

}  // namespace gfx::top
