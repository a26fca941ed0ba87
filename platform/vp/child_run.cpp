// SPDX-License-Identifier: Apache-2.0
#include "child_run.h"

#include <stdexcept>

#include "commands.h"

namespace gfx::vp {

ChildResult run_vp_child(const std::vector<std::string>& args) {
  std::vector<std::string> argv{self_path()};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildResult r = sweep::run_captured(argv);
  if (!r.started) throw std::runtime_error("cannot start " + argv[0] + ": " + r.error);
  return r;
}

}  // namespace gfx::vp
