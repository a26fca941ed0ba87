// The MicroBlaze-like CPU: a TLM-2.0 initiator that runs one C firmware
// program on an SC_THREAD. While the firmware runs, the CPU is bound to the
// C HAL (firmware_stubs/hal/vp): each Xil_In32 / Xil_Out32 becomes a
// b_transport on `bus` costing bus_cycles_per_access CPU cycles, and
// gfx_hal_wait_for_interrupt() waits until the `irq` input is high.
//
// Timing: loosely timed (the default) keeps a local time offset with a
// tlm_quantumkeeper whose quantum is this CPU's own (CpuOptions::quantum,
// aligned to multiples of it, like the global quantum; the global quantum
// is not touched): each access passes the offset plus its cost as the
// b_transport delay, takes back the annotated delay and syncs when the
// quantum is used up (Accellera's lt_td_initiator pattern). Strict timing
// waits the cost plus the annotated delay at every access. Both modes give
// the same sequence of accesses at the same (local) times as long as no
// other process interacts within a quantum. Waiting for the interrupt
// syncs first.
//
// The HAL binding is a process-wide pointer (see gfx_hal_vp.h). The CPU
// binds its operations when its thread enters the firmware and again before
// every return from a HAL callback (the only places its thread can have
// been suspended), so several CPUs can run firmware in one simulation.
// Only one firmware runs per CPU at a time: load_firmware() before or
// between runs.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/tlm_quantumkeeper.h>

#include "gfx_hal_vp.h"

namespace gfx::cpu {

enum class Timing {
  loosely_timed,  // temporal decoupling with a quantum keeper (fidelity lt)
  strict,         // wait at every access (fidelity at and cycle)
};

struct CpuOptions {
  double clock_mhz = 100.0;            // CPU clock (platform.clocks.cpu_mhz)
  unsigned bus_cycles_per_access = 4;  // cost of one Xil_In32/Xil_Out32
  Timing timing = Timing::loosely_timed;
  sc_core::sc_time quantum{1, sc_core::SC_US};  // platform.quantum_ns (loosely timed)
  bool stop_when_done = false;         // sc_stop() when the firmware returns
};

struct CpuStats {
  std::uint64_t reads = 0;
  std::uint64_t writes = 0;
  std::uint64_t bus_errors = 0;  // error responses (logged; reads return 0)
  std::uint64_t irq_waits = 0;   // gfx_hal_wait_for_interrupt calls
  std::uint64_t syncs = 0;       // quantum keeper synchronisations
  sc_core::sc_time irq_wait_time = sc_core::SC_ZERO_TIME;
};

class Cpu : public sc_core::sc_module {
 public:
  tlm_utils::simple_initiator_socket<Cpu> bus;
  sc_core::sc_in<bool> irq;

  Cpu(const sc_core::sc_module_name& name, const CpuOptions& options = {});
  SC_HAS_PROCESS(Cpu);

  // Runs entry on the CPU thread: at the start of the simulation if loaded
  // before it, else as soon as the thread sees it (one delta later). Not
  // while a firmware runs (error).
  void load_firmware(std::function<int()> entry);

  bool running() const { return running_; }
  // The firmware's return value once it has returned.
  std::optional<int> exit_code() const { return exit_code_; }
  const sc_core::sc_event& firmware_done_event() const { return done_event_; }

  const CpuOptions& options() const { return options_; }
  const CpuStats& stats() const { return stats_; }
  sc_core::sc_time access_time() const { return access_time_; }
  // The CPU's time, local offset included (>= sc_time_stamp()).
  sc_core::sc_time local_time() const { return qk_.get_current_time(); }

  // The HAL operations (what Xil_In32 / Xil_Out32 / wait_for_interrupt do).
  std::uint32_t read32(std::uint64_t addr);
  void write32(std::uint64_t addr, std::uint32_t value);
  void wait_for_interrupt();

 private:
  // tlm_quantumkeeper with this CPU's quantum instead of the global one.
  class QuantumKeeper : public tlm_utils::tlm_quantumkeeper {
   public:
    sc_core::sc_time quantum = sc_core::SC_ZERO_TIME;

   protected:
    sc_core::sc_time compute_local_quantum() override;
  };

  void run();  // SC_THREAD
  void access(tlm::tlm_command cmd, std::uint64_t addr, std::uint32_t& data);
  void rebind() { gfx_hal_vp_bind(&ops_); }

  CpuOptions options_;
  sc_core::sc_time access_time_;
  QuantumKeeper qk_;
  gfx_hal_vp_ops ops_{};
  tlm::tlm_generic_payload tx_;
  std::function<int()> firmware_;
  bool running_ = false;
  std::optional<int> exit_code_;
  sc_core::sc_event load_event_;
  sc_core::sc_event done_event_;
  CpuStats stats_;
};

}  // namespace gfx::cpu
