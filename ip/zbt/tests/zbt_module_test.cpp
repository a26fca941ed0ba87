// SPDX-License-Identifier: Apache-2.0
// The Zbt SystemC module's ports: time arithmetic of the ZBT clock, data
// through each port, and contention between ports showing in the times and
// the stats. No simulation is started; the ports are called with times.
#include "gfx/zbt/zbt.h"

#include <gtest/gtest.h>

#include <vector>

namespace gfx::zbt {
namespace {

using sc_core::SC_NS;
using sc_core::sc_time;

ZbtConfig ten_ns() {
  ZbtConfig c;
  c.clock_period = sc_time(10, SC_NS);
  return c;
}

TEST(ZbtModule, TimesMapToTheNextClockEdge) {
  Zbt z("zbt_edges", ten_ns());
  EXPECT_EQ(z.cycle_at(sc_time(0, SC_NS)), 0u);
  EXPECT_EQ(z.cycle_at(sc_time(1, sc_core::SC_PS)), 1u);
  EXPECT_EQ(z.cycle_at(sc_time(10, SC_NS)), 1u);
  EXPECT_EQ(z.cycle_at(sc_time(10.001, SC_NS)), 2u);
  EXPECT_EQ(z.cycle_start(3), sc_time(30, SC_NS));
  EXPECT_EQ(z.completion(3, Access::write), sc_time(40, SC_NS));
  EXPECT_EQ(z.completion(3, Access::read), sc_time(50, SC_NS));
}

TEST(ZbtModule, PixelWritesLandInTheirHalvesAndTakeACycleEach) {
  Zbt z("zbt_pixels", ten_ns());
  const std::vector<PixelWrite> px = {{0, 0x3F000}, {1, 0x00FC0}, {641, 0x0003F}};
  const sc_time done = z.write_pixels(Port::rasterizer, px.data(), px.size(), sc_time(5, SC_NS));
  EXPECT_EQ(done, sc_time(40, SC_NS));  // cycles 1, 2, 3; the last ends at 40 ns
  EXPECT_EQ(z.storage().read_word(0), pack_pixels(0x3F000, 0x00FC0));
  EXPECT_EQ(z.storage().read_word(320), pack_pixels(0, 0x0003F));
  EXPECT_EQ(z.stats().writes, 3u);
  EXPECT_EQ(z.stats().pages_allocated, 1u);
}

TEST(ZbtModule, ClearThenReadBack) {
  Zbt z("zbt_clear", ten_ns());
  const std::uint64_t bg = pack_pixels(0x01041, 0x01041);
  EXPECT_EQ(z.clear(bg, 38400, sc_time(0, SC_NS)), sc_time(384, sc_core::SC_US));
  std::vector<std::uint64_t> row(160);
  // The read asks at 0 but the clear holds cycles 0..38399.
  const sc_time t = z.read_words(Port::dvi, 160, row.size(), row.data(), sc_time(0, SC_NS));
  EXPECT_EQ(t, z.completion(38400 + 159, Access::read));
  for (std::uint64_t w : row) EXPECT_EQ(w, bg);
  const ZbtStats s = z.stats();
  EXPECT_EQ(s.writes, 38400u);
  EXPECT_EQ(s.reads, 160u);
  EXPECT_EQ(s.conflict_cycles, 38400u);
  EXPECT_EQ(s.ports[static_cast<std::size_t>(Port::dvi)].conflict_cycles, 38400u);
  EXPECT_EQ(s.pages_allocated, 10u);
}

TEST(ZbtModule, CpuWindowUsesLanesAndCompetes) {
  Zbt z("zbt_cpu", ten_ns());
  EXPECT_EQ(z.cpu_write(7, pack_pixels(0x12345, 0x2AAAA), kAllLanes, sc_time(0, SC_NS)),
            sc_time(10, SC_NS));
  z.cpu_write(7, pack_pixels(0, 0x15555), kLanesLow, sc_time(0, SC_NS));  // cycle 1
  std::uint64_t data = 0;
  EXPECT_EQ(z.cpu_read(7, data, sc_time(0, SC_NS)), z.completion(2, Access::read));
  EXPECT_EQ(data, pack_pixels(0x12345, 0x15555));
  EXPECT_EQ(z.stats().conflict_cycles, 1u + 2u);
  // Out of range: the access takes its slot but writes nothing.
  z.cpu_write(ZbtStorage::kDefaultWords, 1, kAllLanes, sc_time(0, SC_NS));
  EXPECT_EQ(z.stats().out_of_range_writes, 1u);
}

TEST(ZbtModule, ReserveBooksSlotsWithoutData) {
  Zbt z("zbt_reserve", ten_ns());
  std::vector<std::uint64_t> cycles(3);
  EXPECT_EQ(z.reserve(Port::dvi, Access::read, 3, sc_time(20, SC_NS), cycles.data()),
            z.completion(4, Access::read));
  EXPECT_EQ(cycles, (std::vector<std::uint64_t>{2, 3, 4}));
  const ZbtWrite w{0, 5, kAllLanes};
  EXPECT_EQ(z.write(Port::rasterizer, &w, 1, sc_time(20, SC_NS)), sc_time(60, SC_NS));
  EXPECT_EQ(z.stats().reads, 3u);
  EXPECT_EQ(z.stats().pages_allocated, 1u);
}

}  // namespace
}  // namespace gfx::zbt
