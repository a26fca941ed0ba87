// SPDX-License-Identifier: Apache-2.0
// The accelerator's memory-mapped register bank: a TLM-2.0 target
// (b_transport, transport_dbg) at a configurable base address whose register
// map is firmware_stubs/include/gfx3d_regs.h, the same header the C driver
// uses. It drives the accelerator through AcceleratorPort and raises its
// interrupt output for frame done and errors (gated by IRQ_ENABLE).
//
// The bus plumbing (decoding, error responses, the access log, debug
// access) is its base, Peripheral (peripheral.h): the bank's span is
// GFX3D_REG_SPAN; an error response also sets ERROR.BUS, a write to a
// read-only register ERROR.RO_WRITE, a read of a write-only one
// ERROR.WO_READ, each with one log line, and every error event sets
// IRQ_STATUS.ERROR. Its registers are members made from the register map's
// list (GFX3D_REGISTERS), each with its own member-function callbacks.
//
// Firmware misuse (the "Misuse" rules of gfx3d_regs.h, table in
// docs/firmware_misuse.md): a command out of sequence, a reserved bit or
// value, a read of a write-only register, a ZBT window access out of range,
// an unacknowledged frame-done interrupt. Each is answered OK, sets its
// ERROR bit and IRQ_STATUS.ERROR, writes exactly one log line
// "<bank>: <time>: <REGISTER> <write of 0x..|read> at 0x<address>: <reason>"
// and changes nothing else unless the rule says so.
//
// A debug write (transport_dbg) moves the irq line as a bus write would.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>

#include "gfx/register_bank/accelerator_port.h"
#include "gfx/register_bank/peripheral.h"
#include "gfx/register_bank/register.h"
#include "gfx3d_regs.h"
#include "xparameters.h"

namespace gfx::register_bank {

struct BankOptions {
  std::uint64_t base = XPAR_GFX3D_0_BASEADDR;
  // Added to the delay of every bus access (the bank's own response time).
  sc_core::sc_time access_delay = sc_core::SC_ZERO_TIME;
};

// Log module `regs` (gfx/log/log.h): misuse at warn, every access at debug
// (vp run --log-regs), as access_line() writes it: the time in ns with
// decimals, W or R, the register, the value in hex and, for the float32
// registers (MATRIX_DATA0..3, CLIP_ZMIN, VERTEX_X..W), decoded beside it.
std::string access_line(const AccessRecord& access);
// A time as vp's logs give it: nanoseconds with three decimals ("5.897 ns").
std::string ns(const sc_core::sc_time& t);
// The float32 registers.
bool holds_float(std::uint32_t offset);

// The bus counts (reads, writes, bus_errors, ro_writes, wo_reads,
// debug_accesses) and the bank's own.
struct BankStats : PeripheralStats {
  std::uint64_t sequence_errors = 0;  // refused commands (GFX3D_ERR_SEQUENCE)
  std::uint64_t vertices_pushed = 0;  // vertices handed to the port
  std::uint64_t vertices_refused = 0; // VERTEX_W outside a frame or while disabled
  std::uint64_t value_errors = 0;     // writes refused for a reserved bit or value (GFX3D_ERR_VALUE)
  std::uint64_t zbt_range_errors = 0; // ZBT_DATA accesses beyond the window
  std::uint64_t irq_overruns = 0;     // frame done while FRAME_DONE pending and enabled
  std::uint64_t matrix_rows_refused = 0; // MATRIX_DATA3 commits not loaded (in flight, bad MATRIX_SEL)
  std::uint64_t matrix_rows_in_frame = 0; // MATRIX_DATA3 commits accepted inside a frame (drained)
  std::uint64_t strip_restarts = 0;       // STRIP_RESTART writes passed to the pipeline
};

enum class FrameState {
  idle,     // no frame: FRAME_START accepted
  open,     // after FRAME_START: vertices accepted
  drawing,  // after FRAME_END, until notify_frame_done()
};

class RegisterBank : public Peripheral {
 public:
  sc_core::sc_out<bool> irq;  // level: IRQ_STATUS & IRQ_ENABLE != 0

