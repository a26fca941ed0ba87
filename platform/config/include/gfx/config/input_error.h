// InputError: bad input from the user (a config, a --set override, a scene,
// an OBJ model), reported on one line that names where it came from:
//
//   FILE:LINE: KEY: message      configs/x.yaml:7: platform.fidelity: expected ...
//   FILE: KEY: message           (no line known)
//   FILE:LINE: message           (no key, e.g. an OBJ line or a YAML syntax error)
//
// For a --set override the "file" is the override itself
// ("--set platform.fidelity=fast") and there is no line. `vp` exits with
// status 2 on an InputError.
#pragma once

#include <stdexcept>
#include <string>

namespace gfx::config {

struct InputError : std::runtime_error {
  InputError(std::string file, int line, std::string key, std::string message);

  std::string file;     // config or OBJ path, or "--set KEY=VALUE"
  int line = 0;         // 1-based; 0 if none
  std::string key;      // dotted path ("platform.clocks.sys_mhz"); empty if none
  std::string message;  // what is wrong, without the location
};

}  // namespace gfx::config
