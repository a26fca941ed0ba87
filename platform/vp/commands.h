// SPDX-License-Identifier: Apache-2.0
// The sub-commands of `vp`. Each file that defines one has a register
// function that adds its options to the CLI11 app and returns the action to
// run if that sub-command was chosen. An action returns the process exit
// status: 0 success, 2 bad input (config, scene, model, command line), 1
// anything else.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "build_info.h"

namespace gfx::vp {

struct Command {
  CLI::App* app = nullptr;         // the sub-command, to ask whether it was parsed
  std::function<int()> action;     // runs it
};

// vp run CONFIG [--set key=value]... [--out DIR] [--log-regs]
Command register_run(CLI::App& app);

// vp keys [PATTERN]: the config keys with their defaults, descriptions and values
Command register_keys(CLI::App& app);

// vp unit-bench CONFIG --stage S [--items N] [--line-pixels L]: one unit alone at cycle, JSON
Command register_unit_bench(CLI::App& app);

// vp tradeoff CONFIG [--out DIR]: every fidelity x number format, cost and error
Command register_tradeoff(CLI::App& app);

// vp sweep SWEEP [--out DIR] [-j N] [--resume] [--list] [--merge DIR...] [--point ID]
Command register_sweep(CLI::App& app);

// vp bench [--out DIR] [--repeat N] [--levels ...] [--formats ...] [--scenes ...]: wall time and the goals
Command register_bench(CLI::App& app);

// vp reproduce-thesis [--config FILE] [--scene FILE] [--out DIR]: the thesis's figures at cycle
Command register_reproduce_thesis(CLI::App& app);

// The path of this vp executable (for commands that run vp in child processes).
std::string self_path();

}  // namespace gfx::vp
