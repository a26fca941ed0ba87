// SPDX-License-Identifier: Apache-2.0
// DVI display controller: row fetches booked ahead on the ZBT's DVI port,
// read at scan time into the line buffer, frames captured (see
// dvi_controller.h for what is modelled).
#include "gfx/dvi/dvi_controller.h"

#include <algorithm>

namespace gfx::dvi {

using sc_core::sc_time;
using zbt::Access;
using zbt::Port;

DviController::DviController(sc_core::sc_module_name name, zbt::Zbt& zbt, const DviConfig& config,
                             DviSink* sink)
    : sc_core::sc_module(name),
      hsync_n("hsync_n", true),
      vsync_n("vsync_n", true),
      data_en("data_en", false),
      zbt_(zbt),
      config_(config),
      timing_(config.timing),
      scan_out_(config.timing.source_width, config.timing.source_height),
      sink_(sink),
      book_ahead_ticks_(config.book_ahead_lines == DviConfig::kOneFrame
                            ? timing_.frame_ticks()
                            : std::uint64_t{config.book_ahead_lines} * timing_.h_total()),
      enabled_(config.enabled),
      pending_base_(config.base_word),
      current_base_(config.base_word) {
  const std::size_t n = timing_.words_per_row();
  cycles_.resize(n);
  words_.resize(n);
  ready_.resize(n);
  due_.resize(n);
  SC_THREAD(scan);
  if (config_.drive_signals) SC_THREAD(signals);
}

sc_time DviController::time_of(std::uint64_t tick) const {
  return config_.start + sc_time(static_cast<double>(timing_.picoseconds(tick)), sc_core::SC_PS);
}

void DviController::wait_until(const sc_time& t) {
  const sc_time now = sc_core::sc_time_stamp();
  if (t > now) wait(t - now);
}

std::uint64_t DviController::fetch_tick(std::uint64_t row_index) const {
  const std::uint32_t rows = timing_.config().source_height;
  return timing_.row_fetch_start(row_index / rows, static_cast<std::uint32_t>(row_index % rows));
}

std::uint64_t DviController::book_tick(std::uint64_t row_index) const {
  const std::uint64_t fetch = fetch_tick(row_index);
  return fetch > book_ahead_ticks_ ? fetch - book_ahead_ticks_ : 0;
}

void DviController::scan() {
  std::uint64_t next_book = 0, next_read = 0, next_end = 0, next_vsync = 0;
  for (;;) {
    const std::uint64_t tb = book_tick(next_book);
    const std::uint64_t tr = fetch_tick(next_read);
    const std::uint64_t te = timing_.vblank_start(next_end);
    const std::uint64_t tv = timing_.vsync_start(next_vsync);
    const std::uint64_t t = std::min({tb, tr, te, tv});
    wait_until(time_of(t));
    // At one tick: book before reading (a row is booked no later than it is
    // read), then end the frame, then vsync.
    if (tb == t) {
      book_row(next_book++);
    } else if (tr == t) {
      read_row(next_read++);
    } else if (te == t) {
      end_frame(next_end++);
    } else {
      const std::uint64_t frame = next_vsync++;
      vsync_event_.notify(sc_core::SC_ZERO_TIME);
      if (vsync_callback_) vsync_callback_(frame);
    }
  }
}

void DviController::book_row(std::uint64_t row_index) {
  const std::uint32_t rows = timing_.config().source_height;
  const std::uint64_t frame = row_index / rows;
  const auto row = static_cast<std::uint32_t>(row_index % rows);
  if (row == 0 && enabled_) scanned_frames_.push_back(frame);
  if (scanned_frames_.empty() || scanned_frames_.back() != frame) return;  // disabled frame

  const std::size_t n = timing_.words_per_row();
  zbt_.reserve(Port::dvi, Access::read, n, time_of(fetch_tick(row_index)), cycles_.data());
  for (std::size_t k = 0; k < n; ++k) {
    ready_[k] = zbt_.completion(cycles_[k], Access::read).value();
    due_[k] = time_of(timing_.word_deadline(frame, row, static_cast<std::uint32_t>(k))).value();
  }
  BookedRow booked{row_index, std::vector<std::uint8_t>(n), 0};
  booked.late_words = ScanOut::mark_late(ready_.data(), due_.data(), n, booked.late.data());
  booked_.push_back(std::move(booked));
}

void DviController::read_row(std::uint64_t row_index) {
  if (booked_.empty() || booked_.front().row_index != row_index) return;  // not scanned
  const std::uint32_t rows = timing_.config().source_height;
  const std::uint64_t frame = row_index / rows;
  const auto row = static_cast<std::uint32_t>(row_index % rows);
  if (row == 0) {
    current_base_ = pending_base_;  // double buffering: latched as the frame starts
    scan_out_.begin_frame(frame, current_base_);
  }
  const std::size_t n = timing_.words_per_row();
  zbt_.storage().read_words(current_base_ + std::uint64_t{row} * n, words_.data(), n);
  const BookedRow& booked = booked_.front();
  scan_out_.load_row(row, words_.data(), booked.late.data());
  stats_.rows_fetched += 1;
  stats_.words_read += n;
  stats_.underruns += booked.late_words;
  stats_.rows_late += booked.late_words > 0 ? 1 : 0;
  booked_.pop_front();
}

void DviController::end_frame(std::uint64_t frame) {
  if (scanned_frames_.empty() || scanned_frames_.front() != frame) {
    ++stats_.frames_skipped;
    return;
  }
  scanned_frames_.pop_front();
  ++stats_.frames;
  CapturedFrame captured = scan_out_.finish_frame();
  if (sink_) sink_->receive(std::move(captured));
}

void DviController::signals() {
  const DviTimingConfig& c = timing_.config();
  const std::uint32_t vsync_first = c.v_active + c.v_front_porch;
  for (std::uint64_t frame = 0;; ++frame) {
    for (std::uint32_t line = 0; line < timing_.v_total(); ++line) {
      wait_until(time_of(timing_.line_start(frame, line)));
      data_en.write(false);
      vsync_n.write(!(line >= vsync_first && line < vsync_first + c.v_sync));
      if (c.h_sync > 0) {
        wait_until(time_of(timing_.hsync_start(frame, line)));
        hsync_n.write(false);
        wait_until(time_of(timing_.hsync_end(frame, line)));
        hsync_n.write(true);
      }
      if (timing_.is_active_line(line)) {
        wait_until(time_of(timing_.active_start(frame, line)));
        data_en.write(true);
      }
    }
  }
}

}  // namespace gfx::dvi
