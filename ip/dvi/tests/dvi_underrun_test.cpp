// SPDX-License-Identifier: Apache-2.0
// SystemC test bench (one elaboration; the three configurations compared
// are independent ZBT + DVI pairs side by side): an underrun appears when a
// competing port saturates the ZBT and the DVI books its reads only at fetch
// time; none appears on an idle ZBT, nor under the same saturation when the
// DVI books its reads a frame ahead (its priority).
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <systemc>
#include <vector>

#include "dvi_bench.h"
#include "gfx/dvi/dvi_controller.h"

namespace gfx::dvi {
namespace {

using sc_core::SC_NS;
using sc_core::sc_time;

// Keeps the ZBT busy from `start` on: back-to-back CPU-window read bursts,
// pipelined (the next burst asks for the cycle after the previous one's last
// address, not waiting for its data).
struct Competitor : sc_core::sc_module {
  SC_HAS_PROCESS(Competitor);
  Competitor(sc_core::sc_module_name n, zbt::Zbt& z, std::size_t burst, sc_time from)
      : sc_core::sc_module(n), zbt(z), buffer(burst), start(from) {
    SC_THREAD(run);
  }
  void run() {
    wait(start);
    for (;;) {
      const sc_time done =
          zbt.read_words(zbt::Port::cpu, 0, buffer.size(), buffer.data(), sc_core::sc_time_stamp());
      const sc_time next = done - zbt.clock_period() * (zbt.config().read_latency_cycles - 1);
      wait(next - sc_core::sc_time_stamp());
    }
  }
  zbt::Zbt& zbt;
  std::vector<std::uint64_t> buffer;
  sc_time start;
};

struct Pair {
  Pair(const char* name, std::uint32_t book_ahead_lines, bool saturate)
      : zbt((std::string(name) + "_zbt").c_str(), config()),
        dvi((std::string(name) + "_dvi").c_str(), zbt, dvi_config(book_ahead_lines), &sink) {
    bench::fill(zbt.storage(), 0, bench::pattern_a);
    // 2,000 cycles (20 us) a burst: longer than the 6.4 us of blanking
    // before a row's first pixel is due.
    if (saturate) competitor = std::make_unique<Competitor>((std::string(name) + "_cpu").c_str(), zbt, 2000,
                                                            sc_time(1, sc_core::SC_US));
  }
  static zbt::ZbtConfig config() {
    zbt::ZbtConfig c;
    c.clock_period = sc_time(10, SC_NS);
    return c;
  }
  static DviConfig dvi_config(std::uint32_t book_ahead_lines) {
    DviConfig c;
    c.book_ahead_lines = book_ahead_lines;
    return c;
  }
  zbt::Zbt zbt;
  DviSink sink;
  DviController dvi;
  std::unique_ptr<Competitor> competitor;
};

TEST(DviUnderrun, OnlyWhenACompetingPortSaturatesTheZbt) {
  Pair quiet("quiet", 0, false);
  Pair at_fetch("at_fetch", 0, true);
  Pair ahead("ahead", DviConfig::kOneFrame, true);
  const DviTiming& t = quiet.dvi.timing();
  sc_core::sc_start(quiet.dvi.time_of(t.vblank_start(1)) + sc_time(1, SC_NS));

  for (Pair* p : {&quiet, &at_fetch, &ahead}) ASSERT_EQ(p->sink.frames().size(), 2u) << p->dvi.name();

  // Idle ZBT: no underrun, exactly the pattern.
  EXPECT_EQ(quiet.dvi.stats().underruns, 0u);
  for (const CapturedFrame& f : quiet.sink.frames()) EXPECT_EQ(bench::differing_words(f, bench::pattern_a), 0u);

  // Saturated, booking at fetch time: rows wait behind the competitor's
  // bursts and words arrive late; each late word shows stale pixels, so the
  // captured frames differ from the pattern in exactly the underrun words.
  const DviStats s = at_fetch.dvi.stats();
  EXPECT_GT(s.underruns, 0u);
  EXPECT_GT(s.rows_late, 0u);
  EXPECT_LT(s.rows_late, 2u * 240u) << "rows fetched between bursts are in time";
  std::uint64_t differing = 0;
  for (const CapturedFrame& f : at_fetch.sink.frames()) {
    EXPECT_EQ(bench::differing_words(f, bench::pattern_a), f.underruns);
    differing += f.underruns;
  }
  EXPECT_EQ(differing, s.underruns);
  EXPECT_GT(at_fetch.zbt.arbiter().stats(zbt::Port::dvi).conflict_cycles, 0u);

  // Same saturation, reads booked a frame ahead: the competitor flows around
  // them, the DVI never waits.
  EXPECT_EQ(ahead.dvi.stats().underruns, 0u);
  EXPECT_EQ(ahead.zbt.arbiter().stats(zbt::Port::dvi).conflict_cycles, 0u);
  EXPECT_GT(ahead.zbt.arbiter().stats(zbt::Port::cpu).conflict_cycles, 0u);
  for (const CapturedFrame& f : ahead.sink.frames()) EXPECT_EQ(bench::differing_words(f, bench::pattern_a), 0u);
  // The competitor really saturated it: every cycle from its start on is
  // booked, by it or by the DVI.
  for (Pair* p : {&at_fetch, &ahead}) {
    const std::uint64_t from = p->zbt.cycle_at(sc_time(1, sc_core::SC_US));
    const std::uint64_t to = p->zbt.cycle_at(sc_core::sc_time_stamp());
    EXPECT_EQ(p->zbt.arbiter().booked_count(from, to), to - from) << p->dvi.name();
  }
}

}  // namespace
}  // namespace gfx::dvi
