// SPDX-License-Identifier: Apache-2.0
// What travels between stages: tokens, each an item or a frame marker,
// stamped with the time it is available to the next stage. The fabrics
// (fabric.h) hand them from stage to stage; a stage module alone (its test
// shell) takes a batch of them at a time from a TLM FIFO.
#pragma once

#include <cstdint>
#include <vector>

#include <systemc>

namespace gfx::pipeline {

// fence: sent after the last vertex when the host asks whether the pipeline
// is drained (STATUS.IDLE); every stage passes it on after its earlier work,
// the rasterizer reports it once everything before it is in the frame buffer.
// strip_restart: the next vertex starts a new line strip (STRIP_RESTART); the
// clipper's line assembler consumes it.
enum class TokenKind : std::uint8_t { item, frame_start, frame_end, fence, strip_restart };

template <class Item>
struct Token {
  TokenKind kind = TokenKind::item;
  Item item{};
  sc_core::sc_time t = sc_core::SC_ZERO_TIME;  // available to the next stage from then on
  std::uint64_t background_word = 0;           // frame_start: the clear colour, two pixels
  // How a stage finds what it prepared for this item (look_ahead.h): lt, the
  // index in the CPU's batch of the vertex the item comes from; at, the
  // item's index among those the stage looked ahead at in its FIFO. A
  // stage's results carry the seq of the item it worked on.
  std::uint32_t seq = 0;
};

template <class Item>
using Batch = std::vector<Token<Item>>;

// A token's kind as traces name it.
inline const char* token_kind_name(TokenKind k) {
  switch (k) {
    case TokenKind::item: return "item";
    case TokenKind::frame_start: return "frame_start";
    case TokenKind::frame_end: return "frame_end";
    case TokenKind::fence: return "fence";
    case TokenKind::strip_restart: return "strip_restart";
  }
  return "?";
}

template <class Item>
Token<Item> marker(TokenKind kind, sc_core::sc_time t, std::uint64_t background_word = 0) {
  Token<Item> m;
  m.kind = kind;
  m.t = t;
  m.background_word = background_word;
  return m;
}

}  // namespace gfx::pipeline
