// SPDX-License-Identifier: Apache-2.0
// A FIFO's level written while the run goes: the same levels, in the same
// order, as sorting every put and take of the run at its end, while only a
// few events are kept; what is written is never changed by a later event.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "gfx/pipeline/fifo_level_stream.h"

namespace gfx::pipeline {
namespace {

using Level = std::pair<std::uint64_t, std::uint64_t>;  // (time, level)

// The levels from all events of a run at once: a stable sort by time, one
// level a time.
std::vector<Level> levels_at_the_end(std::vector<std::pair<std::uint64_t, int>> ev) {
  std::stable_sort(ev.begin(), ev.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Level> out;
  long level = 0;
  for (std::size_t k = 0; k < ev.size(); ++k) {
    level += ev[k].second;
    if (k + 1 < ev.size() && ev[k + 1].first == ev[k].first) continue;
    out.emplace_back(ev[k].first, static_cast<std::uint64_t>(std::max(0L, level)));
  }
  return out;
}

// A producer and a consumer on a FIFO of `capacity`, discovered in a random
// order as a timestamp algebra would: a put is known once its room is (the
// take `capacity` tokens back), a take once its token is put. Times on a
// coarse grid, so many events share a time.
struct Recorded {
  std::vector<std::pair<std::uint64_t, int>> all;
  std::vector<Level> streamed;
  std::size_t most_pending = 0;
};

Recorded simulate(unsigned capacity, unsigned tokens, std::uint32_t seed) {
  std::mt19937 rng(seed);
  // Either side the faster, by seed.
  const unsigned producer_gap = 1 + seed % 5, consumer_gap = 1 + (seed / 5) % 5;
  std::vector<std::uint64_t> put, take;
  std::uint64_t producer_free = 0, consumer_free = 0;
  FifoLevelStream s;
  Recorded run;
  auto emit = [&run](std::uint64_t t, std::uint64_t level) {
    if (!run.streamed.empty()) {
      EXPECT_GT(t, run.streamed.back().first) << "a level written twice or out of order";
    }
    run.streamed.emplace_back(t, level);
  };
  while (take.size() < tokens) {
    const bool can_put = put.size() < tokens && (put.size() < capacity || take.size() > put.size() - capacity);
    const bool can_take = take.size() < put.size();
    if (can_put && (!can_take || rng() % 2)) {
      producer_free += rng() % producer_gap;
      if (put.size() >= capacity) producer_free = std::max(producer_free, take[put.size() - capacity]);
      put.push_back(producer_free);
      s.put(producer_free);
      run.all.emplace_back(producer_free, +1);
    } else {
      consumer_free += rng() % consumer_gap;
      const std::uint64_t t = std::max(consumer_free, put[take.size()]);
      consumer_free = t;
      take.push_back(t);
      s.taken(t);
      run.all.emplace_back(t, -1);
    }
    s.drain(emit);
    run.most_pending = std::max(run.most_pending, s.pending());
  }
  s.finish(emit);
  EXPECT_EQ(s.pending(), 0u);
  return run;
}

TEST(FifoLevelStream, GivesTheLevelsOfASortAtTheEndWhileKeepingAFewEvents) {
  for (unsigned capacity : {1u, 2u, 3u, 14u}) {
    for (std::uint32_t seed = 1; seed <= 20; ++seed) {
      const Recorded run = simulate(capacity, 2000, seed);
      ASSERT_EQ(run.streamed, levels_at_the_end(run.all)) << "capacity " << capacity << ", seed " << seed;
      EXPECT_LE(run.most_pending, 2 * capacity + 2) << "capacity " << capacity << ", seed " << seed;
    }
  }
}

TEST(FifoLevelStream, HoldsALevelWhileAnEventMayStillComeAtItsTime) {
  FifoLevelStream s;
  std::vector<Level> out;
  auto emit = [&out](std::uint64_t t, std::uint64_t level) { out.emplace_back(t, level); };
  s.put(10);
  s.drain(emit);
  EXPECT_TRUE(out.empty());  // another put at 10 may follow
  s.put(10);
  s.taken(12);
  s.drain(emit);
  EXPECT_TRUE(out.empty());  // a third put at 10 may still follow
  s.put(15);
  s.drain(emit);
  ASSERT_EQ(out, (std::vector<Level>{{10, 2}}));  // the next take is at 12 or later, the next put at 15
  s.finish(emit);
  EXPECT_EQ(out, (std::vector<Level>{{10, 2}, {12, 1}, {15, 2}}));
}

}  // namespace
}  // namespace gfx::pipeline
