// The accelerator's memory-mapped register bank: a TLM-2.0 target
// (b_transport, transport_dbg) at a configurable base address whose register
// map is firmware_stubs/include/gfx3d_regs.h, the same header the C driver
// uses. It drives the accelerator through AcceleratorPort and raises its
// interrupt output for frame done and errors (gated by IRQ_ENABLE).
//
// Bus rules: the bank decodes absolute addresses [base, base + 0x1000) (give
// base 0 behind a router that strips it). Data is a host-endian uint32.
// Only 4-byte, 4-byte-aligned accesses without byte enables or streaming
// reach a register; everything else gets an error response
// (TLM_ADDRESS_ERROR_RESPONSE: outside the bank, misaligned, no register at
// the offset; TLM_BURST_ERROR_RESPONSE: length or streaming width not 4;
// TLM_BYTE_ENABLE_ERROR_RESPONSE: byte enables), sets ERROR.BUS and writes
// one log line naming the address and the reason. A write to a read-only
// register is answered TLM_OK_RESPONSE and ignored, as a hardware bank
// would, but sets ERROR.RO_WRITE (so the ERROR interrupt can report it) and
// logs one line. Every error event also sets IRQ_STATUS.ERROR.
//
// Firmware misuse (the "Misuse" rules of gfx3d_regs.h, table in
// docs/firmware_misuse.md): a command out of sequence, a reserved bit or
// value, a read of a write-only register, a ZBT window access out of range,
// an unacknowledged frame-done interrupt. Each is answered OK, sets its
// ERROR bit and IRQ_STATUS.ERROR, writes exactly one log line
// "<bank>: <time>: <REGISTER> <write of 0x..|read> at 0x<address>: <reason>"
// and changes nothing else unless the rule says so.
//
// transport_dbg reads any run of whole registers without side effects (a
// register whose read has side effects shows its last value) and writes
// read/write and write-one-to-clear registers' storage without callbacks;
// it stops at the first unmapped, read-only or write-only register and
// returns the bytes transferred.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include "gfx/register_bank/accelerator_port.h"
#include "gfx/register_bank/register.h"
#include "gfx3d_regs.h"
#include "xparameters.h"

namespace gfx::register_bank {

struct BankOptions {
  std::uint64_t base = XPAR_GFX3D_0_BASEADDR;
  // Added to the delay of every bus access (the bank's own response time).
  sc_core::sc_time access_delay = sc_core::SC_ZERO_TIME;
};

// One register access, as seen by the access observer and the log.
struct AccessRecord {
  sc_core::sc_time time;  // when the initiator issued it (its local time)
  bool write = false;
  std::uint32_t offset = 0;
  const char* name = "";
  std::uint32_t value = 0;  // written or read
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

struct BankStats {
  std::uint64_t reads = 0;            // bus reads that reached a register
  std::uint64_t writes = 0;           // bus writes that reached a register (RO included)
  std::uint64_t bus_errors = 0;       // accesses answered with an error response
  std::uint64_t ro_writes = 0;        // writes to read-only registers
  std::uint64_t sequence_errors = 0;  // refused commands (GFX3D_ERR_SEQUENCE)
  std::uint64_t vertices_pushed = 0;  // vertices handed to the port
  std::uint64_t vertices_refused = 0; // VERTEX_W outside a frame or while disabled
  std::uint64_t value_errors = 0;     // writes refused for a reserved bit or value (GFX3D_ERR_VALUE)
  std::uint64_t wo_reads = 0;         // reads of write-only registers
  std::uint64_t zbt_range_errors = 0; // ZBT_DATA accesses beyond the window
  std::uint64_t irq_overruns = 0;     // frame done while FRAME_DONE pending and enabled
  std::uint64_t matrix_rows_refused = 0; // MATRIX_DATA3 commits not loaded (in flight, bad MATRIX_SEL)
  std::uint64_t matrix_rows_in_frame = 0; // MATRIX_DATA3 commits accepted inside a frame (drained)
  std::uint64_t strip_restarts = 0;       // STRIP_RESTART writes passed to the pipeline
  std::uint64_t debug_accesses = 0;   // transport_dbg calls
};

enum class FrameState {
  idle,     // no frame: FRAME_START accepted
  open,     // after FRAME_START: vertices accepted
  drawing,  // after FRAME_END, until notify_frame_done()
};

class RegisterBank : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<RegisterBank> bus;
  sc_core::sc_out<bool> irq;  // level: IRQ_STATUS & IRQ_ENABLE != 0

