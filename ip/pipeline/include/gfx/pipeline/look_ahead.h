// SPDX-License-Identifier: Apache-2.0
// Fidelity lt: a stage's results worked out ahead for a batch of the CPU's
// vertices (LtFabric gathers the batch before it carries it), so that pure
// arithmetic (the input converters, the matrix units) runs over the whole
// batch in the batch kernels (matrix_batch.h) instead of item by item.
//
// The stage prepares in[k] -> out[k] with the flags item k raised; when it
// then works on an item it looks for the item among the prepared ones by the
// index of the CPU vertex the item came from (Token::seq; the clipper's first
// endpoint comes from the vertex before) and takes the prepared result only
// if the prepared input has the same bits as the item. The stage's work is a
// pure function of its input (the matrix and the modes cannot change within a
// batch: every CPU access but a vertex write carries the batch first), so a
// result taken is the result the stage would compute, flags included; an item
// not found (a clipped endpoint, a line across two batches) is computed as
// before.
//
// A batch sends most positions more than once (a mesh's vertex is in several
// of its edges), so the fabric prepares each distinct vertex once: in[k] are
// the distinct ones and a LookAheadIndex says which k each CPU vertex is.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

#include "gfx/numeric/float_flags.h"
#include "gfx/pipeline/items.h"

namespace gfx::pipeline {

// Whether two items have the same bits (of their members: a Vertex<double>
// has padding, which is not compared).
template <class X>
bool same_bits(const X& a, const X& b) {
  return std::memcmp(&a, &b, sizeof(X)) == 0;
}
template <class T>
bool same_bits(const Vertex<T>& a, const Vertex<T>& b) {
  return std::memcmp(&a.v, &b.v, sizeof(a.v)) == 0 && a.color == b.color;
}

// Which prepared item each CPU vertex of the batch is: slot[seq] for seq <
// seqs. Without one (slot null) item k is CPU vertex k.
struct LookAheadIndex {
  const std::uint32_t* slot = nullptr;
  std::size_t seqs = 0;
};

template <class In, class Out>
class LookAhead {
 public:
  // Forgets what was prepared; n items to be prepared next (resize only),
  // found through `index`.
  void reset(std::size_t n, const LookAheadIndex& index = {}) {
    index_ = n ? index : LookAheadIndex{};
    in_.resize(n);
    out_.resize(n);
    flag_slot_.assign(n, 0);
    flags_.clear();
  }
  std::size_t size() const { return in_.size(); }
  In* inputs() { return in_.data(); }
  Out* outputs() { return out_.data(); }
  const Out* outputs() const { return out_.data(); }
  // Item k raised `f` (called for the items that raised any, once each).
  void set_flags(std::size_t k, const numeric::FloatFlags& f) {
    flags_.push_back(f);
    flag_slot_[k] = static_cast<std::uint32_t>(flags_.size());
  }

  // The prepared result for `item` (from CPU vertex `seq`, or the one
  // before), adding its flags to `flags`; nullptr if none has its bits.
  const Out* find(const In& item, std::uint32_t seq, numeric::FloatFlags& flags) const {
    if (in_.empty()) return nullptr;
    const Out* r = find_at(item, seq, flags);
    return r != nullptr ? r : find_at(item, seq - 1, flags);
  }

 private:
  const Out* find_at(const In& item, std::uint32_t s, numeric::FloatFlags& flags) const {
    const std::uint32_t k = index_.slot == nullptr ? s : s < index_.seqs ? index_.slot[s] : UINT32_MAX;
    if (k >= in_.size() || !same_bits(in_[k], item)) return nullptr;
    if (flag_slot_[k]) flags += flags_[flag_slot_[k] - 1];
    return &out_[k];
  }

  LookAheadIndex index_;
  std::vector<In> in_;
  std::vector<Out> out_;
  std::vector<std::uint32_t> flag_slot_;  // 0: no flag; else index + 1 into flags_
  std::vector<numeric::FloatFlags> flags_;
};

// Results a stage worked out before, found by the bits of their input: a
// direct-mapped table of 2^slot_bits slots, each the latest result whose
// input hashed there. For a stage whose result is a pure function of its
// input while its setup stands (clear() when the matrix or mode changes):
// a mesh sends each vertex in several of its edges, a few tokens apart or
// a ring of the mesh later, and it need not be worked out again.
//
// A batch of inputs is looked up in one window (begin()): probe() says for
// each whether its result is known (hit), is the result of an earlier input
// of the window still to be worked out (same: the index given then), or is
// to be worked out (miss: the slot is claimed for it under the index
// given); fill() keeps a missed result once worked out. Only results that
// raised no flag are to be filled, so a result found raises none, as
// working it out again would not.
template <class In, class Out>
class ResultMemo {
  static_assert(std::is_trivially_copyable_v<In> && sizeof(In) % 4 == 0, "hashed as 32-bit words");

 public:
  explicit ResultMemo(unsigned slot_bits) : slots_(std::size_t{1} << slot_bits), shift_(64 - slot_bits) {}

  enum class Found : std::uint8_t { hit, same, miss };
  struct Probe {
    Found found;
    const Out* out;      // hit
    std::uint32_t miss;  // same: the index the earlier input was given
    std::size_t slot;    // miss: where to fill()
  };

  // Forgets every result.
  void clear() { next_epoch(epoch_); }
  // A new window of probes.
  void begin() { next_epoch(window_); }
  Probe probe(const In& in, std::uint32_t miss) {
    const std::size_t k = slot(in);
    Slot& s = slots_[k];
    if (std::memcmp(&s.in, &in, sizeof(In)) == 0) {
      if (s.epoch == epoch_) return Probe{Found::hit, &s.out, 0, k};
      if (s.window == window_) return Probe{Found::same, nullptr, s.miss, k};
    }
    s.in = in;
    s.epoch = 0;
    s.window = window_;
    s.miss = miss;
    return Probe{Found::miss, nullptr, miss, k};
  }
  // The result of the input missed under `miss` in this window at `slot`
  // (its probe's), unless a later miss took the slot.
  void fill(std::size_t slot, std::uint32_t miss, const Out& out) {
    Slot& s = slots_[slot];
    if (s.window != window_ || s.miss != miss) return;
    s.out = out;
    s.epoch = epoch_;
  }

 private:
  struct Slot {
    In in{};
    Out out{};
    std::uint32_t epoch = 0;   // the slot's result is valid in this epoch (0: none)
    std::uint32_t window = 0;  // claimed in this window ...
    std::uint32_t miss = 0;    // ... under this index
  };
  std::size_t slot(const In& in) const {
    std::uint64_t h = 0;
    for (std::size_t k = 0; k < sizeof(In) / 4; ++k) {
      std::uint32_t w;
      std::memcpy(&w, reinterpret_cast<const unsigned char*>(&in) + 4 * k, 4);
      h = (h ^ w) * 0x9E3779B97F4A7C15ull;
    }
    return static_cast<std::size_t>(h >> shift_);
  }
  // Counters start at 1 (0 marks none); after 2^32 - 1 steps the slots'
  // marks are reset too.
  void next_epoch(std::uint32_t& counter) {
    if (++counter == 0) {
      for (Slot& s : slots_) s.epoch = s.window = 0;
      epoch_ = window_ = 1;
    }
  }

  std::vector<Slot> slots_;
  unsigned shift_;
  std::uint32_t epoch_ = 1, window_ = 1;
};

}  // namespace gfx::pipeline
