// SPDX-License-Identifier: Apache-2.0
// The MicroBlaze-like CPU: a TLM-2.0 initiator that runs one firmware on an
// SC_THREAD. Host-compiled firmware calls the C HAL (firmware_stubs/hal/vp):
// each Xil_In32 / Xil_Out32 becomes a b_transport on `bus` costing
// bus_cycles_per_access CPU cycles, gfx_hal_wait_for_interrupt() waits
// until the `irq` input is high, gfx3d_scene() returns the scene image set
// with set_scene(). The RV32 instruction-set simulator (rv32_iss.h) runs on
// the same thread and calls the same operations from its MMIO callbacks,
// adding its instructions' time with compute().
//
// Timing: loosely timed (fidelity lt) keeps a local time offset with a
// tlm_quantumkeeper whose quantum is this CPU's own (CpuOptions::quantum,
// aligned to multiples of it, like the global quantum; the global quantum
// is not touched): each access passes the offset plus its cost as the
// b_transport delay, takes back the annotated delay and syncs when the
// quantum is used up (Accellera's lt_td_initiator pattern); compute time
// adds to the offset. Strict timing (at, cycle) waits the compute time so
// far before each access, then the access's cost plus the annotated delay
// (back-pressure stalls the access). Waiting for the interrupt syncs first.
//
// Hangs: with set_interrupt_source(), a wait for the interrupt when the
// line is low and the source says nothing can raise it is a deadlock, found
// at once: the CPU stops the simulation (stop()). After a stop the CPU
// issues no more transactions and never waits, so a firmware (or the
// instruction-set simulator) runs on to its end without simulated time.
//
// The HAL binding is a process-wide pointer (see gfx_hal_vp.h). The CPU
// binds its operations when its thread enters the firmware and again before
// every return from a HAL callback (the only places its thread can have
// been suspended), so several CPUs can run firmware in one simulation;
// set_hal_binder() names the binding function of a host firmware .so.
// Only one firmware runs per CPU at a time: load_firmware() before or
// between runs.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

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
  // Time bus accesses were held beyond their own cycles (back-pressure).
  sc_core::sc_time bus_wait_time = sc_core::SC_ZERO_TIME;
};

// The last register access, for the line that says what a stopped CPU did.
struct LastAccess {
  bool valid = false;
  bool write = false;
  std::uint64_t addr = 0;
  std::uint32_t value = 0;
  sc_core::sc_time time;  // the CPU's local time when it was issued
};