  Register id{"ID", GFX3D_REG_ID, Access::ro, GFX3D_ID_VALUE};
  Register version{"VERSION", GFX3D_REG_VERSION, Access::ro, GFX3D_VERSION_VALUE};
  Register control{"CONTROL", GFX3D_REG_CONTROL, Access::rw, GFX3D_CONTROL_RESET,
                   GFX3D_CONTROL_WRITE_MASK};
  Register status{"STATUS", GFX3D_REG_STATUS, Access::ro};
  Register error{"ERROR", GFX3D_REG_ERROR, Access::w1c, 0, GFX3D_ERR_MASK};
  Register irq_enable{"IRQ_ENABLE", GFX3D_REG_IRQ_ENABLE, Access::rw, 0, GFX3D_IRQ_MASK};
  Register irq_status{"IRQ_STATUS", GFX3D_REG_IRQ_STATUS, Access::w1c, 0, GFX3D_IRQ_MASK};
  Register matrix_sel{"MATRIX_SEL", GFX3D_REG_MATRIX_SEL, Access::rw, 0, GFX3D_MATRIX_SEL_WRITE_MASK};
  Register matrix_data0{"MATRIX_DATA0", GFX3D_REG_MATRIX_DATA0, Access::rw};
  Register matrix_data1{"MATRIX_DATA1", GFX3D_REG_MATRIX_DATA1, Access::rw};
  Register matrix_data2{"MATRIX_DATA2", GFX3D_REG_MATRIX_DATA2, Access::rw};
  Register matrix_data3{"MATRIX_DATA3", GFX3D_REG_MATRIX_DATA3, Access::rw};
  Register color{"COLOR", GFX3D_REG_COLOR, Access::rw, GFX3D_COLOR_RESET, GFX3D_RGB666_MASK};
  Register background{"BACKGROUND", GFX3D_REG_BACKGROUND, Access::rw, GFX3D_BACKGROUND_RESET,
                      GFX3D_RGB666_MASK};
  Register clip_volume{"CLIP_VOLUME", GFX3D_REG_CLIP_VOLUME, Access::rw, GFX3D_CLIP_VOLUME_RESET};
  Register clip_zmin{"CLIP_ZMIN", GFX3D_REG_CLIP_ZMIN, Access::rw, GFX3D_CLIP_ZMIN_RESET};
  Register vertex_x{"VERTEX_X", GFX3D_REG_VERTEX_X, Access::rw};
  Register vertex_y{"VERTEX_Y", GFX3D_REG_VERTEX_Y, Access::rw};
  Register vertex_z{"VERTEX_Z", GFX3D_REG_VERTEX_Z, Access::rw};
  Register vertex_w{"VERTEX_W", GFX3D_REG_VERTEX_W, Access::rw, 0x3F800000u};  // 1.0f
  Register frame_start{"FRAME_START", GFX3D_REG_FRAME_START, Access::wo};
  Register frame_end{"FRAME_END", GFX3D_REG_FRAME_END, Access::wo};
  Register strip_restart{"STRIP_RESTART", GFX3D_REG_STRIP_RESTART, Access::wo};
  Register cnt_vertices_in{"CNT_VERTICES_IN", GFX3D_REG_CNT_VERTICES_IN, Access::ro};
  Register cnt_lines_in{"CNT_LINES_IN", GFX3D_REG_CNT_LINES_IN, Access::ro};
  Register cnt_lines_drawn{"CNT_LINES_DRAWN", GFX3D_REG_CNT_LINES_DRAWN, Access::ro};
  Register cnt_lines_clipped{"CNT_LINES_CLIPPED", GFX3D_REG_CNT_LINES_CLIPPED, Access::ro};
  Register cnt_lines_rejected{"CNT_LINES_REJECTED", GFX3D_REG_CNT_LINES_REJECTED, Access::ro};
  Register cnt_pixels_written{"CNT_PIXELS_WRITTEN", GFX3D_REG_CNT_PIXELS_WRITTEN, Access::ro};
  Register cnt_float_overflow{"CNT_FLOAT_OVERFLOW", GFX3D_REG_CNT_FLOAT_OVERFLOW, Access::ro};
  Register cnt_float_underflow{"CNT_FLOAT_UNDERFLOW", GFX3D_REG_CNT_FLOAT_UNDERFLOW, Access::ro};
  Register cnt_float_invalid{"CNT_FLOAT_INVALID", GFX3D_REG_CNT_FLOAT_INVALID, Access::ro};
  Register cnt_float_div_by_zero{"CNT_FLOAT_DIV_BY_ZERO", GFX3D_REG_CNT_FLOAT_DIV_BY_ZERO,
                                 Access::ro};
  Register cnt_frames_done{"CNT_FRAMES_DONE", GFX3D_REG_CNT_FRAMES_DONE, Access::ro};
  Register zbt_addr{"ZBT_ADDR", GFX3D_REG_ZBT_ADDR, Access::rw, 0};  // all 32 bits (range-checked at ZBT_DATA)
  Register zbt_data{"ZBT_DATA", GFX3D_REG_ZBT_DATA, Access::rw};
  Register zbt_wdata_hi{"ZBT_WDATA_HI", GFX3D_REG_ZBT_WDATA_HI, Access::rw, 0, GFX3D_ZBT_HI_MASK};
  Register zbt_rdata_hi{"ZBT_RDATA_HI", GFX3D_REG_ZBT_RDATA_HI, Access::ro};
  Register zbt_lanes{"ZBT_LANES", GFX3D_REG_ZBT_LANES, Access::rw, GFX3D_ZBT_LANES_RESET,
                     GFX3D_ZBT_LANES_MASK};

