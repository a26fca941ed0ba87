// Running `vp` itself in a child process (SystemC elaborates once per
// process, so commands that compare many runs start one process a run).
#pragma once

#include <string>
#include <vector>

namespace gfx::vp {

struct ChildResult {
  int exit_status = -1;  // the child's exit status, or -1 if it died of a signal
  int signal = 0;
  std::string output;    // what it wrote to stdout and stderr
};

// Runs self_path() with `args`, without a shell; output captured.
ChildResult run_vp_child(const std::vector<std::string>& args);

}  // namespace gfx::vp
