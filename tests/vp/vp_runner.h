// SPDX-License-Identifier: Apache-2.0
// Test helper: run the `vp` binary as a user would and collect what it says.
#pragma once

#include <string>
#include <filesystem>

namespace gfx::test {

struct VpResult {
  int status = -1;
  std::string out, err;
};

std::string repo_path(const std::string& rel);
std::filesystem::path scratch_dir(const std::string& name);  // fresh, per process
std::string slurp(const std::filesystem::path& p);
VpResult run_vp(const std::string& args, const std::filesystem::path& dir);
int count_lines(const std::string& s);
std::string without_sanitizer_note(std::string err);  // ASan's SystemC stack note taken out

}  // namespace gfx::test
