// SPDX-License-Identifier: Apache-2.0
// GoogleTest checks the stage test benches share: a frame's markers around
// its items, and the stamps of back-to-back items.
#pragma once

#include <cstddef>
#include <vector>

#include <gtest/gtest.h>

#include "gfx/pipeline/testing/stage_bench.h"

namespace gfx::pipeline::testing {

// frame_start, n items, frame_end, in that order; frame_start stamped no
// later than the first item and frame_end no earlier than any item.
template <class Out>
void expect_one_frame(const std::vector<Token<Out>>& tokens, std::size_t n_items) {
  ASSERT_EQ(tokens.size(), n_items + 2);
  EXPECT_EQ(tokens.front().kind, TokenKind::frame_start);
  EXPECT_EQ(tokens.back().kind, TokenKind::frame_end);
  for (std::size_t k = 1; k + 1 < tokens.size(); ++k) {
    EXPECT_EQ(tokens[k].kind, TokenKind::item) << "token " << k;
    EXPECT_LE(tokens.front().t, tokens[k].t) << "token " << k;
    EXPECT_GE(tokens.back().t, tokens[k].t) << "token " << k;
  }
}

// The item tokens' stamps, in order.
template <class Out>
std::vector<sc_time> item_stamps(const std::vector<Token<Out>>& tokens) {
  std::vector<sc_time> v;
  for (const auto& t : tokens)
    if (t.kind == TokenKind::item) v.push_back(t.t);
  return v;
}

// Back-to-back items all available at 0 through a stage of latency L and
// initiation interval I cycles of `period`: item k is ready at (k*I + L) * P.
inline std::vector<sc_time> back_to_back(std::size_t n, unsigned latency, unsigned ii, sc_time period) {
  std::vector<sc_time> v;
  for (std::size_t k = 0; k < n; ++k) v.push_back(period * static_cast<double>(k * ii + latency));
  return v;
}

}  // namespace gfx::pipeline::testing
