// SPDX-License-Identifier: Apache-2.0
// --log LEVEL | MODULE=LEVEL on every sub-command that runs the platform
// (gfx/log/log.h names the modules and levels). `vp run` and `vp unit-bench`
// apply it in their own process; the commands that start `vp run` children
// (sweep, bench, tradeoff, reproduce-thesis) check it first, then pass it to
// every child.
#pragma once

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "gfx/log/log.h"
#include "gfx/sweep/process.h"

namespace gfx::vp {

constexpr const char* kLogHelp =
    "Log level, for every module (LEVEL) or one (MODULE=LEVEL), repeatable, later ones winning; levels trace, debug, "
    "info, warn (default), error, off; modules regs (debug: every register access; warn: misuse), cpu, cycle "
    "(debug: the engine's counts), systemc (SystemC's reports)";

inline CLI::Option* add_log_option(CLI::App* cmd, std::vector<std::string>& specs, const std::string& where = "") {
  return cmd->add_option("--log", specs, where.empty() ? std::string(kLogHelp) : std::string(kLogHelp) + "; " + where);
}

// Applies the --log values in this process, in order. false (after one line
// on stderr naming the command and the value) when one is not a level or a
// module: bad input, exit 2.
inline bool apply_log(const std::vector<std::string>& specs, const char* command) {
  try {
    for (const std::string& spec : specs) gfx::log::apply(spec);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "vp %s: %s\n", command, e.what());
    return false;
  }
  return true;
}

// The same values as arguments of a child `vp run` / `vp unit-bench`.
inline std::vector<std::string> log_args(const std::vector<std::string>& specs) {
  std::vector<std::string> args;
  for (const std::string& spec : specs) args.insert(args.end(), {"--log", spec});
  return args;
}

// With --log, what one child run printed (its log lines on stderr, its own
// lines) goes to FILE after a line naming the run; the first run of a
// command makes FILE anew.
inline void keep_child_log(const std::vector<std::string>& specs, const std::string& file, bool first,
                           const std::vector<std::string>& args, const std::string& output) {
  if (specs.empty()) return;
  std::ofstream f(file, first ? std::ios::trunc : std::ios::app);
  f << "== vp " << sweep::shell_command(args) << "\n" << output;
  if (!output.empty() && output.back() != '\n') f << "\n";
}

}  // namespace gfx::vp