  RegisterBank(const sc_core::sc_module_name& name, AcceleratorPort& port,
               const BankOptions& options = {});
  SC_HAS_PROCESS(RegisterBank);

  // The platform tells the bank: the frame after FRAME_END is completely in
  // the frame buffer (sets IRQ_STATUS.FRAME_DONE); or the pipeline failed
  // (sets ERROR.ACCEL and IRQ_STATUS.ERROR). Callable from any process.
  void notify_frame_done();
  void notify_accelerator_error(const std::string& reason);

  // Observation.
  // Called for every register access that reached a register.
  void set_access_observer(std::function<void(const AccessRecord&)> observer) {
    observer_ = std::move(observer);
  }
  const BankStats& stats() const { return stats_; }
  const std::vector<Register*>& registers() const { return registers_; }  // declared order
  Register* find(std::uint32_t offset) const;
  std::uint64_t base() const { return options_.base; }
  bool irq_level() const { return irq_level_; }
  FrameState frame_state() const { return frame_state_; }
  // False after a MATRIX_SEL write with reserved bits, until a valid one.
  bool matrix_selected() const { return matrix_selected_; }
  // Words the ZBT window reaches: the ZBT's size, at most 2^20 (mblaze_addr).
  std::uint32_t zbt_window_words() const;

 private:
  void b_transport(tlm::tlm_generic_payload& tx, sc_core::sc_time& delay);
  unsigned int transport_dbg(tlm::tlm_generic_payload& tx);
  void drive_irq();  // SC_METHOD: the only writer of irq

  void bind_callbacks();
  void soft_reset();
  void raise_error(std::uint32_t bits, const std::string& reason);
  // A misuse of `reg` by a bus write of `value` (or a read): raise_error with
  // the register's name and address in front of the reason.
  void misuse(const Register& reg, bool write, std::uint32_t value, std::uint32_t bits,
              const std::string& reason);
  // False (and a GFX3D_ERR_VALUE misuse) if `value` sets a bit outside `defined`.
  bool defined_bits_only(const Register& reg, std::uint32_t value, std::uint32_t defined,
                         const char* layout);
  void set_irq_status(std::uint32_t bits);
  void update_irq();
  void log(const std::string& line) const;
  std::uint32_t read_status() const;
  std::uint32_t read_counter(std::uint64_t Counters::*field) const;
  void commit_matrix_row(std::uint32_t value);
  void push_vertex(sc_core::sc_time& delay);
  void start_frame(std::uint32_t value);
  void end_frame(std::uint32_t value, sc_core::sc_time& delay);
  void write_control(std::uint32_t value);
  void restart_strip(std::uint32_t value, sc_core::sc_time& delay);
  // Inside an open frame: every vertex pushed so far drawn or dropped.
  bool drained() const { return frame_state_ == FrameState::open && port_.status().idle; }
  std::uint32_t zbt_read(sc_core::sc_time& delay);
  void zbt_write(std::uint32_t low, sc_core::sc_time& delay);

  AcceleratorPort& port_;
  BankOptions options_;
  std::vector<Register*> registers_;
  std::vector<Register*> by_word_;  // offset / 4 -> register or nullptr
  std::function<void(const AccessRecord&)> observer_;
  BankStats stats_;
  FrameState frame_state_ = FrameState::idle;
  bool matrix_selected_ = true;      // MATRIX_SEL holds a valid selection
  bool frame_line_strip_ = false;    // latched at FRAME_START (or a drained mode change)
  FrameConfig frame_config_;         // the open frame's
  std::uint64_t frame_vertices_ = 0; // vertices pushed in the open frame
  bool in_access_ = false;           // inside b_transport
  sc_core::sc_time access_issued_;   // the initiator's time of that access
  std::uint64_t frames_done_ = 0;
  bool irq_level_ = false;
  sc_core::sc_event irq_changed_;
};

}  // namespace gfx::register_bank
