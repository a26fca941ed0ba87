// SPDX-License-Identifier: Apache-2.0
// ZbtArbiter: one access per cycle, exact conflict counts, out-of-order
// arrival on the calendar, the priority rule, the sliding window.
#include "gfx/zbt/zbt_arbiter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <stdexcept>
#include <vector>

namespace gfx::zbt {
namespace {

TEST(ZbtArbiter, OneAccessPerCycle) {
  ZbtArbiter a;
  EXPECT_EQ(a.grant(Port::rasterizer, 0, Access::write), 0u);
  EXPECT_EQ(a.grant(Port::rasterizer, 0, Access::write), 1u);
  EXPECT_EQ(a.grant(Port::cpu, 0, Access::read), 2u);
  EXPECT_EQ(a.grant(Port::cpu, 7, Access::read), 7u);
  EXPECT_EQ(a.stats(Port::rasterizer).conflict_cycles, 1u);
  EXPECT_EQ(a.stats(Port::cpu).conflict_cycles, 2u);
  EXPECT_EQ(a.conflict_cycles(), 3u);
  EXPECT_EQ(a.reads(), 2u);
  EXPECT_EQ(a.writes(), 2u);
  EXPECT_EQ(a.horizon(), 8u);
  for (std::uint64_t c : {0u, 1u, 2u, 7u}) EXPECT_TRUE(a.booked(c));
  for (std::uint64_t c : {3u, 4u, 5u, 6u, 8u}) EXPECT_FALSE(a.booked(c));
}

TEST(ZbtArbiter, BookedCountMeasuresUtilisation) {
  ZbtArbiter a;
  a.grant_burst(Port::clear, 10, 100, Access::write);  // 10..109
  a.grant(Port::cpu, 300, Access::read);
  EXPECT_EQ(a.booked_count(0, 1000), 101u);
  EXPECT_EQ(a.booked_count(0, 10), 0u);
  EXPECT_EQ(a.booked_count(63, 65), 2u);
  EXPECT_EQ(a.booked_count(100, 301), 11u);
  EXPECT_EQ(a.booked_count(300, 300), 0u);
  EXPECT_EQ(a.booked_count(5000, 6000), 0u);
}

TEST(ZbtArbiter, ConflictsOfAKnownPattern) {
  // Clear books 0..99; a CPU read at 10 waits to 100 (90 cycles); a
  // rasterizer burst of 4 at 50 gets 101..104 (51 cycles: it asked for
  // 50..53); the DVI at 200 is free (0).
  ZbtArbiter a;
  EXPECT_EQ(a.grant_burst(Port::clear, 0, 100, Access::write), 99u);
  EXPECT_EQ(a.grant(Port::cpu, 10, Access::read), 100u);
  std::vector<std::uint64_t> cycles(4);
  EXPECT_EQ(a.grant_burst(Port::rasterizer, 50, 4, Access::write, cycles.data()), 104u);
  EXPECT_EQ(cycles, (std::vector<std::uint64_t>{101, 102, 103, 104}));
  EXPECT_EQ(a.grant_burst(Port::dvi, 200, 160, Access::read), 359u);
  EXPECT_EQ(a.stats(Port::clear).conflict_cycles, 0u);
  EXPECT_EQ(a.stats(Port::cpu).conflict_cycles, 90u);
  EXPECT_EQ(a.stats(Port::rasterizer).conflict_cycles, 51u);
  EXPECT_EQ(a.stats(Port::dvi).conflict_cycles, 0u);
  EXPECT_EQ(a.conflict_cycles(), 141u);
  EXPECT_EQ(a.stats(Port::dvi).reads, 160u);
  EXPECT_EQ(a.stats(Port::clear).writes, 100u);
  EXPECT_EQ(a.writes(), 104u);
  EXPECT_EQ(a.reads(), 161u);
}

TEST(ZbtArbiter, BurstFlowsAroundBookedCycles) {
  ZbtArbiter a;
  a.grant(Port::dvi, 2, Access::read);
  a.grant(Port::dvi, 4, Access::read);
  std::vector<std::uint64_t> cycles(4);
  EXPECT_EQ(a.grant_burst(Port::rasterizer, 0, 4, Access::write, cycles.data()), 5u);
  EXPECT_EQ(cycles, (std::vector<std::uint64_t>{0, 1, 3, 5}));
  EXPECT_EQ(a.stats(Port::rasterizer).conflict_cycles, 2u);  // one cycle lost to each DVI read
  EXPECT_EQ(a.grant_burst(Port::cpu, 9, 0, Access::read), 9u) << "empty burst books nothing";
  EXPECT_FALSE(a.booked(9));
}

TEST(ZbtArbiter, BurstsCrossCalendarWords) {
  ZbtArbiter a;
  for (std::uint64_t c = 60; c < 200; c += 3) a.grant(Port::dvi, c, Access::read);
  std::vector<std::uint64_t> cycles(150);
  const std::uint64_t last = a.grant_burst(Port::clear, 50, cycles.size(), Access::write, cycles.data());
  std::uint64_t expect = 50;
  for (std::uint64_t got : cycles) {
    while (expect >= 60 && expect < 200 && (expect - 60) % 3 == 0) ++expect;
    EXPECT_EQ(got, expect);
    ++expect;
  }
  EXPECT_EQ(last, cycles.back());
  EXPECT_EQ(a.stats(Port::clear).conflict_cycles, last - 50 - 149);
}

TEST(ZbtArbiter, FindsTheOneFreeCycleInALongBookedRun) {
  // 20,000 booked cycles (over four summary words of 4,096) with holes at
  // 7,000 and 12,345: requests from 0 find them in order, then the end.
  ZbtArbiter a;
  a.grant_burst(Port::clear, 0, 7000, Access::write);
  a.grant_burst(Port::clear, 7001, 12345 - 7001, Access::write);
  a.grant_burst(Port::clear, 12346, 20000 - 12346, Access::write);
  EXPECT_EQ(a.first_free(0), 7000u);
  EXPECT_EQ(a.grant(Port::cpu, 0, Access::read), 7000u);
  EXPECT_EQ(a.grant(Port::cpu, 0, Access::read), 12345u);
  EXPECT_EQ(a.grant(Port::cpu, 0, Access::read), 20000u);
  EXPECT_EQ(a.first_free(4095), 20001u);
  EXPECT_EQ(a.booked_count(0, 20001), 20001u);
}

TEST(ZbtArbiter, LateArrivalUsesAGapBeforeLaterBookings) {
  // Arrival order is not time order: a request for an earlier cycle than
  // everything booked so far still gets its own cycle, not the horizon.
  ZbtArbiter a;
  a.grant_burst(Port::rasterizer, 100, 100, Access::write);
  EXPECT_EQ(a.grant(Port::cpu, 10, Access::write), 10u);
  EXPECT_EQ(a.grant(Port::cpu, 150, Access::write), 200u);
  EXPECT_EQ(a.grant_burst(Port::dvi, 95, 8, Access::read), 203u);  // 95..99, then 201..203
  EXPECT_EQ(a.stats(Port::cpu).conflict_cycles, 50u);
}

// Random requests presented in a shuffled order: every access gets its own
// cycle, never before the cycle it asked for, and conflicts add up.
TEST(ZbtArbiter, AnyArrivalOrderGivesAValidSchedule) {
  std::mt19937_64 rng(20240611);
  for (int round = 0; round < 20; ++round) {
    struct Req { Port port; std::uint64_t cycle; std::uint64_t n; };
    std::vector<Req> reqs;
    std::uniform_int_distribution<std::uint64_t> cycle(0, 5000), len(1, 40);
    std::uniform_int_distribution<int> port(0, 3);
    for (int k = 0; k < 300; ++k) reqs.push_back({static_cast<Port>(port(rng)), cycle(rng), len(rng)});
    std::shuffle(reqs.begin(), reqs.end(), rng);

    ZbtArbiter a;
    std::set<std::uint64_t> used;
    std::uint64_t accesses = 0, conflicts = 0;
    for (const Req& r : reqs) {
      std::vector<std::uint64_t> cycles(r.n);
      const std::uint64_t last = a.grant_burst(r.port, r.cycle, r.n, Access::write, cycles.data());
      EXPECT_EQ(last, cycles.back());
      std::uint64_t asked = r.cycle;
      for (std::uint64_t c : cycles) {
        EXPECT_GE(c, asked);
        EXPECT_TRUE(used.insert(c).second) << "cycle " << c << " booked twice";
        EXPECT_TRUE(a.booked(c));
        conflicts += c - asked;
        asked = c + 1;
      }
      accesses += r.n;
    }
    EXPECT_EQ(a.writes(), accesses);
    EXPECT_EQ(a.conflict_cycles(), conflicts);
    EXPECT_EQ(a.total().late_requests, 0u);
  }
}

TEST(ZbtArbiter, ArbitrateGivesTheHigherPriorityPortTheCycle) {
  for (bool dvi_first_in_list : {true, false}) {
    ZbtArbiter a;
    std::vector<ArbiterRequest> reqs = {{Port::rasterizer, Access::write, 5, 1},
                                        {Port::dvi, Access::read, 5, 1}};
    if (dvi_first_in_list) std::swap(reqs[0], reqs[1]);
    const auto g = a.arbitrate(reqs);
    const std::size_t dvi = dvi_first_in_list ? 0 : 1, ras = 1 - dvi;
    EXPECT_EQ(g[dvi].first, 5u);
    EXPECT_EQ(g[ras].first, 6u);
    EXPECT_EQ(a.stats(Port::rasterizer).conflict_cycles, 1u);
    EXPECT_EQ(a.stats(Port::dvi).conflict_cycles, 0u);
  }
}

TEST(ZbtArbiter, ArbitrateInterleavesAHigherPriorityRequestIntoABurst) {
  // The rasterizer's burst of 10 starts at 0; the DVI, asking at 3, takes
  // cycle 3 and the burst resumes after it. The clear (lowest) waits for
  // both; the CPU (above the rasterizer) asking at 5 takes 5.
  ZbtArbiter a;
  const auto g = a.arbitrate({{Port::rasterizer, Access::write, 0, 10},
                              {Port::clear, Access::write, 0, 2},
                              {Port::dvi, Access::read, 3, 1},
                              {Port::cpu, Access::read, 5, 1}});
  EXPECT_EQ(g[0].first, 0u);
  EXPECT_EQ(g[0].last, 11u);
  EXPECT_EQ(g[2].first, 3u);
  EXPECT_EQ(g[3].first, 5u);
  EXPECT_EQ(g[1].first, 12u);
  EXPECT_EQ(g[1].last, 13u);
  EXPECT_EQ(a.stats(Port::rasterizer).conflict_cycles, 2u);
  EXPECT_EQ(a.stats(Port::clear).conflict_cycles, 12u);  // its second access follows at once
  EXPECT_EQ(a.stats(Port::dvi).conflict_cycles, 0u);
  EXPECT_EQ(a.writes(), 12u);
  EXPECT_EQ(a.reads(), 2u);
}

TEST(ZbtArbiter, ArbitrateRespectsEarlierBookingsAndPortOrder) {
  ZbtArbiter a;
  a.grant_burst(Port::clear, 0, 4, Access::write);  // 0..3 already booked
  const auto g = a.arbitrate({{Port::cpu, Access::write, 0, 1},
                              {Port::cpu, Access::write, 0, 1},
                              {Port::dvi, Access::read, 9, 0}});
  EXPECT_EQ(g[0].first, 4u);
  EXPECT_EQ(g[1].first, 5u) << "a port's requests are served in order";
  EXPECT_EQ(g[2].first, 9u) << "empty request";
  EXPECT_FALSE(a.booked(9));
}

TEST(ZbtArbiter, PriorityOrderIsConfigurable) {
  ArbiterConfig cfg;
  cfg.priority = {Port::rasterizer, Port::dvi, Port::cpu, Port::clear};
  ZbtArbiter a(cfg);
  EXPECT_EQ(a.rank(Port::rasterizer), 0);
  EXPECT_EQ(a.rank(Port::clear), 3);
  const auto g = a.arbitrate({{Port::dvi, Access::read, 0, 1}, {Port::rasterizer, Access::write, 0, 1}});
  EXPECT_EQ(g[1].first, 0u);
  EXPECT_EQ(g[0].first, 1u);
  cfg.priority = {Port::dvi, Port::dvi, Port::cpu, Port::clear};
  EXPECT_THROW(ZbtArbiter bad(cfg), std::invalid_argument);
}

TEST(ZbtArbiter, BookingAheadGivesPriorityOneCallAtATime) {
  // The DVI's row fetch is booked before the rasterizer asks for those
  // cycles, so the rasterizer flows around it; booked after, the DVI waits.
  ZbtArbiter ahead;
  ahead.grant_burst(Port::dvi, 100, 160, Access::read);
  ahead.grant_burst(Port::rasterizer, 90, 50, Access::write);
  EXPECT_EQ(ahead.stats(Port::dvi).conflict_cycles, 0u);
  EXPECT_EQ(ahead.stats(Port::rasterizer).conflict_cycles, 160u);

  ZbtArbiter behind;
  behind.grant_burst(Port::rasterizer, 90, 50, Access::write);
  behind.grant_burst(Port::dvi, 100, 160, Access::read);
  EXPECT_EQ(behind.stats(Port::dvi).conflict_cycles, 40u);
  EXPECT_EQ(behind.stats(Port::rasterizer).conflict_cycles, 0u);
}

TEST(ZbtArbiter, WindowSlidesAndLateRequestsAreNeverDoubleBooked) {
  ArbiterConfig cfg;
  cfg.history_cycles = 1024;
  ZbtArbiter a(cfg);
  a.grant_burst(Port::clear, 0, 100, Access::write);
  EXPECT_EQ(a.window_begin(), 0u);
  const std::uint64_t far = std::uint64_t{1} << 40;  // must not allocate 2^40 bits
  EXPECT_EQ(a.grant(Port::cpu, far, Access::write), far);
  EXPECT_GT(a.window_begin(), 100u);
  EXPECT_LE(a.window_begin(), far - cfg.history_cycles);
  EXPECT_TRUE(a.booked(50)) << "forgotten cycles count as booked";
  const std::uint64_t g = a.grant(Port::rasterizer, 50, Access::write);
  EXPECT_GE(g, a.window_begin());
  EXPECT_NE(g, far);
  EXPECT_EQ(a.stats(Port::rasterizer).late_requests, 1u);
  EXPECT_EQ(a.stats(Port::rasterizer).conflict_cycles, g - 50);
  // Steady streaming keeps the window near the latest booking.
  for (int k = 0; k < 100; ++k) a.grant_burst(Port::dvi, far + 1000 * k, 160, Access::read);
  EXPECT_GE(a.window_begin() + 2 * cfg.history_cycles + 4096, a.horizon());
}

}  // namespace
}  // namespace gfx::zbt
