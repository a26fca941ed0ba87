// SPDX-License-Identifier: Apache-2.0
// The config's text checked before yaml-cpp reads it: no control bytes, no
// text on which its parser would loop, and where a tab indents a line.
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include "gfx/config/input_error.h"
#include "load_parts.h"

namespace gfx::config::detail {

void reject_binary(const std::string& text, const std::string& file) {
  int line = 1, column = 1;
  for (unsigned char ch : text) {
    if (ch == '\n') {
      ++line;
      column = 1;
      continue;
    }
    if (ch < 0x20 && ch != '\t' && ch != '\r')
      throw InputError(file, line, "", fmt::format("not a text file (byte {:#04x} at column {})", ch, column));
    ++column;
  }
}

namespace {

// yaml-cpp 0.7's parser can stop making progress on some malformed text
// (",:\n-" for one): every HandleNextDocument then starts another empty
// document at the same place, and YAML::LoadAll never returns (found by
// tests/fuzz/fuzz_config). Walk the documents first and refuse text where a
// document starts where the previous one did.
struct DocumentStarts : YAML::EventHandler {
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& m) override { starts.push_back(m); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

}  // namespace

void check_documents(const std::string& text, const std::string& file) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts d;
  while (parser.HandleNextDocument(d)) {
    const std::size_t n = d.starts.size();
    if (n >= 2 && d.starts[n - 1].pos <= d.starts[n - 2].pos) {
      const YAML::Mark& m = d.starts[n - 1];
      throw InputError(file, m.line + 1, "",
                       fmt::format("not valid YAML: nothing can be read from here on (column {})", m.column + 1));
    }
  }
}

// The first line up to `last` whose indentation has a tab (line, column),
// if any: yaml-cpp reports it as whatever the tab makes of the structure
// ("illegal map value"), so a parse error there is named for what it is.
std::optional<std::pair<int, int>> tab_indentation(const std::string& text, int last) {
  int line = 1;
  for (std::size_t pos = 0; pos < text.size() && line <= last; ++line) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::size_t content = text.find_first_not_of(" \t", pos);
    if (content < end) {
      const std::size_t tab = text.find('\t', pos);
      if (tab < content) return std::make_pair(line, static_cast<int>(tab - pos) + 1);
    }
    pos = end + 1;
  }
  return std::nullopt;
}

}  // namespace gfx::config::detail
