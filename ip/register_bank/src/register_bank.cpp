// SPDX-License-Identifier: Apache-2.0
// RegisterBank: the registers' behaviour, the interrupt (the bus plumbing is
// the Peripheral's).
#include "gfx/register_bank/register_bank.h"

#include <algorithm>
#include <cstring>

#include <fmt/format.h>

#include "gfx/log/log.h"

namespace gfx::register_bank {
namespace {

float as_float(std::uint32_t bits) {
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

// Module regs of the one logger (looked up once: it is asked at every access).
spdlog::logger& regs_log() {
  static spdlog::logger& logger = gfx::log::get("regs");
  return logger;
}

const char* matrix_name(unsigned matrix) {
  static const char* const names[] = {"WORLD", "VIEW", "PROJECTION", "SCREEN"};
  return matrix < 4 ? names[matrix] : "?";
}

}  // namespace

RegisterBank::RegisterBank(const sc_core::sc_module_name& name, AcceleratorPort& port,
                           const BankOptions& options)
    : Peripheral(name, options.base, GFX3D_REG_SPAN, options.access_delay, regs_log()), irq("irq"),
      port_(port), vertex_addr_(options.base + GFX3D_REG_VERTEX_X) {
  bind_callbacks();
  SC_METHOD(drive_irq);
  sensitive << irq_changed_;
}

// ---- behaviour of the registers ------------------------------------------

void RegisterBank::bind_callbacks() {
  control.on_write(&RegisterBank::write_control);
  status.on_read(&RegisterBank::read_status);
  error.on_write(&RegisterBank::write_error);
  irq_enable.on_write(&RegisterBank::write_irq_enable);
  irq_status.on_write(&RegisterBank::write_irq_status);
  matrix_sel.on_write(&RegisterBank::write_matrix_sel);
  matrix_data3.on_write(&RegisterBank::write_matrix_data3);
  color.on_write(&RegisterBank::write_color);
  background.on_write(&RegisterBank::write_background);
  clip_volume.on_write(&RegisterBank::write_clip_volume);
  clip_zmin.on_write(&RegisterBank::write_clip_zmin);
  vertex_w.on_write(&RegisterBank::write_vertex_w);
  frame_start.on_write(&RegisterBank::write_frame_start);
  frame_end.on_write(&RegisterBank::write_frame_end);
  strip_restart.on_write(&RegisterBank::write_strip_restart);
  cnt_vertices_in.on_read(&RegisterBank::read_counter<&Counters::vertices_in>);
  cnt_lines_in.on_read(&RegisterBank::read_counter<&Counters::lines_in>);
  cnt_lines_drawn.on_read(&RegisterBank::read_counter<&Counters::lines_drawn>);
  cnt_lines_clipped.on_read(&RegisterBank::read_counter<&Counters::lines_clipped>);
  cnt_lines_rejected.on_read(&RegisterBank::read_counter<&Counters::lines_rejected>);
  cnt_pixels_written.on_read(&RegisterBank::read_counter<&Counters::pixels_written>);
  cnt_float_overflow.on_read(&RegisterBank::read_counter<&Counters::float_overflow>);
  cnt_float_underflow.on_read(&RegisterBank::read_counter<&Counters::float_underflow>);
  cnt_float_invalid.on_read(&RegisterBank::read_counter<&Counters::float_invalid>);
  cnt_float_div_by_zero.on_read(&RegisterBank::read_counter<&Counters::float_div_by_zero>);
  cnt_frames_done.on_read(&RegisterBank::read_frames_done);
  zbt_data.on_read(&RegisterBank::read_zbt_data, /*side_effects=*/true);
  zbt_data.on_write(&RegisterBank::write_zbt_data);
  zbt_wdata_hi.on_write(&RegisterBank::write_zbt_wdata_hi);
  zbt_lanes.on_write(&RegisterBank::write_zbt_lanes);
}

// ---- the registers' callbacks ----------------------------------------------

std::uint32_t RegisterBank::read_status(sc_core::sc_time& delay) {
  // A bus read inside an open frame starts a drain check (a debug read does not).
  if (in_access() && frame_state_ == FrameState::open) port_.check_idle(delay);
  return status_bits();
}

void RegisterBank::write_error(std::uint32_t v, sc_core::sc_time&) { error.value &= ~v; }

void RegisterBank::write_irq_enable(std::uint32_t v, sc_core::sc_time&) {
  if (!defined_bits_only(irq_enable, v, GFX3D_IRQ_MASK, "FRAME_DONE [0], ERROR [1]")) return;
  irq_enable.value = v;
  update_irq();
}

void RegisterBank::write_irq_status(std::uint32_t v, sc_core::sc_time&) {
  irq_status.value &= ~v;
  update_irq();
}

void RegisterBank::write_matrix_sel(std::uint32_t v, sc_core::sc_time&) {
  if (!defined_bits_only(matrix_sel, v, GFX3D_MATRIX_SEL_WRITE_MASK,
                         "matrix [1:0] is 0-3, row [9:8] is 0-3; no matrix row is loaded until "
                         "MATRIX_SEL is written with a valid value")) {
    matrix_selected_ = false;
    return;
  }
  matrix_sel.value = v;
  matrix_selected_ = true;
}

void RegisterBank::write_matrix_data3(std::uint32_t v, sc_core::sc_time&) {
  matrix_data3.value = v;
  commit_matrix_row(v);
}

void RegisterBank::write_rgb666(Register& reg, std::uint32_t v) {
  if (defined_bits_only(reg, v, GFX3D_RGB666_MASK, "RGB 6:6:6 is [17:0]: r [17:12], g [11:6], b [5:0]; see GFX3D_RGB666"))
    reg.value = v;
}

void RegisterBank::write_color(std::uint32_t v, sc_core::sc_time&) { write_rgb666(color, v); }
void RegisterBank::write_background(std::uint32_t v, sc_core::sc_time&) { write_rgb666(background, v); }

void RegisterBank::write_clip_volume(std::uint32_t v, sc_core::sc_time&) {
  if (v >= GFX3D_CLIP_VOLUME_COUNT) {
    ++stats_.value_errors;
    misuse(clip_volume, true, v, GFX3D_ERR_VALUE, "no such clip volume (0 parallel, 1 perspective, 2 homogeneous): ignored");
    return;
  }
  clip_volume.value = v;
}

void RegisterBank::write_clip_zmin(std::uint32_t v, sc_core::sc_time&) {
  const float z = as_float(v);
  if (!(z > -1.0f && z <= 0.0f)) {  // also NaN
    ++stats_.value_errors;
    misuse(clip_zmin, true, v, GFX3D_ERR_VALUE,
           fmt::format("z_min = {}: must be in (-1, 0] (the front plane, between the back "
                       "plane z = -1 and the eye): ignored",
                       z));
    return;
  }
  clip_zmin.value = v;
}

void RegisterBank::write_vertex_w(std::uint32_t v, sc_core::sc_time& delay) {
  vertex_w.value = v;
  push_vertex(delay);
}

void RegisterBank::write_frame_start(std::uint32_t v, sc_core::sc_time&) { start_frame(v); }
void RegisterBank::write_frame_end(std::uint32_t v, sc_core::sc_time& delay) { end_frame(v, delay); }
void RegisterBank::write_strip_restart(std::uint32_t v, sc_core::sc_time& delay) { restart_strip(v, delay); }

template <std::uint64_t Counters::*Field>
std::uint32_t RegisterBank::read_counter(sc_core::sc_time&) {
  return static_cast<std::uint32_t>(port_.counters().*Field);  // mod 2^32
}

std::uint32_t RegisterBank::read_frames_done(sc_core::sc_time&) { return static_cast<std::uint32_t>(frames_done_); }

void RegisterBank::write_zbt_wdata_hi(std::uint32_t v, sc_core::sc_time&) {
  if (defined_bits_only(zbt_wdata_hi, v, GFX3D_ZBT_HI_MASK, "ZBT word bits [35:32] are [3:0]")) zbt_wdata_hi.value = v;
}

void RegisterBank::write_zbt_lanes(std::uint32_t v, sc_core::sc_time&) {
  if (defined_bits_only(zbt_lanes, v, GFX3D_ZBT_LANES_MASK, "four byte lanes, [3:0]")) zbt_lanes.value = v;
}

// ---- reset, frames, vertices, matrices ----------------------------------------

void RegisterBank::soft_reset() {
  for (Register* r : registers()) r->reset();
  frame_state_ = FrameState::idle;
  frames_done_ = 0;
  matrix_selected_ = true;
  frame_line_strip_ = false;
  frame_vertices_ = 0;
  port_.soft_reset();
  update_irq();
}

std::uint32_t RegisterBank::status_bits() const {
  const Status s = port_.status();
  std::uint32_t v = 0;
  if (s.busy || frame_state_ != FrameState::idle) v |= GFX3D_STATUS_BUSY;
  if (frame_state_ == FrameState::open) v |= GFX3D_STATUS_FRAME_ACTIVE;
  if (s.fifo_full) v |= GFX3D_STATUS_FIFO_FULL;
  if (error.value != 0) v |= GFX3D_STATUS_ERROR;
  if (frame_state_ == FrameState::idle || (frame_state_ == FrameState::open && s.idle)) v |= GFX3D_STATUS_IDLE;
  v |= std::min(s.fifo_level, 255u) << GFX3D_STATUS_FIFO_LEVEL_SHIFT;
  v |= (error.value & 0xFFu) << GFX3D_STATUS_ERRORS_SHIFT;
  return v;
}

void RegisterBank::commit_matrix_row(std::uint32_t value) {
  const std::uint32_t sel = matrix_sel.value;
  const unsigned matrix = (sel & GFX3D_MATRIX_SEL_MATRIX_MASK) >> GFX3D_MATRIX_SEL_MATRIX_SHIFT;
  const unsigned row = (sel & GFX3D_MATRIX_SEL_ROW_MASK) >> GFX3D_MATRIX_SEL_ROW_SHIFT;
  if (!matrix_selected_) {  // reported at the MATRIX_SEL write
    ++stats_.matrix_rows_refused;
    return;
  }
  if (frame_state_ != FrameState::idle && !drained()) {
    ++stats_.matrix_rows_refused;
    ++stats_.sequence_errors;
    misuse(matrix_data3, true, value, GFX3D_ERR_SEQUENCE,
           fmt::format("{} row {} not loaded: {} (matrices load between frames, or inside a frame "
                       "once STATUS.IDLE shows the pipeline drained: gfx3d_wait_idle)",
                       matrix_name(matrix), row,
                       frame_state_ == FrameState::open ? "a frame is open and vertices are in flight"
                                                        : "the frame is still drawing"));
    return;
  }
  if (frame_state_ != FrameState::idle) ++stats_.matrix_rows_in_frame;
  const std::array<float, 4> values = {as_float(matrix_data0.value), as_float(matrix_data1.value),
                                       as_float(matrix_data2.value), as_float(matrix_data3.value)};
  port_.load_matrix_row(static_cast<MatrixSel>(matrix), row, values);
  matrix_sel.value = GFX3D_MATRIX_SEL_VALUE(matrix, (row + 1) & 3u);
}

void RegisterBank::write_control(std::uint32_t v, sc_core::sc_time&) {
  if (!defined_bits_only(control, v, GFX3D_CONTROL_DEFINED_MASK, "CONTROL is [7:0]")) return;
  if (v & GFX3D_CONTROL_SOFT_RESET) {
    soft_reset();  // the other bits of this write are not applied
    return;
  }
  const std::uint32_t next = v & control.write_mask();
  constexpr std::uint32_t kMode = GFX3D_CONTROL_MODE_2D | GFX3D_CONTROL_LINE_STRIP | GFX3D_CONTROL_NORM_MASK;
  const bool mode_change = ((next ^ control.value) & kMode) != 0;
  if (!mode_change || frame_state_ == FrameState::idle) {  // latched at the next FRAME_START
    control.value = next;
    return;
  }
  if (!drained()) {
    ++stats_.sequence_errors;
    misuse(control, true, v, GFX3D_ERR_SEQUENCE,
           fmt::format("mode change inside a frame while {}: ignored (change the mode between frames, "
                       "or once STATUS.IDLE shows the pipeline drained: gfx3d_wait_idle)",
                       frame_state_ == FrameState::open ? "vertices are in flight" : "the frame is still drawing"));
    return;
  }
  control.value = next;
  frame_config_.mode_2d = (next & GFX3D_CONTROL_MODE_2D) != 0;
  frame_config_.line_strip = (next & GFX3D_CONTROL_LINE_STRIP) != 0;
  for (unsigned m = 0; m < 4; ++m) frame_config_.normalize[m] = (next & GFX3D_CONTROL_NORM(m)) != 0;
  frame_line_strip_ = frame_config_.line_strip;
  frame_vertices_ = 0;  // the pipeline is drained: line-list pairing starts afresh
  port_.set_frame_mode(frame_config_);
}

void RegisterBank::restart_strip(std::uint32_t value, sc_core::sc_time& delay) {
  const char* refused = nullptr;
  if (frame_state_ != FrameState::open) {
    refused = "outside an open frame: ignored";
  } else if (!frame_line_strip_) {
    refused = "in line-list mode (CONTROL.LINE_STRIP = 0 for this frame): ignored";
  }
  if (refused != nullptr) {
    ++stats_.sequence_errors;
    misuse(strip_restart, true, value, GFX3D_ERR_SEQUENCE, refused);
    return;
  }
  ++stats_.strip_restarts;
  port_.strip_restart(delay);
}

void RegisterBank::refuse_vertex() {
  const char* refused = "outside a frame (after FRAME_END, the frame is drawing): vertex refused";
  if (!(control.value & GFX3D_CONTROL_ENABLE)) {
    refused = "CONTROL.ENABLE = 0: vertex refused";
  } else if (frame_state_ == FrameState::idle) {
    refused = "outside a frame (no FRAME_START): vertex refused";
  }
  ++stats_.vertices_refused;
  ++stats_.sequence_errors;
  misuse(vertex_w, true, vertex_w.value, GFX3D_ERR_SEQUENCE, refused);
}

// Inline: post_vertex_w pushes every vertex through it.
inline void RegisterBank::push_vertex(sc_core::sc_time& delay) {
  if (!(control.value & GFX3D_CONTROL_ENABLE) || frame_state_ != FrameState::open) {
    refuse_vertex();
    return;
  }
  HostVertex v;
  v.x = as_float(vertex_x.value);
  v.y = as_float(vertex_y.value);
  v.z = as_float(vertex_z.value);
  v.w = as_float(vertex_w.value);
  v.color = color.value;
  ++stats_.vertices_pushed;
  ++frame_vertices_;
  port_.push_vertex(v, delay);
}

void RegisterBank::start_frame(std::uint32_t value) {
  const char* refused = nullptr;
  if (!(control.value & GFX3D_CONTROL_ENABLE)) {
    refused = "CONTROL.ENABLE = 0: ignored";
  } else if (frame_state_ == FrameState::open) {
    refused = "a frame is open (FRAME_END first): ignored";
  } else if (frame_state_ == FrameState::drawing) {
    refused = "the previous frame is not done (wait for FRAME_DONE): ignored";
  }
  if (refused != nullptr) {
    ++stats_.sequence_errors;
    misuse(frame_start, true, value, GFX3D_ERR_SEQUENCE, refused);
    return;
  }
  FrameConfig config;
  config.mode_2d = (control.value & GFX3D_CONTROL_MODE_2D) != 0;
  config.line_strip = (control.value & GFX3D_CONTROL_LINE_STRIP) != 0;
  for (unsigned m = 0; m < 4; ++m) config.normalize[m] = (control.value & GFX3D_CONTROL_NORM(m)) != 0;
  config.clip_volume = static_cast<ClipVolume>(clip_volume.value);
  config.clip_zmin = as_float(clip_zmin.value);
  config.background = background.value;
  frame_state_ = FrameState::open;
  frame_config_ = config;
  frame_line_strip_ = config.line_strip;
  frame_vertices_ = 0;
  port_.frame_start(config);
}

void RegisterBank::end_frame(std::uint32_t value, sc_core::sc_time& delay) {
  if (frame_state_ != FrameState::open) {
    ++stats_.sequence_errors;
    misuse(frame_end, true, value, GFX3D_ERR_SEQUENCE, "without an open frame: ignored");
    return;
  }
  if (!frame_line_strip_ && frame_vertices_ % 2 != 0) {
    ++stats_.sequence_errors;
    misuse(frame_end, true, value, GFX3D_ERR_SEQUENCE,
           fmt::format("{} vertices in line-list mode: the last one has no partner and is not "
                       "drawn (the frame ends as usual)",
                       frame_vertices_));
  }
  frame_state_ = FrameState::drawing;
  port_.frame_end(delay);  // may call notify_frame_done() at once
}

// ---- platform notifications, errors, interrupt ----------------------------

void RegisterBank::notify_frame_done() {
  if (frame_state_ != FrameState::drawing) {
    log(fmt::format("{}: {}: frame done reported with no frame drawing: ignored", name(),
                    ns(sc_core::sc_time_stamp())));
    return;
  }
  frame_state_ = FrameState::idle;
  ++frames_done_;
  if ((irq_status.value & irq_enable.value & GFX3D_IRQ_FRAME_DONE) != 0) {
    ++stats_.irq_overruns;
    raise_error(GFX3D_ERR_IRQ_OVERRUN,
                fmt::format("IRQ_STATUS at 0x{:08x}: frame {} done while FRAME_DONE of an earlier "
                            "frame is still pending (interrupt not acknowledged): FRAME_DONE stays "
                            "set, CNT_FRAMES_DONE counts every frame",
                            base() + GFX3D_REG_IRQ_STATUS, frames_done_));
  }
  set_irq_status(GFX3D_IRQ_FRAME_DONE);
}

void RegisterBank::notify_accelerator_error(const std::string& reason) {
  raise_error(GFX3D_ERR_ACCEL, "accelerator error: " + reason);
}

void RegisterBank::raise_error(std::uint32_t bits, const std::string& reason) {
  error.value |= bits & GFX3D_ERR_MASK;
  // Inside a bus access: the initiator's time of the access (as --log-regs
  // shows it; a loosely-timed CPU runs ahead of SystemC time).
  const sc_core::sc_time when = in_access() ? access_issued() : sc_core::sc_time_stamp();
  log(fmt::format("{}: {}: {}", name(), ns(when), reason));
  set_irq_status(GFX3D_IRQ_ERROR);
}

void RegisterBank::misuse(const Register& reg, bool write, std::uint32_t value, std::uint32_t bits,
                          const std::string& reason) {
  raise_error(bits, fmt::format("{} {} at 0x{:08x}: {}", reg.name(),
                                write ? fmt::format("write of 0x{:08x}", value) : std::string("read"),
                                base() + reg.offset(), reason));
}

bool RegisterBank::defined_bits_only(const Register& reg, std::uint32_t value, std::uint32_t defined,
                                     const char* layout) {
  const std::uint32_t reserved = value & ~defined;
  if (reserved == 0) return true;
  ++stats_.value_errors;
  misuse(reg, true, value, GFX3D_ERR_VALUE,
         fmt::format("reserved bits 0x{:08x} set ({}): ignored", reserved, layout));
  return false;
}

void RegisterBank::set_irq_status(std::uint32_t bits) {
  irq_status.value |= bits & GFX3D_IRQ_MASK;
  update_irq();
}

void RegisterBank::update_irq() {
  const bool level = (irq_status.value & irq_enable.value & GFX3D_IRQ_MASK) != 0;
  if (level == irq_level_) return;
  irq_level_ = level;
  // Immediate notification: drive_irq runs in this evaluation phase, so the
  // line is stable one delta after the access that changed it.
  irq_changed_.notify();
}

void RegisterBank::drive_irq() { irq.write(irq_level_); }

// ---- the bus: what the Peripheral's plumbing reports ------------------------

void RegisterBank::on_read_only_write(Register& reg, std::uint32_t value) {
  misuse(reg, true, value, GFX3D_ERR_RO_WRITE, "read-only register: ignored");
}

void RegisterBank::on_write_only_read(Register& reg) {
  misuse(reg, false, 0, GFX3D_ERR_WO_READ, "write-only register: reads 0, nothing is started or ended");
}

bool RegisterBank::post_vertex_write(std::uint64_t addr, std::uint32_t value, sc_core::sc_time& delay) {
  return post_vertex_write(this, addr, value, delay);
}

bool RegisterBank::post_vertex_write(void* target, std::uint64_t addr, std::uint32_t value, sc_core::sc_time& delay) {
  static_assert(GFX3D_REG_VERTEX_Y - GFX3D_REG_VERTEX_X == 4 && GFX3D_REG_VERTEX_Z - GFX3D_REG_VERTEX_X == 8 &&
                    GFX3D_REG_VERTEX_W - GFX3D_REG_VERTEX_X == 12,
                "VERTEX_X.._W are four words in a row");
  RegisterBank& bank = *static_cast<RegisterBank*>(target);
  // The offset from VERTEX_X is 0, 4, 8 or 12 (it wraps when addr < VERTEX_X).
  const std::uint64_t at = addr - bank.vertex_addr_;
  if ((at & ~std::uint64_t{12}) != 0) return false;
  if (bank.watched()) return bank.post_write(addr, value, delay);  // the observer's record, the debug line
  if (at == 12) return bank.post_vertex_w(value, delay);
  // VERTEX_X.._Z are plain storage: nothing to report, nothing to wait for.
  delay += bank.access_delay();
  ++bank.stats_.writes;
  bank.vertex_xyz_[at / 4]->store(value);
  bank.count_access();
  return true;
}

bool RegisterBank::post_vertex_w(std::uint32_t value, sc_core::sc_time& delay) {
  // As b_transport: a misuse the push reports is dated at the access's issue.
  const AccessScope scope(*this, simcontext()->time_stamp() + delay);
  delay += access_delay();
  ++stats_.writes;
  vertex_w.store(value);  // write_vertex_w's store, then its push
  push_vertex(delay);
  count_access();
  return true;
}

}  // namespace gfx::register_bank
