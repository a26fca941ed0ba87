// SPDX-License-Identifier: Apache-2.0
// SystemC test bench (one elaboration; single and double buffering side by
// side): the frame buffer is redrawn in the middle of frame 1's scan-out.
// Single-buffered, the captured frame 1 tears at the row being fetched when
// the redraw landed; double-buffered (draw into the back buffer, ask for the
// swap at once), the swap waits for the next frame and no frame tears.
#include <gtest/gtest.h>

#include <string>
#include <systemc>
#include <vector>

#include "dvi_bench.h"
#include "gfx/dvi/dvi_controller.h"

namespace gfx::dvi {
namespace {

using sc_core::SC_NS;
using sc_core::sc_time;

constexpr std::uint32_t kTearRow = 120;

struct Redraw : sc_core::sc_module {
  SC_HAS_PROCESS(Redraw);
  Redraw(sc_core::sc_module_name n, zbt::Zbt& z, DviController& d, bool twin)
      : sc_core::sc_module(n), zbt(z), dvi(d), double_buffered(twin) {
    SC_THREAD(run);
  }
  void run() {
    // Between the fetches of frame 1's rows kTearRow - 1 and kTearRow.
    wait(dvi.time_of(dvi.timing().row_fetch_start(1, kTearRow)) - sc_time(1, SC_NS));
    std::vector<zbt::PixelWrite> px = bench::pixel_writes(bench::pattern_b);
    if (double_buffered) {
      for (auto& p : px) p.index += 2 * bench::kFrameWords;  // the back buffer
    }
    started = sc_core::sc_time_stamp();
    done = zbt.write_pixels(zbt::Port::rasterizer, px.data(), px.size(), started);
    if (double_buffered) dvi.set_scan_base(bench::kFrameWords);
  }
  zbt::Zbt& zbt;
  DviController& dvi;
  bool double_buffered;
  sc_time started, done;
};

struct Display {
  explicit Display(const char* name, bool double_buffered)
      : zbt((std::string(name) + "_zbt").c_str(), config()),
        dvi((std::string(name) + "_dvi").c_str(), zbt, DviConfig{}, &sink),
        redraw((std::string(name) + "_redraw").c_str(), zbt, dvi, double_buffered) {
    bench::fill(zbt.storage(), 0, bench::pattern_a);
  }
  static zbt::ZbtConfig config() {
    zbt::ZbtConfig c;
    c.clock_period = sc_time(10, SC_NS);
    return c;
  }
  zbt::Zbt zbt;
  DviSink sink;
  DviController dvi;
  Redraw redraw;
};

TEST(DviTearing, SingleBufferTearsDoubleBufferDoesNot) {
  Display single("single", false);
  Display twin("double", true);
  const DviTiming& t = single.dvi.timing();
  sc_core::sc_start(single.dvi.time_of(t.vblank_start(2)) + sc_time(1, SC_NS));
  ASSERT_EQ(single.sink.frames().size(), 3u);
  ASSERT_EQ(twin.sink.frames().size(), 3u);

  const auto& s = single.sink.frames();
  EXPECT_EQ(bench::differing_words(s[0], bench::pattern_a), 0u);
  EXPECT_EQ(bench::differing_words(s[1], bench::pattern_a, 0, kTearRow), 0u) << "above the tear: old";
  EXPECT_EQ(bench::differing_words(s[1], bench::pattern_b, kTearRow, bench::kHeight), 0u)
      << "below the tear: new";
  EXPECT_EQ(bench::differing_words(s[2], bench::pattern_b), 0u);

  const auto& d = twin.sink.frames();
  EXPECT_EQ(bench::differing_words(d[0], bench::pattern_a), 0u);
  EXPECT_EQ(bench::differing_words(d[1], bench::pattern_a), 0u) << "swap deferred to the frame boundary";
  EXPECT_EQ(bench::differing_words(d[2], bench::pattern_b), 0u);
  EXPECT_EQ(d[1].base_word, 0u);
  EXPECT_EQ(d[2].base_word, bench::kFrameWords);

  // The redraw's 76,800 pixel writes flowed around the DVI's booked reads.
  for (Display* p : {&single, &twin}) {
    EXPECT_EQ(p->dvi.stats().underruns, 0u);
    EXPECT_EQ(p->zbt.stats().writes, 76800u);
    EXPECT_GT(p->zbt.arbiter().stats(zbt::Port::rasterizer).conflict_cycles, 0u);
    // 76,800 cycles of 10 ns, plus the DVI's cycles among them.
    EXPECT_GT(p->redraw.done - p->redraw.started, sc_time(768, sc_core::SC_US));
  }
}

}  // namespace
}  // namespace gfx::dvi
