// SPDX-License-Identifier: Apache-2.0
// vp's version (the project's, from CMake) and the source tree it was built
// from (build_info.cpp). A header of its own, without CLI11: build_info.cpp
// is the one file of vp compiled with a path on its line, so it misses the
// compiler cache in every new clone and should cost little to compile.
#pragma once

namespace gfx::vp {

const char* version();
const char* source_dir();

}  // namespace gfx::vp
