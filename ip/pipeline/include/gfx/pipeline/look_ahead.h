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
#include <vector>

#include "gfx/numeric/float_flags.h"

namespace gfx::pipeline {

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
    for (std::uint32_t s : {seq, seq - 1}) {
      const std::uint32_t k = index_.slot == nullptr ? s : s < index_.seqs ? index_.slot[s] : UINT32_MAX;
      if (k < in_.size() && std::memcmp(&in_[k], &item, sizeof(In)) == 0) {
        if (flag_slot_[k]) flags += flags_[flag_slot_[k] - 1];
        return &out_[k];
      }
    }
    return nullptr;
  }

 private:
  LookAheadIndex index_;
  std::vector<In> in_;
  std::vector<Out> out_;
  std::vector<std::uint32_t> flag_slot_;  // 0: no flag; else index + 1 into flags_
  std::vector<numeric::FloatFlags> flags_;
};

}  // namespace gfx::pipeline
