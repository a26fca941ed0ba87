// SPDX-License-Identifier: Apache-2.0
// Shared by the libFuzzer targets in tests/fuzz: FUZZ_CHECK(cond, fmt, ...)
// states an invariant; when it fails it prints one line (file, line, the
// condition and the formatted detail) and aborts, which libFuzzer reports
// as a crash and saves the input. The targets also build without libFuzzer
// (replay_main.cpp) so the seed corpora run in the ordinary test suite.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

#include <fmt/format.h>

#define FUZZ_CHECK(cond, ...)                                                                   \
  do {                                                                                         \
    if (!(cond)) {                                                                             \
      std::fprintf(stderr, "%s:%d: invariant failed: %s: %s\n", __FILE__, __LINE__, #cond,     \
                   fmt::format(__VA_ARGS__).c_str());                                          \
      std::abort();                                                                            \
    }                                                                                          \
  } while (0)

namespace gfx::fuzz {

// Reads fixed-size little-endian fields off the front of the input; past the
// end it gives zeros, so every input decodes to something.
class Bytes {
 public:
  Bytes(const unsigned char* data, std::size_t size) : p_(data), end_(data + size) {}

  bool empty() const { return p_ == end_; }
  std::size_t left() const { return static_cast<std::size_t>(end_ - p_); }

  template <class U>
  U take() {
    U v = 0;
    for (std::size_t i = 0; i < sizeof(U); ++i)
      if (p_ != end_) v = static_cast<U>(v | static_cast<U>(static_cast<U>(*p_++) << (8 * i)));
    return v;
  }
  unsigned char byte() { return take<unsigned char>(); }

 private:
  const unsigned char* p_;
  const unsigned char* end_;
};

}  // namespace gfx::fuzz
