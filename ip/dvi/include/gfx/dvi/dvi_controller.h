// SPDX-License-Identifier: Apache-2.0
// The DVI display controller as a SystemC module: scans the frame buffer out
// of the ZBT through its DVI read port at the display's pixel timing.
//
// What is modelled (this is line-level, not pixel-level, fidelity):
//  - Fetch policy: frame-buffer row r goes into a one-row line buffer in the
//    horizontal blanking just before its first VGA line (DviTiming::
//    row_fetch_start); its width / 2 words are asked of the ZBT from that
//    time, as one burst on the DVI port.
//  - Booking ahead (the DVI's priority): each row's ZBT slots are booked
//    book_ahead_lines VGA lines before the fetch (default: one frame), so
//    competing ports that ask for those cycles later flow around them. With
//    0 the DVI books at fetch time and competes first booked, first served.
//  - Underruns: word k of a row is late when its data (the ZBT read's
//    completion) arrives after its first pixel must be on the wire
//    (DviTiming::word_deadline); each late word is one underrun, and the
//    captured frame shows the line buffer's stale word there (ScanOut).
//  - Data: a row's words are read from the ZBT storage at the row's fetch
//    time, so a frame buffer redrawn during scan-out is captured as it was
//    at each row's fetch: a single-buffered frame shows tearing.
//  - Frames: frame f's capture goes to the sink and `frames` counts it when
//    its active video ends (vertical blanking starts).
//  - Double buffering: set_scan_base() names the word address of the buffer
//    to show; it is latched when the next frame starts (after vsync, before
//    its first row is read), so a swap at vsync takes effect cleanly.
//  - Enable (vga_enable): sampled when a frame's first row is booked; a
//    disabled frame books and reads nothing and is not captured or counted.
//  - hsync_n, vsync_n, data_en: sc_signal<bool>, driven at their edges only
//    when drive_signals is set (otherwise they stay idle: 1, 1, 0).
//    dvi_data1/2 (the 12-bit data ports) are not modelled: the sink gets the
//    pixels.
#pragma once

#include <systemc>

#include <cstdint>
#include <deque>
#include <functional>
#include <vector>

#include "gfx/dvi/dvi_timing.h"
#include "gfx/dvi/scan_out.h"
#include "gfx/zbt/zbt.h"

namespace gfx::dvi {

struct DviConfig {
  static constexpr std::uint32_t kOneFrame = ~std::uint32_t{0};  // = timing's v_total lines

  DviTimingConfig timing{};
  std::uint64_t base_word = 0;   // frame-buffer base word address scanned from the start
  bool enabled = true;           // vga_enable
  std::uint32_t book_ahead_lines = kOneFrame;
  bool drive_signals = false;
  sc_core::sc_time start = sc_core::SC_ZERO_TIME;  // when frame 0's line 0 begins
};

// stats.json `dvi {frames, underruns}`, with the detail behind it.
struct DviStats {
  std::uint64_t frames = 0;     // frames scanned out and captured
  std::uint64_t underruns = 0;  // words that arrived after their pixel was due
  std::uint64_t rows_fetched = 0;
  std::uint64_t words_read = 0;
  std::uint64_t rows_late = 0;  // rows with at least one late word
  std::uint64_t frames_skipped = 0;  // frame times passed while disabled
};

class DviController : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(DviController);
  // sink may be null (frames are then counted, not captured).
  DviController(sc_core::sc_module_name name, zbt::Zbt& zbt, const DviConfig& config = {},
                DviSink* sink = nullptr);

  sc_core::sc_signal<bool> hsync_n;
  sc_core::sc_signal<bool> vsync_n;
  sc_core::sc_signal<bool> data_en;

  void set_enabled(bool on) { enabled_ = on; }
  bool enabled() const { return enabled_; }
  void set_scan_base(std::uint64_t base_word) { pending_base_ = base_word; }
  std::uint64_t scan_base() const { return current_base_; }  // the frame being shown
  void set_sink(DviSink* sink) { sink_ = sink; }
  // Called at the start of each vsync pulse with the frame number; the
  // event is notified then too.
  void on_vsync(std::function<void(std::uint64_t frame)> callback) { vsync_callback_ = std::move(callback); }
  const sc_core::sc_event& vsync_event() const { return vsync_event_; }

  const DviTiming& timing() const { return timing_; }
  const DviConfig& config() const { return config_; }
  DviStats stats() const { return stats_; }
  // Simulation time of a tick of the display timing.
  sc_core::sc_time time_of(std::uint64_t tick) const;

 private:
  struct BookedRow {
    std::uint64_t row_index;  // frame * rows + row
    std::vector<std::uint8_t> late;
    std::uint32_t late_words;
  };

  void scan();     // SC_THREAD: bookings, row reads, frame ends, vsyncs
  void signals();  // SC_THREAD: hsync_n, vsync_n, data_en (drive_signals only)
  void wait_until(const sc_core::sc_time& t);
  std::uint64_t fetch_tick(std::uint64_t row_index) const;
  std::uint64_t book_tick(std::uint64_t row_index) const;
  void book_row(std::uint64_t row_index);
  void read_row(std::uint64_t row_index);
  void end_frame(std::uint64_t frame);

  zbt::Zbt& zbt_;
  DviConfig config_;
  DviTiming timing_;
  ScanOut scan_out_;
  DviSink* sink_;
  std::uint64_t book_ahead_ticks_;
  bool enabled_;
  std::uint64_t pending_base_;
  std::uint64_t current_base_;
  std::deque<BookedRow> booked_;
  std::deque<std::uint64_t> scanned_frames_;  // frames booked (enabled), not yet ended
  std::vector<std::uint64_t> cycles_, words_, ready_, due_;
  std::function<void(std::uint64_t)> vsync_callback_;
  sc_core::sc_event vsync_event_;
  DviStats stats_;
};

}  // namespace gfx::dvi
