// SPDX-License-Identifier: Apache-2.0
// The repository's top folder, where the tests find configs, models and
// test data. Compiled into one file (source_dir.cpp) rather than defined
// for every test: a path on every compile line would make each clone or
// worktree miss the compiler cache for every test.
#pragma once

#include <string>

namespace gfx::testing {

std::string source_dir();

}  // namespace gfx::testing
