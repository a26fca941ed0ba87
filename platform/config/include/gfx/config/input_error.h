// SPDX-License-Identifier: Apache-2.0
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

#include <cstddef>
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

// The whole text of a file the user named, or an InputError naming it:
// "cannot read WHAT: is a directory", "cannot open WHAT: <strerror>",
// "cannot read WHAT: <strerror>" (a read that failed, e.g. Input/output
// error) (WHAT: "config", "OBJ file", "sweep file").
std::string read_input_file(const std::string& path, const std::string& what);

// Levenshtein distance, for the "did you mean" of an unknown key or metric.
std::size_t edit_distance(const std::string& a, const std::string& b);

}  // namespace gfx::config