  // The registers, one member each (id, version, control, ...), in the
  // list's order; each adds itself to the bank.
#define GFX3D_REGISTER_MEMBER_(NAME, member, offset, access, reset, write_mask) \
  Register member{*this, #NAME, GFX3D_REG_##NAME, Access::access, reset, write_mask};
  GFX3D_REGISTERS(GFX3D_REGISTER_MEMBER_)
#undef GFX3D_REGISTER_MEMBER_

  RegisterBank(const sc_core::sc_module_name& name, AcceleratorPort& port,
               const BankOptions& options = {});
  SC_HAS_PROCESS(RegisterBank);

  // The platform tells the bank: the frame after FRAME_END is completely in
  // the frame buffer (sets IRQ_STATUS.FRAME_DONE); or the pipeline failed
  // (sets ERROR.ACCEL and IRQ_STATUS.ERROR). Callable from any process.
  void notify_frame_done();
  void notify_accelerator_error(const std::string& reason);

  // The vertex registers' posted-write fast path (gfx::cpu::Cpu::PostedWrite):
  // a write of VERTEX_X, _Y, _Z or _W at `addr` with the effects of a bus
  // write (the access delay, the counts, the store, W's push, the access
  // counter), decoded by the bank itself: the CPU writes these four words
  // for every vertex. While watched() (an observer or the debug log),
  // Peripheral::post_write. False for any other address: that goes through
  // b_transport.
  bool post_vertex_write(std::uint64_t addr, std::uint32_t value, sc_core::sc_time& delay);
  // The same as a plain function (gfx::cpu::Cpu::set_posted_write): `target` is the bank.
  static bool post_vertex_write(void* target, std::uint64_t addr, std::uint32_t value, sc_core::sc_time& delay);

  // Observation: set_access_observer, registers(), find() are the
  // Peripheral's; the log is module regs.
  const BankStats& stats() const { return stats_; }
  bool irq_level() const { return irq_level_; }
  FrameState frame_state() const { return frame_state_; }
  // False after a MATRIX_SEL write with reserved bits, until a valid one.
  bool matrix_selected() const { return matrix_selected_; }
  // Words the ZBT window reaches: the ZBT's size, at most 2^20 (mblaze_addr).
  std::uint32_t zbt_window_words() const;

 private:
  // Peripheral
  PeripheralStats& bus_stats() override { return stats_; }
  void on_bus_error(const std::string& what) override { raise_error(GFX3D_ERR_BUS, what); }
  void on_read_only_write(Register& reg, std::uint32_t value) override;
  void on_write_only_read(Register& reg) override;
  void on_debug_write() override { update_irq(); }
  std::string access_line(const AccessRecord& access) const override { return register_bank::access_line(access); }

  void drive_irq();  // SC_METHOD: the only writer of irq
  void bind_callbacks();

  // The registers' callbacks (bound in bind_callbacks).
  void write_control(std::uint32_t value, sc_core::sc_time& delay);
  std::uint32_t read_status(sc_core::sc_time& delay);
  void write_error(std::uint32_t value, sc_core::sc_time& delay);
  void write_irq_enable(std::uint32_t value, sc_core::sc_time& delay);
  void write_irq_status(std::uint32_t value, sc_core::sc_time& delay);
  void write_matrix_sel(std::uint32_t value, sc_core::sc_time& delay);
  void write_matrix_data3(std::uint32_t value, sc_core::sc_time& delay);
  void write_color(std::uint32_t value, sc_core::sc_time& delay);
  void write_background(std::uint32_t value, sc_core::sc_time& delay);
  void write_clip_volume(std::uint32_t value, sc_core::sc_time& delay);
  void write_clip_zmin(std::uint32_t value, sc_core::sc_time& delay);
  void write_vertex_w(std::uint32_t value, sc_core::sc_time& delay);
  void write_frame_start(std::uint32_t value, sc_core::sc_time& delay);
  void write_frame_end(std::uint32_t value, sc_core::sc_time& delay);
  void write_strip_restart(std::uint32_t value, sc_core::sc_time& delay);
  template <std::uint64_t Counters::*Field>
  std::uint32_t read_counter(sc_core::sc_time& delay);  // CNT_*: the pipeline's, mod 2^32
  std::uint32_t read_frames_done(sc_core::sc_time& delay);
  std::uint32_t read_zbt_data(sc_core::sc_time& delay);
  void write_zbt_data(std::uint32_t value, sc_core::sc_time& delay);
  void write_zbt_wdata_hi(std::uint32_t value, sc_core::sc_time& delay);
  void write_zbt_lanes(std::uint32_t value, sc_core::sc_time& delay);

  void soft_reset();
  void raise_error(std::uint32_t bits, const std::string& reason);
  // A misuse of `reg` by a bus write of `value` (or a read): raise_error with
  // the register's name and address in front of the reason.
  void misuse(const Register& reg, bool write, std::uint32_t value, std::uint32_t bits,
              const std::string& reason);
  // False (and a GFX3D_ERR_VALUE misuse) if `value` sets a bit outside `defined`.
  bool defined_bits_only(const Register& reg, std::uint32_t value, std::uint32_t defined,
                         const char* layout);
  // COLOR, BACKGROUND: stored unless a bit above RGB 6:6:6 is set.
  void write_rgb666(Register& reg, std::uint32_t value);
  void set_irq_status(std::uint32_t bits);
  void update_irq();
  std::uint32_t status_bits() const;
  void commit_matrix_row(std::uint32_t value);
  void push_vertex(sc_core::sc_time& delay);
  void refuse_vertex();  // push_vertex outside an open frame or while disabled
  // post_vertex_write of VERTEX_W (its push may report a misuse or stall).
  bool post_vertex_w(std::uint32_t value, sc_core::sc_time& delay);
  void start_frame(std::uint32_t value);
  void end_frame(std::uint32_t value, sc_core::sc_time& delay);
  void restart_strip(std::uint32_t value, sc_core::sc_time& delay);
  // Inside an open frame: every vertex pushed so far drawn or dropped.
  bool drained() const { return frame_state_ == FrameState::open && port_.status().idle; }

  AcceleratorPort& port_;
  BankStats stats_;
  std::uint64_t vertex_addr_;  // VERTEX_X's bus address
  Register* const vertex_xyz_[3] = {&vertex_x, &vertex_y, &vertex_z};
  FrameState frame_state_ = FrameState::idle;
  bool matrix_selected_ = true;      // MATRIX_SEL holds a valid selection
  bool frame_line_strip_ = false;    // latched at FRAME_START (or a drained mode change)
  FrameConfig frame_config_;         // the open frame's
  std::uint64_t frame_vertices_ = 0; // vertices pushed in the open frame
  std::uint64_t frames_done_ = 0;
  bool irq_level_ = false;
  sc_core::sc_event irq_changed_;
};

}  // namespace gfx::register_bank
