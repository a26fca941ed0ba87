// SPDX-License-Identifier: Apache-2.0
// Shared checks for the mesh tests: the edge-list invariants of mesh.h.
#pragma once

#include <set>

#include <gtest/gtest.h>

#include "gfx/scene/mesh.h"

namespace gfx::scene::testing {

// Edges sorted, unique, smaller index first, in range; every position used.
inline void expect_well_formed(const Mesh& m) {
  std::set<std::uint32_t> used;
  for (std::size_t i = 0; i < m.edges.size(); ++i) {
    const auto& e = m.edges[i];
    ASSERT_LT(e[0], e[1]) << "edge " << i;
    ASSERT_LT(e[1], m.positions.size()) << "edge " << i;
    if (i > 0) {
      ASSERT_LT(m.edges[i - 1], e) << "edge " << i << ": not sorted or not unique";
    }
    used.insert(e[0]);
    used.insert(e[1]);
  }
  EXPECT_EQ(used.size(), m.positions.size()) << "positions no edge uses";
}

// V - E + F.
inline long long euler(const Mesh& m) {
  return static_cast<long long>(m.positions.size()) - static_cast<long long>(m.edges.size()) +
         static_cast<long long>(m.faces);
}

}  // namespace gfx::scene::testing
