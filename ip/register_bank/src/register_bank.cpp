// RegisterBank: bus decoding, the registers' behaviour, the interrupt.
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

const char* matrix_name(unsigned matrix) {
  static const char* const names[] = {"WORLD", "VIEW", "PROJECTION", "SCREEN"};
  return matrix < 4 ? names[matrix] : "?";
}

// Module regs of the one logger (looked up once: it is asked at every access).
spdlog::logger& regs_log() {
  static spdlog::logger& logger = gfx::log::get("regs");
  return logger;
}

const char* command_name(tlm::tlm_command cmd) {
  return cmd == tlm::TLM_WRITE_COMMAND ? "write" : "read";
}

const char* response_name(tlm::tlm_response_status response) {
  switch (response) {
    case tlm::TLM_ADDRESS_ERROR_RESPONSE: return "TLM_ADDRESS_ERROR_RESPONSE";
    case tlm::TLM_BURST_ERROR_RESPONSE: return "TLM_BURST_ERROR_RESPONSE";
    case tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE: return "TLM_BYTE_ENABLE_ERROR_RESPONSE";
    default: return "TLM error response";
  }
}

}  // namespace

RegisterBank::RegisterBank(const sc_core::sc_module_name& name, AcceleratorPort& port,
                           const BankOptions& options)
    : sc_module(name), bus("bus"), irq("irq"), port_(port), options_(options) {
  registers_ = {&id,
                &version,
                &control,
                &status,
                &error,
                &irq_enable,
                &irq_status,
                &matrix_sel,
                &matrix_data0,
                &matrix_data1,
                &matrix_data2,
                &matrix_data3,
                &color,
                &background,
                &clip_volume,
                &clip_zmin,
                &vertex_x,
                &vertex_y,
                &vertex_z,
                &vertex_w,
                &frame_start,
                &frame_end,
                &strip_restart,
                &cnt_vertices_in,
                &cnt_lines_in,
                &cnt_lines_drawn,
                &cnt_lines_clipped,
                &cnt_lines_rejected,
                &cnt_pixels_written,
                &cnt_float_overflow,
                &cnt_float_underflow,
                &cnt_float_invalid,
                &cnt_float_div_by_zero,
                &cnt_frames_done,
                &zbt_addr,
                &zbt_data,
                &zbt_wdata_hi,
                &zbt_rdata_hi,
                &zbt_lanes};
  by_word_.assign(GFX3D_REG_SPAN / 4, nullptr);
  for (Register* r : registers_) {
    sc_assert(r->offset() % 4 == 0 && r->offset() < GFX3D_REG_SPAN);
    sc_assert(by_word_[r->offset() / 4] == nullptr);  // two registers at one offset
    by_word_[r->offset() / 4] = r;
  }
  bind_callbacks();

  bus.register_b_transport(this, &RegisterBank::b_transport);
  bus.register_transport_dbg(this, &RegisterBank::transport_dbg);
  SC_METHOD(drive_irq);
  sensitive << irq_changed_;
}

Register* RegisterBank::find(std::uint32_t offset) const {
  if (offset % 4 != 0 || offset >= GFX3D_REG_SPAN) return nullptr;
  return by_word_[offset / 4];
}

// ---- behaviour of the registers ------------------------------------------

