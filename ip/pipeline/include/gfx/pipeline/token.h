// What travels in a stage-to-stage TLM FIFO: a batch of tokens. A token is an
// item or a frame marker, stamped with the time it is available to the next
// stage. At fidelity `at` every batch holds one token (one item per FIFO
// transfer); at `lt` a batch holds many and time travels in the stamps.
#pragma once

#include <cstdint>
#include <vector>

#include <systemc>

namespace gfx::pipeline {

enum class TokenKind : std::uint8_t { item, frame_start, frame_end };

template <class Item>
struct Token {
  TokenKind kind = TokenKind::item;
  Item item{};
  sc_core::sc_time t = sc_core::SC_ZERO_TIME;  // available to the next stage from then on
  std::uint64_t background_word = 0;           // frame_start: the clear colour, two pixels
};

template <class Item>
using Batch = std::vector<Token<Item>>;

// A token's kind as traces name it.
inline const char* token_kind_name(TokenKind k) {
  switch (k) {
    case TokenKind::item: return "item";
    case TokenKind::frame_start: return "frame_start";
    case TokenKind::frame_end: return "frame_end";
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
