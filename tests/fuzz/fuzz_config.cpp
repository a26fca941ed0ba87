// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the config loader (platform/config) on arbitrary text.
//
// Input: YAML text, optionally followed by --set overrides, each introduced
// by a 0xFF byte (which cannot occur in UTF-8 text).
// Invariants:
// - bad input throws config::InputError and nothing else; its what() is one
//   line starting with the file ("fuzz.yaml") or the override ("--set ...");
//   a line number, if any, lies inside the text;
// - a config that loads survives dump_yaml -> parse_config unchanged (the
//   dump of the reloaded config is the same text).
#include <cstdint>
#include <exception>
#include <string>
#include <vector>

#include "fuzz_check.h"
#include "gfx/config/config.h"

namespace {

using gfx::config::InputError;

const char* const kFile = "fuzz.yaml";

void check_error(const InputError& e, const std::string& text) {
  const std::string what = e.what();
  FUZZ_CHECK(what.find('\n') == std::string::npos && what.find('\r') == std::string::npos,
             "error is not one line: {}", what);
  FUZZ_CHECK(!e.message.empty(), "error without a message: {}", what);
  FUZZ_CHECK(e.file == kFile || e.file.rfind("--set ", 0) == 0, "error names no file: {}", what);
  FUZZ_CHECK(what.rfind(e.file, 0) == 0 || e.file.find_first_of("\n\r") != std::string::npos,
             "what() does not start with the file: {}", what);
  if (e.file == kFile) {
    long long lines = 1;
    for (char c : text) lines += c == '\n';
    FUZZ_CHECK(e.line >= 0 && e.line <= lines, "line {} outside the {} lines: {}", e.line, lines, what);
  } else {
    FUZZ_CHECK(e.line == 0, "an override has no lines: {}", what);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t sep = input.find('\xff', start);
    parts.push_back(input.substr(start, sep == std::string::npos ? std::string::npos : sep - start));
    if (sep == std::string::npos) break;
    start = sep + 1;
  }
  const std::string text = parts.front();
  // An override is a command-line argument: it ends at a NUL byte.
  std::vector<std::string> overrides;
  for (auto it = parts.begin() + 1; it != parts.end(); ++it) overrides.push_back(it->substr(0, it->find('\0')));

  gfx::config::Config c;
  try {
    c = gfx::config::parse_config(text, kFile, overrides);
  } catch (const InputError& e) {
    check_error(e, text);
    return 0;
  } catch (const std::exception& e) {
    FUZZ_CHECK(false, "bad input threw something other than InputError: {}", e.what());
  }

  const std::string dump = gfx::config::dump_yaml(c);
  std::string again;
  try {
    again = gfx::config::dump_yaml(gfx::config::parse_config(dump, kFile));
  } catch (const std::exception& e) {
    FUZZ_CHECK(false, "the dump of a loaded config does not load: {}\n{}", e.what(), dump);
  }
  FUZZ_CHECK(again == dump, "dump -> load -> dump changed the config:\n{}\n---\n{}", dump, again);
  return 0;
}
