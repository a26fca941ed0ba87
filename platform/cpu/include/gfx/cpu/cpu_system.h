// SPDX-License-Identifier: Apache-2.0
// The processor side of a platform run, behind one interface: from the
// config and the firmware (firmware.h) it builds the CPU that runs it —
// the host-code CPU with the example firmware linked into vp or a host .so,
// or the RV32 instruction-set simulator with the example's RV32 build or
// the user's ELF (and a GDB stub) — with the scene image in that
// processor's layout, and binds it to the register bank (bus and irq).
// run() runs the simulation until the firmware ends or the run is cut.
//
// The run is cut, and run() says so with one line, when: the simulated
// time reaches platform.max_sim_time_ms (sim_time_limit); the CPU waits for
// an interrupt that nothing can raise, or nothing is left to simulate
// (deadlock); SIGINT (interrupted, exit 130; a second SIGINT kills vp);
// the ISS stops on a bus error or an illegal instruction; GDB kills it.
#pragma once

#include <memory>
#include <string>

#include <systemc>

#include "gfx/config/config.h"
#include "gfx/cpu/cpu.h"
#include "gfx/cpu/firmware.h"
#include "gfx/output/stats.h"
#include "gfx/program/elaboration_plan.h"
#include "gfx/program/scene_program.h"

namespace gfx::register_bank {
class RegisterBank;
}

namespace gfx::cpu {

struct CpuSystemOptions {
  Timing timing = Timing::loosely_timed;  // from platform.fidelity (the caller's choice)
  int gdb_port = -1;                      // vp run --gdb PORT (0: any free port); -1: none
};

struct RunOutcome {
  int exit_status = 0;  // 0, 1 (the firmware failed or the run was cut), 130 (SIGINT)
  std::string message;  // one line when exit_status != 0
};

class CpuSystem {
 public:
  // Throws config::InputError for --gdb with host firmware or a port that
  // cannot be had (before anything runs).
  CpuSystem(const config::Config& cfg, const FirmwareSpec& firmware, const program::SceneProgram& program,
            register_bank::RegisterBank& bank, const CpuSystemOptions& options);
  ~CpuSystem();
  CpuSystem(const CpuSystem&) = delete;
  CpuSystem& operator=(const CpuSystem&) = delete;

  Cpu& cpu() { return *cpu_; }
  // sc_start until the firmware ends or the run is cut (see above).
  RunOutcome run();
  // stats.json: "cpu" {isa, firmware, instructions, cycles, bus_wait_ns,
  // exit_code, ...}, "stopped" when cut; with a user's firmware the
  // elaboration is "all" and says why.
  void fill_stats(output::RunStats& stats) const;

 private:
  struct Parts;
  const config::Config& cfg_;
  FirmwareSpec firmware_;
  std::unique_ptr<Cpu> cpu_;
  std::unique_ptr<Parts> parts_;
};

// The units to elaborate: the scene's plan for the example firmware (it
// draws just the scene), every unit for a user's firmware.
program::ElaborationPlan elaboration_plan(const FirmwareSpec& firmware, const config::Config& cfg,
                                          const program::SceneProgram& program);

// From now on SIGINT is caught (run() ends the run at its next look; a
// second SIGINT ends the process). run() calls it; vp run calls it earlier.
void catch_sigint();
// SIGINT seen (a blocking wait for GDB gives up on it).
bool interrupt_requested();

}  // namespace gfx::cpu
