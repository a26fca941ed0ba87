// SPDX-License-Identifier: Apache-2.0
// LookAhead, the store of a stage's results prepared for a batch at
// fidelity lt (look_ahead.h): an item is found by the index of the CPU
// vertex it came from or the one before, only when the prepared input has
// its bits, and then adds the flags prepared for it, once per find; and
// ResultMemo, the results remembered by the bits of their input.
#include <cstdint>

#include <gtest/gtest.h>

#include "gfx/numeric/float_flags.h"
#include "gfx/pipeline/look_ahead.h"

namespace gfx::pipeline {
namespace {

using numeric::FloatFlags;

struct In {
  float x;
  std::uint32_t tag;
};

// Items in[k] = {k + 0.5, k} -> out[k] = 10 k; item 2 raised an overflow.
LookAhead<In, int> prepared(std::size_t n) {
  LookAhead<In, int> a;
  a.reset(n);
  for (std::size_t k = 0; k < n; ++k) {
    a.inputs()[k] = In{float(k) + 0.5f, std::uint32_t(k)};
    a.outputs()[k] = int(10 * k);
  }
  FloatFlags f;
  f.overflow = 1;
  a.set_flags(2, f);
  return a;
}

TEST(LookAheadTest, FindsAnItemByItsSeqOrTheOneBeforeWithItsFlags) {
  const LookAhead<In, int> a = prepared(4);
  FloatFlags flags;
  const int* r = a.find(In{1.5f, 1}, 1, flags);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(*r, 10);
  EXPECT_FALSE(flags.any());
  // The clipper's first endpoint comes from the vertex before the seq.
  r = a.find(In{2.5f, 2}, 3, flags);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(*r, 20);
  EXPECT_EQ(flags.overflow, 1u);
  r = a.find(In{2.5f, 2}, 2, flags);  // each find adds the item's flags
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(flags.overflow, 2u);
  EXPECT_EQ(flags.total(), 2u);
}

TEST(LookAheadTest, AnItemWithOtherBitsOrOutsideTheBatchIsNotFound) {
  const LookAhead<In, int> a = prepared(4);
  FloatFlags flags;
  EXPECT_EQ(a.find(In{1.5f, 2}, 1, flags), nullptr);     // one field differs
  EXPECT_EQ(a.find(In{-0.0f, 0}, 0, flags), nullptr);    // -0 is not +0's bits
  EXPECT_EQ(a.find(In{0.5f, 0}, 2, flags), nullptr);     // neither seq 2 nor 1
  EXPECT_EQ(a.find(In{3.5f, 3}, 5, flags), nullptr);     // seq 5 and 4: past the end
  flags = FloatFlags{};
  const int* r = a.find(In{0.5f, 0}, 0, flags);  // seq 0: the one before wraps, is not looked at
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(*r, 0);
  EXPECT_FALSE(flags.any());
}

TEST(LookAheadTest, ResetForgetsWhatWasPrepared) {
  LookAhead<In, int> a = prepared(4);
  a.reset(0);
  FloatFlags flags;
  EXPECT_EQ(a.size(), 0u);
  EXPECT_EQ(a.find(In{1.5f, 1}, 1, flags), nullptr);
  // Prepared again with no flag: item 2's overflow is gone.
  a.reset(3);
  for (std::size_t k = 0; k < 3; ++k) {
    a.inputs()[k] = In{float(k) + 0.5f, std::uint32_t(k)};
    a.outputs()[k] = -int(k);
  }
  const int* r = a.find(In{2.5f, 2}, 2, flags);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(*r, -2);
  EXPECT_FALSE(flags.any());
}

// Each distinct item prepared once: CPU vertex seq is item slot[seq]; the
// one before a seq is looked up through the index too, and a seq beyond
// the index is not found.
TEST(LookAheadTest, DistinctItemsAreFoundThroughTheIndex) {
  LookAhead<In, int> a = prepared(4);  // item 2 raised an overflow
  const std::uint32_t slot[] = {0, 2, 2, 1, 3, 0};
  a.reset(4, LookAheadIndex{slot, 6});
  FloatFlags flags;
  for (std::uint32_t seq = 0; seq < 6; ++seq) {
    const std::uint32_t k = slot[seq];
    const int* r = a.find(In{float(k) + 0.5f, k}, seq, flags);
    ASSERT_NE(r, nullptr) << seq;
    EXPECT_EQ(*r, int(10 * k)) << seq;
  }
  EXPECT_EQ(flags.overflow, 0u) << "reset forgot the flags";
  a.set_flags(2, [] {
    FloatFlags f;
    f.underflow = 1;
    return f;
  }());
  const int* r = a.find(In{2.5f, 2}, 3, flags);  // seq 3 is item 1; seq 2 before it is item 2
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(*r, 20);
  EXPECT_EQ(flags.underflow, 1u);
  EXPECT_EQ(a.find(In{0.5f, 0}, 7, flags), nullptr) << "seq 7 and 6: past the index";
  EXPECT_EQ(a.find(In{2.5f, 2}, 0, flags), nullptr) << "seq 0 is item 0";
}

using Memo = ResultMemo<In, int>;

// A result filled is found in later windows, only for the same bits; an
// input that comes again in its own window is the earlier one's miss; a
// miss not filled (a result that raised a flag) is a miss again later.
TEST(ResultMemoTest, FilledResultsAreFoundByTheirBitsInLaterWindows) {
  Memo memo(4);
  memo.begin();
  const In a{1.5f, 1}, b{2.5f, 2}, c{-0.0f, 3};
  const Memo::Probe pa = memo.probe(a, 0);
  EXPECT_EQ(pa.found, Memo::Found::miss);
  EXPECT_EQ(memo.probe(b, 1).found, Memo::Found::miss);
  Memo::Probe p = memo.probe(a, 2);  // again in its window: the result of miss 0
  ASSERT_EQ(p.found, Memo::Found::same);
  EXPECT_EQ(p.miss, 0u);
  memo.fill(pa.slot, 0, 10);  // b's result raised a flag: not filled
  memo.begin();
  p = memo.probe(a, 0);
  ASSERT_EQ(p.found, Memo::Found::hit);
  EXPECT_EQ(*p.out, 10);
  EXPECT_EQ(memo.probe(In{1.5f, 2}, 0).found, Memo::Found::miss);  // one field differs
  EXPECT_EQ(memo.probe(b, 1).found, Memo::Found::miss);
  const Memo::Probe pc = memo.probe(c, 2);
  EXPECT_EQ(pc.found, Memo::Found::miss);
  memo.fill(pc.slot, 2, 30);
  memo.begin();
  EXPECT_EQ(memo.probe(In{0.0f, 3}, 0).found, Memo::Found::miss) << "+0 is not -0's bits";
  EXPECT_EQ(memo.probe(c, 0).found, Memo::Found::hit);
}

// clear() forgets every result (a matrix or mode changed).
TEST(ResultMemoTest, ClearForgetsEveryResult) {
  Memo memo(4);
  memo.begin();
  const In a{1.5f, 1};
  memo.fill(memo.probe(a, 0).slot, 0, 10);
  memo.clear();
  memo.begin();
  EXPECT_EQ(memo.probe(a, 0).found, Memo::Found::miss);
}

// Inputs that share a slot: the later claims it, and the earlier's result,
// filled after that, is not kept (it would be found under the later's
// claim); the later's is.
TEST(ResultMemoTest, AResultWhoseSlotALaterInputClaimedIsNotKept) {
  Memo memo(1);  // two slots
  const In a{1.0f, 1};
  // An input that takes a's slot: after it, a is a miss in its own window.
  In x{};
  bool found = false;
  for (std::uint32_t tag = 2; tag < 100 && !found; ++tag) {
    x = In{2.0f, tag};
    memo.begin();
    memo.probe(a, 0);
    memo.probe(x, 1);
    found = memo.probe(a, 2).found == Memo::Found::miss;
  }
  ASSERT_TRUE(found);
  memo.begin();
  const Memo::Probe pa = memo.probe(a, 0), px = memo.probe(x, 1);
  EXPECT_EQ(pa.found, Memo::Found::miss);
  EXPECT_EQ(px.found, Memo::Found::miss);
  EXPECT_EQ(pa.slot, px.slot);
  memo.fill(pa.slot, 0, 10);  // the slot is x's now
  memo.fill(px.slot, 1, 20);
  memo.begin();
  const Memo::Probe p = memo.probe(x, 0);
  ASSERT_EQ(p.found, Memo::Found::hit);
  EXPECT_EQ(*p.out, 20);
  EXPECT_EQ(memo.probe(a, 1).found, Memo::Found::miss);
}

}  // namespace
}  // namespace gfx::pipeline