// Why a run was cut (stats.json "stopped").
enum class StopReason { none, deadlock, sim_time_limit, interrupted, bus_error, illegal_instruction, debugger_kill };
const char* stop_reason_name(StopReason r);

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
  sc_core::sc_time local_time() const;

  // A posted-write fast path: a target on the bus that can take a plain
  // 32-bit write without a generic payload (the accelerator's vertex
  // registers). It returns false for an address it does not take (the write
  // then goes through b_transport); when it takes one it has the same
  // effects as b_transport with `delay`, which it may lengthen. Such a write
  // interacts with nothing but that target until the CPU's next ordinary
  // access, so it does not end a quantum (loosely timed), and its cost is
  // waited with the compute time before the next ordinary access, interrupt
  // wait or the firmware's end (strict; a posted write after it is issued at
  // the time it would have been): the same accesses at the same times,
  // without a payload, a sync or a wait each. Loosely timed, the target
  // returns in zero simulated time (it may lengthen `delay`, not wait).
  // A plain function of the target (`target` its first argument): the
  // vertex writes come this way. Null: none.
  using PostedWrite = bool (*)(void* target, std::uint64_t addr, std::uint32_t value, sc_core::sc_time& delay);
  void set_posted_write(PostedWrite fast_path, void* target) {
    posted_write_ = fast_path;
    posted_target_ = target;
  }

  // The HAL operations (what Xil_In32 / Xil_Out32 / wait_for_interrupt do).
  std::uint32_t read32(std::uint64_t addr) { return read(addr, 4); }
  void write32(std::uint64_t addr, std::uint32_t value) { write(addr, value, 4); }
  // An access of 1, 2 or 4 bytes (the ISS's loads and stores; the register
  // bank answers all but whole words with an error).
  std::uint32_t read(std::uint64_t addr, unsigned length);
  void write(std::uint64_t addr, std::uint32_t value, unsigned length);
  void wait_for_interrupt();
  // Time the firmware spent computing (the ISS's instructions x CPI).
  void compute(sc_core::sc_time t);
  // A debugger's access: transport_dbg, no time, no side effects. Bytes done.
  unsigned debug_access(bool write, std::uint64_t addr, unsigned char* data, unsigned length);

  // What gfx3d_scene() returns to host firmware.
  void set_scene(const gfx3d_scene_image* image) { scene_ = image; }
  // The HAL binding function of the firmware's own HAL (a .so's).
  void set_hal_binder(void (*bind)(const gfx_hal_vp_ops*)) { bind_ = bind; }
  // Why nothing in the simulation can raise irq now, or "" if something can.
  void set_interrupt_source(std::function<std::string()> why_not) { why_no_irq_ = std::move(why_not); }
  // After a stop, HAL calls return at once (the ISS ends its own loop);
  // otherwise (the default: host firmware cannot be made to return) the
  // firmware's thread is parked for good at its next HAL call.
  void set_returns_after_stop(bool on) { returns_after_stop_ = on; }
  // One line on what the firmware is doing (the ISS: PC and function);
  // describe_state() adds the last register access.
  void set_describer(std::function<std::string()> f) { describer_ = std::move(f); }
  std::string describe_state() const;
  // Names a register address for describe_state() ("" if unknown).
  void set_register_namer(std::function<std::string(std::uint64_t)> f) { namer_ = std::move(f); }

  // Ends the run (sc_stop) with a reason and one line; from the CPU's thread
  // or outside. The first stop counts.
  void stop(StopReason reason, const std::string& message);
  StopReason stop_reason() const { return stop_reason_; }
  const std::string& stop_message() const { return stop_message_; }
  bool stopped() const { return stop_reason_ != StopReason::none; }
  bool in_interrupt_wait() const { return in_irq_wait_; }
  const LastAccess& last_access() const { return last_; }

 private:
  // tlm_quantumkeeper with this CPU's quantum instead of the global one.
  class QuantumKeeper : public tlm_utils::tlm_quantumkeeper {
   public:
    sc_core::sc_time quantum = sc_core::SC_ZERO_TIME;

   protected:
    sc_core::sc_time compute_local_quantum() override;
  };

  // sc_time_stamp(), read inline through the module's own context (the
  // kernel's call costs more than the read, and sc_get_curr_simcontext()'s
  // first-use branch keeps registers busy): a posted write looks at it.
  const sc_core::sc_time& kernel_time() const { return simcontext()->time_stamp(); }
  void run();  // SC_THREAD
  // A bus access through b_transport: the value read (a read) or `data`.
  std::uint32_t access(tlm::tlm_command cmd, std::uint64_t addr, std::uint32_t data, unsigned length);
  void rebind() { bind_(&ops_); }
  void wait_compute();  // strict: the compute time and posted writes so far, in SystemC time
  // A write through the posted-write target or, if it refuses, b_transport.
  void post_loosely_timed(std::uint64_t addr, std::uint32_t value);
  void post_strict(std::uint64_t addr, std::uint32_t value);
  // After a stop: true if the caller is to return at once; parks otherwise.
  bool halt_if_stopped();

  CpuOptions options_;
  sc_core::sc_time access_time_;
  QuantumKeeper qk_;
  gfx_hal_vp_ops ops_{};
  void (*bind_)(const gfx_hal_vp_ops*) = &gfx_hal_vp_bind;
  const gfx3d_scene_image* scene_ = nullptr;
  tlm::tlm_generic_payload tx_;
  std::function<int()> firmware_;
  bool running_ = false;
  std::optional<int> exit_code_;
  sc_core::sc_event load_event_;
  sc_core::sc_event done_event_;
  CpuStats stats_;
  PostedWrite posted_write_ = nullptr;
  void* posted_target_ = nullptr;
  sc_core::sc_time pending_compute_ = sc_core::SC_ZERO_TIME;  // strict
  std::function<std::string()> why_no_irq_;
  bool returns_after_stop_ = false;
  sc_core::sc_event never_;  // parks a stopped host firmware
  std::function<std::string()> describer_;
  std::function<std::string(std::uint64_t)> namer_;
  StopReason stop_reason_ = StopReason::none;
  std::string stop_message_;
  bool in_irq_wait_ = false;
  LastAccess last_;
};

}  // namespace gfx::cpu
