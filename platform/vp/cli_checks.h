// SPDX-License-Identifier: Apache-2.0
// Checks of command-line values shared by the sub-commands, with messages in
// the words of docs/errors.md (CLI11's own range check prints the limits of
// a double: "-j 0" gave a 300-digit range).
#pragma once

#include <cerrno>
#include <cstdlib>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace gfx::vp {

// A count: a whole number >= min, written in decimal ("-j 0", "--items -5"
// and "--repeat 1.5" are refused before CLI11 converts them, so an unsigned
// option never wraps a negative number around).
inline CLI::Validator count_at_least(long long min) {
  return CLI::Validator(
      [min](std::string& text) -> std::string {
        const std::string bad = "expected a whole number >= " + std::to_string(min) + ", got " + text;
        if (text.empty() || text.find_first_not_of("+0123456789") != std::string::npos ||
            text.find('+', 1) != std::string::npos)
          return bad;
        errno = 0;
        char* end = nullptr;
        const long long v = std::strtoll(text.c_str(), &end, 10);
        if (errno != 0 || *end != '\0' || v < min) return bad;
        return std::string();
      },
      "COUNT>=" + std::to_string(min), "count");
}

// The options the sub-commands share, spelt once: the config file, its --set
// overrides, the output folder, and a count with its default shown.
inline void add_config_options(CLI::App* cmd, std::string& config, std::vector<std::string>& overrides,
                               const std::string& set_doc = "Override a config key: dotted.key=value (repeatable)") {
  cmd->add_option("config", config, "Platform config (YAML)")->required();
  cmd->add_option("--set", overrides, set_doc);
}
inline void add_out_option(CLI::App* cmd, std::string& out_dir) {
  cmd->add_option("--out", out_dir, "Output directory")->capture_default_str();
}
template <class T>
void add_count_option(CLI::App* cmd, const std::string& name, T& value, const std::string& doc) {
  cmd->add_option(name, value, doc)->capture_default_str()->check(count_at_least(1));
}

}  // namespace gfx::vp
