// SPDX-License-Identifier: Apache-2.0
// SystemC test bench (one elaboration, phases in simulated time): a DVI
// controller scanning a ZBT filled with known patterns captures exactly
// them, switches buffers at a frame boundary when asked at vsync, never
// underruns on an idle ZBT, and drives hsync_n / vsync_n / data_en at the
// 640 x 480 timing. A second, disabled controller (on its own ZBT) reads
// nothing until enabled, and then from the first frame not yet booked.
#include <gtest/gtest.h>

#include <systemc>
#include <vector>

#include "dvi_bench.h"
#include "gfx/dvi/dvi_controller.h"

namespace gfx::dvi {
namespace {

using sc_core::SC_NS;
using sc_core::sc_time;

// Counts the sync and enable edges and remembers the first of each.
struct SignalMonitor : sc_core::sc_module {
  SC_HAS_PROCESS(SignalMonitor);
  SignalMonitor(sc_core::sc_module_name n, DviController& dvi) : sc_core::sc_module(n) {
    SC_METHOD(hsync_fall);
    sensitive << dvi.hsync_n.negedge_event();
    dont_initialize();
    SC_METHOD(vsync_fall);
    sensitive << dvi.vsync_n.negedge_event();
    dont_initialize();
    SC_METHOD(data_en_rise);
    sensitive << dvi.data_en.posedge_event();
    dont_initialize();
  }
  void hsync_fall() { note(hsync_falls, first_hsync); }
  void vsync_fall() { note(vsync_falls, first_vsync); }
  void data_en_rise() { note(data_en_rises, first_data_en); }
  void note(std::uint64_t& count, sc_time& first) {
    if (count++ == 0) first = sc_core::sc_time_stamp();
  }
  std::uint64_t hsync_falls = 0, vsync_falls = 0, data_en_rises = 0;
  sc_time first_hsync, first_vsync, first_data_en;
};

TEST(DviScan, CapturesThePatternAndSwitchesBuffersAtVsync) {
  zbt::ZbtConfig zc;
  zc.clock_period = sc_time(10, SC_NS);
  zbt::Zbt zbt("zbt", zc);
  bench::fill(zbt.storage(), 0, bench::pattern_a);
  bench::fill(zbt.storage(), bench::kFrameWords, bench::pattern_b);

  std::vector<sc_time> captured_at;
  DviSink sink([&](const CapturedFrame&) { captured_at.push_back(sc_core::sc_time_stamp()); });
  DviConfig dc;
  dc.drive_signals = true;
  DviController dvi("dvi", zbt, dc, &sink);
  SignalMonitor monitor("monitor", dvi);
  std::vector<std::uint64_t> vsyncs;
  dvi.on_vsync([&](std::uint64_t frame) {
    vsyncs.push_back(frame);
    if (frame == 0) dvi.set_scan_base(bench::kFrameWords);  // show buffer B from frame 1
  });

  zbt::Zbt idle_zbt("idle_zbt", zc);
  bench::fill(idle_zbt.storage(), 0, bench::pattern_a);
  DviSink idle_sink;
  DviConfig off = dc;
  off.enabled = false;
  off.drive_signals = false;
  DviController idle("idle", idle_zbt, off, &idle_sink);

  const DviTiming& t = dvi.timing();
  // Phase 1: frame 0 only.
  sc_core::sc_start(dvi.time_of(t.vblank_start(0)) + sc_time(1, SC_NS));
  EXPECT_EQ(idle.stats().frames, 0u);
  EXPECT_EQ(idle.stats().frames_skipped, 1u);
  EXPECT_EQ(idle_zbt.stats().reads, 0u);
  EXPECT_EQ(idle.hsync_n.read(), true);
  EXPECT_EQ(idle.data_en.read(), false);
  idle.set_enabled(true);  // frame 1 was booked (skipped) at time 0: from frame 2 on
  ASSERT_EQ(sink.frames().size(), 1u);
  EXPECT_EQ(bench::differing_words(sink.frames()[0], bench::pattern_a), 0u);
  EXPECT_EQ(sink.frames()[0].base_word, 0u);
  EXPECT_EQ(dvi.scan_base(), 0u);
  // Phase 2: frames 1 and 2, after the swap requested at frame 0's vsync.
  sc_core::sc_start(dvi.time_of(t.vblank_start(2)) - sc_core::sc_time_stamp() + sc_time(1, SC_NS));
  ASSERT_EQ(sink.frames().size(), 3u);
  for (std::size_t f = 1; f < 3; ++f) {
    EXPECT_EQ(sink.frames()[f].index, f);
    EXPECT_EQ(sink.frames()[f].base_word, bench::kFrameWords);
    EXPECT_EQ(bench::differing_words(sink.frames()[f], bench::pattern_b), 0u) << "frame " << f;
  }
  for (std::size_t f = 0; f < 3; ++f) EXPECT_EQ(captured_at[f], dvi.time_of(t.vblank_start(f)));
  EXPECT_EQ(vsyncs, (std::vector<std::uint64_t>{0, 1}));

  const DviStats s = dvi.stats();
  EXPECT_EQ(s.frames, 3u);
  EXPECT_EQ(s.underruns, 0u);
  EXPECT_EQ(s.rows_fetched, 3u * 240u);
  EXPECT_EQ(s.words_read, 3u * bench::kFrameWords);
  // The DVI books a frame ahead: by now frame 3's reads are booked (and
  // counted by the ZBT) too; none of them waited.
  EXPECT_EQ(zbt.stats().reads, 4u * bench::kFrameWords);
  EXPECT_EQ(zbt.stats().conflict_cycles, 0u);
  EXPECT_EQ(zbt.stats().writes, 0u);

  EXPECT_EQ(idle.stats().frames, 1u);
  EXPECT_EQ(idle.stats().frames_skipped, 2u);
  ASSERT_EQ(idle_sink.frames().size(), 1u);
  EXPECT_EQ(idle_sink.frames()[0].index, 2u);
  EXPECT_EQ(bench::differing_words(idle_sink.frames()[0], bench::pattern_a), 0u);

  // Lines started by the end: 2 * 525 + 481 (the last is frame 2's line
  // 480, whose hsync is still ahead).
  EXPECT_EQ(monitor.hsync_falls, 2u * 525u + 480u);
  EXPECT_EQ(monitor.data_en_rises, 3u * 480u);
  EXPECT_EQ(monitor.vsync_falls, 2u);
  EXPECT_EQ(monitor.first_hsync, dvi.time_of(16));
  EXPECT_EQ(monitor.first_data_en, dvi.time_of(160));
  EXPECT_EQ(monitor.first_vsync, dvi.time_of(t.vsync_start(0)));
}

}  // namespace
}  // namespace gfx::dvi
