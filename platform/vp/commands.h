// The sub-commands of `vp`. Each returns the process exit status: 0 success,
// 2 bad input (config, scene, model, command line), 1 anything else.
#pragma once

#include <string>
#include <vector>

namespace gfx::vp {

struct RunOptions {
  std::string config;
  std::vector<std::string> overrides;  // --set key=value
  std::string out_dir = "out";
  bool log_registers = false;  // --log-regs
};

int run_command(const RunOptions& options);

}  // namespace gfx::vp