void RegisterBank::bind_callbacks() {
  using sc_core::sc_time;
  control.on_write([this](std::uint32_t v, sc_time&) { write_control(v); });
  status.on_read([this](sc_time& delay) {
    // A bus read inside an open frame starts a drain check (a debug read does not).
    if (in_access_ && frame_state_ == FrameState::open) port_.check_idle(delay);
    return read_status();
  });
  error.on_write([this](std::uint32_t v, sc_time&) { error.value &= ~v; });
  irq_enable.on_write([this](std::uint32_t v, sc_time&) {
    if (!defined_bits_only(irq_enable, v, GFX3D_IRQ_MASK, "FRAME_DONE [0], ERROR [1]")) return;
    irq_enable.value = v;
    update_irq();
  });
  irq_status.on_write([this](std::uint32_t v, sc_time&) {
    irq_status.value &= ~v;
    update_irq();
  });
  matrix_sel.on_write([this](std::uint32_t v, sc_time&) {
    if (!defined_bits_only(matrix_sel, v, GFX3D_MATRIX_SEL_WRITE_MASK,
                           "matrix [1:0] is 0-3, row [9:8] is 0-3; no matrix row is loaded until "
                           "MATRIX_SEL is written with a valid value")) {
      matrix_selected_ = false;
      return;
    }
    matrix_sel.value = v;
    matrix_selected_ = true;
  });
  matrix_data3.on_write([this](std::uint32_t v, sc_time&) {
    matrix_data3.value = v;
    commit_matrix_row(v);
  });
  const auto rgb666 = [this](Register& reg) {
    reg.on_write([this, &reg](std::uint32_t v, sc_time&) {
      if (defined_bits_only(reg, v, GFX3D_RGB666_MASK,
                            "RGB 6:6:6 is [17:0]: r [17:12], g [11:6], b [5:0]; see GFX3D_RGB666")) {
        reg.value = v;
      }
    });
  };
  rgb666(color);
  rgb666(background);
  clip_volume.on_write([this](std::uint32_t v, sc_time&) {
    if (v >= GFX3D_CLIP_VOLUME_COUNT) {
      ++stats_.value_errors;
      misuse(clip_volume, true, v, GFX3D_ERR_VALUE,
             "no such clip volume (0 parallel, 1 perspective, 2 homogeneous): ignored");
      return;
    }
    clip_volume.value = v;
  });
  clip_zmin.on_write([this](std::uint32_t v, sc_time&) {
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
  });
  vertex_w.on_write([this](std::uint32_t v, sc_time& delay) {
    vertex_w.value = v;
    push_vertex(delay);
  });
  frame_start.on_write([this](std::uint32_t v, sc_time&) { start_frame(v); });
  frame_end.on_write([this](std::uint32_t v, sc_time& delay) { end_frame(v, delay); });
  strip_restart.on_write([this](std::uint32_t v, sc_time& delay) { restart_strip(v, delay); });

  const std::pair<Register*, std::uint64_t Counters::*> counters[] = {
      {&cnt_vertices_in, &Counters::vertices_in},
      {&cnt_lines_in, &Counters::lines_in},
      {&cnt_lines_drawn, &Counters::lines_drawn},
      {&cnt_lines_clipped, &Counters::lines_clipped},
      {&cnt_lines_rejected, &Counters::lines_rejected},
      {&cnt_pixels_written, &Counters::pixels_written},
      {&cnt_float_overflow, &Counters::float_overflow},
      {&cnt_float_underflow, &Counters::float_underflow},
      {&cnt_float_invalid, &Counters::float_invalid},
      {&cnt_float_div_by_zero, &Counters::float_div_by_zero},
  };
  for (const auto& [reg, field] : counters) {
    reg->on_read([this, field = field](sc_time&) { return read_counter(field); });
  }
  cnt_frames_done.on_read([this](sc_time&) { return static_cast<std::uint32_t>(frames_done_); });

  zbt_data.on_read([this](sc_time& delay) { return zbt_read(delay); }, /*side_effects=*/true);
  zbt_data.on_write([this](std::uint32_t v, sc_time& delay) { zbt_write(v, delay); });
  zbt_wdata_hi.on_write([this](std::uint32_t v, sc_time&) {
    if (defined_bits_only(zbt_wdata_hi, v, GFX3D_ZBT_HI_MASK, "ZBT word bits [35:32] are [3:0]")) {
      zbt_wdata_hi.value = v;
    }
  });
  zbt_lanes.on_write([this](std::uint32_t v, sc_time&) {
    if (defined_bits_only(zbt_lanes, v, GFX3D_ZBT_LANES_MASK, "four byte lanes, [3:0]")) {
      zbt_lanes.value = v;
    }
  });
}

void RegisterBank::soft_reset() {
  for (Register* r : registers_) r->reset();
  frame_state_ = FrameState::idle;
  frames_done_ = 0;
  matrix_selected_ = true;
  frame_line_strip_ = false;
  frame_vertices_ = 0;
  port_.soft_reset();
  update_irq();
}

