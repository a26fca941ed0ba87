// SPDX-License-Identifier: Apache-2.0
// Fidelity `lt`, `at` and `cycle`: the whole virtual platform elaborated from a config
// — the MicroBlaze-like CPU running the firmware (platform/cpu: host code or
// the RV32 instruction-set simulator), the register bank, the accelerator
// (stage modules on TLM FIFOs), the ZBT — run to the end of the firmware.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "gfx/config/config.h"
#include "gfx/cpu/firmware.h"
#include "gfx/output/stats.h"
#include "gfx/program/scene_program.h"
#include "gfx/top/accelerator.h"

namespace gfx::top {

struct PlatformOptions {
  std::string vcd_path;        // vp run --vcd FILE (fidelity cycle; FILE without .vcd is given to SystemC)
  std::string trace_path;      // vp run --trace FILE.json (fidelity at and cycle)
  pipeline::TraceOptions trace;  // its window, stages and size (item nouns are the platform's)
  // display.mode timed: each frame the display scanned out (vp run writes
  // them as scanout_NNNN.png).
  std::function<void(const dvi::CapturedFrame&)> scan_out;
  // Called every few thousand register accesses with the vertices streamed
  // so far (vp run's progress inside a long frame).
  std::function<void(std::uint64_t vertices_in)> on_progress;
  // The firmware (gfx/cpu/firmware.h: vp run --firmware, checked before the
  // run); unset: the config's (platform.cpu.firmware, platform.cpu.isa).
  std::optional<cpu::FirmwareSpec> firmware;
  int gdb_port = -1;  // vp run --gdb PORT (RV32 firmware); -1: none
};

// What a run did. exit_status 0: it completed. Otherwise it did not: the
// firmware's main returned non-zero, or the run was cut
// (platform.max_sim_time_ms, a deadlock, SIGINT, a bus error or illegal
// instruction on the ISS); `stats` hold what it did up to there (stats.json
// "stopped" says why), the frames finished so far went to the sink, and
// `message` says why on one line. vp run writes the stats, prints the message
// and exits with exit_status (1, or 130 after SIGINT). A return, not an
// exception: an exception thrown after SystemC's coroutines ran leaves
// AddressSanitizer's stack shadow stale (google/sanitizers#189), which the
// sanitizer build then reports falsely.
struct PlatformRun {
  output::RunStats stats;
  int exit_status = 0;
  std::string message;
};

using DrawnFrameSink = std::function<void(int frame, const DrawnFrame& f)>;

// One simulation per process (SystemC elaborates once). Throws
// config::InputError for a config the platform cannot be built from.
PlatformRun run_platform(const config::Config& cfg, const program::SceneProgram& program,
                              const PlatformOptions& options, const DrawnFrameSink& sink);

// The level that `platform.fidelity` picks for the stage modules and the CPU:
// the one place a fidelity name becomes timing.
pipeline::TimingLevel timing_level(config::Fidelity f);

}  // namespace gfx::top
