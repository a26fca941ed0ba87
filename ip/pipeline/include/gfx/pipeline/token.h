// SPDX-License-Identifier: Apache-2.0
// What travels in a stage-to-stage TLM FIFO: a batch of tokens. A token is an
// item or a frame marker, stamped with the time it is available to the next
// stage. At fidelity `at` every batch holds one token (one item per FIFO
// transfer); at `lt` a batch holds many and time travels in the stamps.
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
  // lt: the index in the CPU's batch of the vertex this item comes from (a
  // stage's results carry the seq of the item it worked on; look_ahead.h).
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