std::uint32_t RegisterBank::read_status() const {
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

std::uint32_t RegisterBank::read_counter(std::uint64_t Counters::*field) const {
  return static_cast<std::uint32_t>(port_.counters().*field);  // mod 2^32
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

void RegisterBank::write_control(std::uint32_t v) {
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

void RegisterBank::push_vertex(sc_core::sc_time& delay) {
  const char* refused = nullptr;
  if (!(control.value & GFX3D_CONTROL_ENABLE)) {
    refused = "CONTROL.ENABLE = 0: vertex refused";
  } else if (frame_state_ == FrameState::idle) {
    refused = "outside a frame (no FRAME_START): vertex refused";
  } else if (frame_state_ == FrameState::drawing) {
    refused = "outside a frame (after FRAME_END, the frame is drawing): vertex refused";
  }
  if (refused != nullptr) {
    ++stats_.vertices_refused;
    ++stats_.sequence_errors;
    misuse(vertex_w, true, vertex_w.value, GFX3D_ERR_SEQUENCE, refused);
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

std::uint32_t RegisterBank::zbt_window_words() const {
  return std::min<std::uint32_t>(port_.zbt_words(), GFX3D_ZBT_ADDR_MASK + 1u);
}

std::uint32_t RegisterBank::zbt_read(sc_core::sc_time& delay) {
  const std::uint32_t addr = zbt_addr.value;
  if (addr >= zbt_window_words()) {
    ++stats_.zbt_range_errors;
    misuse(zbt_data, false, 0, GFX3D_ERR_ZBT_RANGE,
           fmt::format("ZBT_ADDR = 0x{:08x} is beyond the {} words of the ZBT window: reads 0, "
                       "ZBT_ADDR stays",
                       addr, zbt_window_words()));
    zbt_data.value = 0;
    zbt_rdata_hi.value = 0;
    return 0;
  }
  const std::uint64_t word = port_.zbt_read(addr, delay);
  zbt_data.value = static_cast<std::uint32_t>(word);
  zbt_rdata_hi.value = static_cast<std::uint32_t>(word >> 32) & GFX3D_ZBT_HI_MASK;
  zbt_addr.value = addr + 1;
  return zbt_data.value;
}

void RegisterBank::zbt_write(std::uint32_t low, sc_core::sc_time& delay) {
  const std::uint32_t addr = zbt_addr.value;
  zbt_data.value = low;
  if (addr >= zbt_window_words()) {
    ++stats_.zbt_range_errors;
    misuse(zbt_data, true, low, GFX3D_ERR_ZBT_RANGE,
           fmt::format("ZBT_ADDR = 0x{:08x} is beyond the {} words of the ZBT window: dropped, "
                       "ZBT_ADDR stays",
                       addr, zbt_window_words()));
    return;
  }
  const std::uint64_t word = (std::uint64_t{zbt_wdata_hi.value} << 32) | low;
  port_.zbt_write(addr, word, zbt_lanes.value, delay);
  zbt_addr.value = addr + 1;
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
                            options_.base + GFX3D_REG_IRQ_STATUS, frames_done_));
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
  const sc_core::sc_time when = in_access_ ? access_issued_ : sc_core::sc_time_stamp();
  log(fmt::format("{}: {}: {}", name(), ns(when), reason));
  set_irq_status(GFX3D_IRQ_ERROR);
}

void RegisterBank::misuse(const Register& reg, bool write, std::uint32_t value, std::uint32_t bits,
                          const std::string& reason) {
  raise_error(bits, fmt::format("{} {} at 0x{:08x}: {}", reg.name(),
                                write ? fmt::format("write of 0x{:08x}", value) : std::string("read"),
                                options_.base + reg.offset(), reason));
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

void RegisterBank::log(const std::string& line) const { regs_log().warn(line); }

// ---- the bus ----------------------------------------------------------------

void RegisterBank::b_transport(tlm::tlm_generic_payload& tx, sc_core::sc_time& delay) {
  const sc_core::sc_time issued = sc_core::sc_time_stamp() + delay;
  delay += options_.access_delay;
  // in_access_ is cleared on every return below.
  struct InAccess {
    RegisterBank& bank;
    InAccess(RegisterBank& b, const sc_core::sc_time& t) : bank(b) {
      bank.in_access_ = true;
      bank.access_issued_ = t;
    }
    ~InAccess() { bank.in_access_ = false; }
  } in_access(*this, issued);
  const tlm::tlm_command cmd = tx.get_command();
  if (cmd == tlm::TLM_IGNORE_COMMAND) {
    tx.set_response_status(tlm::TLM_OK_RESPONSE);
    return;
  }
  const std::uint64_t addr = tx.get_address();
  const std::uint64_t offset = addr - options_.base;  // wraps when addr < base
  const unsigned len = tx.get_data_length();

  tlm::tlm_response_status response = tlm::TLM_OK_RESPONSE;
  std::string reason;
  Register* reg = nullptr;
  if (addr < options_.base || offset >= GFX3D_REG_SPAN) {
    response = tlm::TLM_ADDRESS_ERROR_RESPONSE;
    reason = fmt::format("outside the register bank [0x{:08x}, 0x{:08x})", options_.base,
                         options_.base + GFX3D_REG_SPAN);
  } else if (offset % 4 != 0) {
    response = tlm::TLM_ADDRESS_ERROR_RESPONSE;
    reason = fmt::format("misaligned (offset 0x{:03x} is not a multiple of 4)", offset);
  } else if (len != 4) {
    response = tlm::TLM_BURST_ERROR_RESPONSE;
    reason = fmt::format("length {}: registers are accessed as whole 4-byte words", len);
  } else if (tx.get_streaming_width() != 4) {
    response = tlm::TLM_BURST_ERROR_RESPONSE;
    reason = fmt::format("streaming width {}: no streaming to registers", tx.get_streaming_width());
  } else if (tx.get_byte_enable_ptr() != nullptr) {
    response = tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE;
    reason = "byte enables are not supported";
  } else if ((reg = find(static_cast<std::uint32_t>(offset))) == nullptr) {
    response = tlm::TLM_ADDRESS_ERROR_RESPONSE;
    reason = fmt::format("no register at offset 0x{:03x}", offset);
  }
  if (response != tlm::TLM_OK_RESPONSE) {
    ++stats_.bus_errors;
    raise_error(GFX3D_ERR_BUS, fmt::format("bus error: {} at 0x{:08x}: {} ({})", command_name(cmd),
                                           addr, reason, response_name(response)));
    tx.set_response_status(response);
    return;
  }

  unsigned char* data = tx.get_data_ptr();
  std::uint32_t value = 0;
  const bool is_write = cmd == tlm::TLM_WRITE_COMMAND;
  if (is_write) {
    std::memcpy(&value, data, 4);
    ++stats_.writes;
    if (reg->access() == Access::ro) {
      ++stats_.ro_writes;
      misuse(*reg, true, value, GFX3D_ERR_RO_WRITE, "read-only register: ignored");
    } else {
      reg->write(value, delay);
    }
  } else {
    ++stats_.reads;
    value = reg->read(delay);
    std::memcpy(data, &value, 4);
    if (reg->access() == Access::wo) {
      ++stats_.wo_reads;
      misuse(*reg, false, 0, GFX3D_ERR_WO_READ,
             "write-only register: reads 0, nothing is started or ended");
    }
  }
  tx.set_response_status(tlm::TLM_OK_RESPONSE);

  const AccessRecord record{issued, is_write, reg->offset(), reg->name(), value};
  if (observer_) observer_(record);
  if (regs_log().should_log(spdlog::level::debug)) regs_log().debug(access_line(record));
}

unsigned int RegisterBank::transport_dbg(tlm::tlm_generic_payload& tx) {
  ++stats_.debug_accesses;
  const tlm::tlm_command cmd = tx.get_command();
  const std::uint64_t addr = tx.get_address();
  const unsigned len = tx.get_data_length();
  if (cmd == tlm::TLM_IGNORE_COMMAND || addr < options_.base || (addr - options_.base) % 4 != 0) {
    return 0;
  }
  unsigned char* data = tx.get_data_ptr();
  unsigned done = 0;
  for (std::uint64_t offset = addr - options_.base; done + 4 <= len && offset < GFX3D_REG_SPAN;
       offset += 4, done += 4) {
    Register* reg = find(static_cast<std::uint32_t>(offset));
    if (reg == nullptr) break;
    if (cmd == tlm::TLM_READ_COMMAND) {
      const std::uint32_t v = reg->peek();
      std::memcpy(data + done, &v, 4);
    } else {
      if (reg->access() != Access::rw && reg->access() != Access::w1c) break;
      std::uint32_t v;
      std::memcpy(&v, data + done, 4);
      reg->poke(v);
    }
  }
  // A debugger's write to IRQ_STATUS or IRQ_ENABLE moves the irq line as a
  // bus write would (found by the register_bank fuzz target: the line stayed
  // high after a debug write cleared IRQ_STATUS). No callback runs and no
  // statistic but debug_accesses counts.
  if (cmd == tlm::TLM_WRITE_COMMAND) update_irq();
  return done;
}

}  // namespace gfx::register_bank
