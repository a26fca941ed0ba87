// RegisterBank: bus decoding, the registers' behaviour, the interrupt.
#include "gfx/register_bank/register_bank.h"

#include <algorithm>
#include <cstring>
#include <iostream>

#include <fmt/format.h>

namespace gfx::register_bank {
namespace {

float as_float(std::uint32_t bits) {
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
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
  log_sink_ = [](const std::string& line) { std::cerr << line << '\n'; };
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
  control.on_write([this](std::uint32_t v, sc_time&) {
    if (v & GFX3D_CONTROL_SOFT_RESET) {
      soft_reset();  // the other bits of this write are not applied
      return;
    }
    control.value = v & control.write_mask();
  });
  status.on_read([this](sc_time&) { return read_status(); });
  error.on_write([this](std::uint32_t v, sc_time&) { error.value &= ~v; });
  irq_enable.on_write([this](std::uint32_t v, sc_time&) {
    irq_enable.value = v & irq_enable.write_mask();
    update_irq();
  });
  irq_status.on_write([this](std::uint32_t v, sc_time&) {
    irq_status.value &= ~v;
    update_irq();
  });
  matrix_data3.on_write([this](std::uint32_t v, sc_time&) {
    matrix_data3.value = v;
    commit_matrix_row();
  });
  clip_volume.on_write([this](std::uint32_t v, sc_time&) {
    if (v >= GFX3D_CLIP_VOLUME_COUNT) {
      raise_error(GFX3D_ERR_VALUE, fmt::format("CLIP_VOLUME = {}: no such clip volume, ignored", v));
      return;
    }
    clip_volume.value = v;
  });
  vertex_w.on_write([this](std::uint32_t v, sc_time& delay) {
    vertex_w.value = v;
    push_vertex(delay);
  });
  frame_start.on_write([this](std::uint32_t, sc_time&) { start_frame(); });
  frame_end.on_write([this](std::uint32_t, sc_time& delay) { end_frame(delay); });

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
}

void RegisterBank::soft_reset() {
  for (Register* r : registers_) r->reset();
  frame_state_ = FrameState::idle;
  frames_done_ = 0;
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
  v |= std::min(s.fifo_level, 255u) << GFX3D_STATUS_FIFO_LEVEL_SHIFT;
  v |= (error.value & 0xFFu) << GFX3D_STATUS_ERRORS_SHIFT;
  return v;
}

std::uint32_t RegisterBank::read_counter(std::uint64_t Counters::*field) const {
  return static_cast<std::uint32_t>(port_.counters().*field);  // mod 2^32
}

void RegisterBank::commit_matrix_row() {
  const std::uint32_t sel = matrix_sel.value;
  const unsigned matrix = (sel & GFX3D_MATRIX_SEL_MATRIX_MASK) >> GFX3D_MATRIX_SEL_MATRIX_SHIFT;
  const unsigned row = (sel & GFX3D_MATRIX_SEL_ROW_MASK) >> GFX3D_MATRIX_SEL_ROW_SHIFT;
  const std::array<float, 4> values = {as_float(matrix_data0.value), as_float(matrix_data1.value),
                                       as_float(matrix_data2.value), as_float(matrix_data3.value)};
  port_.load_matrix_row(static_cast<MatrixSel>(matrix), row, values);
  matrix_sel.value = GFX3D_MATRIX_SEL_VALUE(matrix, row + 1);
}

void RegisterBank::push_vertex(sc_core::sc_time& delay) {
  if (frame_state_ != FrameState::open) {
    ++stats_.vertices_refused;
    ++stats_.sequence_errors;
    raise_error(GFX3D_ERR_SEQUENCE, "VERTEX_W written outside a frame (no FRAME_START): vertex refused");
    return;
  }
  HostVertex v;
  v.x = as_float(vertex_x.value);
  v.y = as_float(vertex_y.value);
  v.z = as_float(vertex_z.value);
  v.w = as_float(vertex_w.value);
  v.color = color.value;
  ++stats_.vertices_pushed;
  port_.push_vertex(v, delay);
}

void RegisterBank::start_frame() {
  if (!(control.value & GFX3D_CONTROL_ENABLE) || frame_state_ != FrameState::idle) {
    ++stats_.sequence_errors;
    raise_error(GFX3D_ERR_SEQUENCE,
                !(control.value & GFX3D_CONTROL_ENABLE)
                    ? "FRAME_START while CONTROL.ENABLE = 0: ignored"
                    : (frame_state_ == FrameState::open
                           ? "FRAME_START while a frame is open: ignored"
                           : "FRAME_START before the previous frame is done: ignored"));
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
  port_.frame_start(config);
}

void RegisterBank::end_frame(sc_core::sc_time& delay) {
  if (frame_state_ != FrameState::open) {
    ++stats_.sequence_errors;
    raise_error(GFX3D_ERR_SEQUENCE, "FRAME_END without an open frame: ignored");
    return;
  }
  frame_state_ = FrameState::drawing;
  port_.frame_end(delay);  // may call notify_frame_done() at once
}

std::uint32_t RegisterBank::zbt_read(sc_core::sc_time& delay) {
  const std::uint32_t addr = zbt_addr.value;
  if (addr >= port_.zbt_words()) {
    raise_error(GFX3D_ERR_ZBT_RANGE, fmt::format("ZBT_DATA read at ZBT word 0x{:05x}, beyond the "
                                                 "{} words of the ZBT: reads 0",
                                                 addr, port_.zbt_words()));
    zbt_data.value = 0;
    zbt_rdata_hi.value = 0;
    return 0;
  }
  const std::uint64_t word = port_.zbt_read(addr, delay);
  zbt_data.value = static_cast<std::uint32_t>(word);
  zbt_rdata_hi.value = static_cast<std::uint32_t>(word >> 32) & GFX3D_ZBT_HI_MASK;
  zbt_addr.value = (addr + 1) & GFX3D_ZBT_ADDR_MASK;
  return zbt_data.value;
}

void RegisterBank::zbt_write(std::uint32_t low, sc_core::sc_time& delay) {
  const std::uint32_t addr = zbt_addr.value;
  zbt_data.value = low;
  if (addr >= port_.zbt_words()) {
    raise_error(GFX3D_ERR_ZBT_RANGE, fmt::format("ZBT_DATA write at ZBT word 0x{:05x}, beyond the "
                                                 "{} words of the ZBT: dropped",
                                                 addr, port_.zbt_words()));
    return;
  }
  const std::uint64_t word = (std::uint64_t{zbt_wdata_hi.value} << 32) | low;
  port_.zbt_write(addr, word, zbt_lanes.value, delay);
  zbt_addr.value = (addr + 1) & GFX3D_ZBT_ADDR_MASK;
}

// ---- platform notifications, errors, interrupt ----------------------------

void RegisterBank::notify_frame_done() {
  if (frame_state_ != FrameState::drawing) {
    log(fmt::format("{}: {}: frame done reported with no frame drawing: ignored", name(),
                    sc_core::sc_time_stamp().to_string()));
    return;
  }
  frame_state_ = FrameState::idle;
  ++frames_done_;
  set_irq_status(GFX3D_IRQ_FRAME_DONE);
}

void RegisterBank::notify_accelerator_error(const std::string& reason) {
  raise_error(GFX3D_ERR_ACCEL, "accelerator error: " + reason);
}

void RegisterBank::raise_error(std::uint32_t bits, const std::string& reason) {
  error.value |= bits & GFX3D_ERR_MASK;
  log(fmt::format("{}: {}: {}", name(), sc_core::sc_time_stamp().to_string(), reason));
  set_irq_status(GFX3D_IRQ_ERROR);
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

void RegisterBank::log(const std::string& line) const {
  if (log_sink_) log_sink_(line);
}

// ---- the bus ----------------------------------------------------------------

void RegisterBank::b_transport(tlm::tlm_generic_payload& tx, sc_core::sc_time& delay) {
  const sc_core::sc_time issued = sc_core::sc_time_stamp() + delay;
  delay += options_.access_delay;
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
      raise_error(GFX3D_ERR_RO_WRITE,
                  fmt::format("write of 0x{:08x} to read-only register {} at 0x{:08x}: ignored",
                              value, reg->name(), addr));
    } else {
      reg->write(value, delay);
    }
  } else {
    ++stats_.reads;
    value = reg->read(delay);
    std::memcpy(data, &value, 4);
  }
  tx.set_response_status(tlm::TLM_OK_RESPONSE);

  const AccessRecord record{issued, is_write, reg->offset(), reg->name(), value};
  if (observer_) observer_(record);
  if (options_.log_registers) {
    log(fmt::format("{:>14} {} {:<22} 0x{:08x}", issued.to_string(), is_write ? "W" : "R",
                    reg->name(), value));
  }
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
  return done;
}

}  // namespace gfx::register_bank
