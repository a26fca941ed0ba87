// SPDX-License-Identifier: Apache-2.0
// What CMake tells vp about its build (platform/vp/CMakeLists.txt): the one
// file compiled with it.
#include "build_info.h"

#ifndef GFX_VERSION
#error "GFX_VERSION and GFX_SOURCE_DIR are defined by platform/vp/CMakeLists.txt"
#endif

namespace gfx::vp {

const char* version() { return GFX_VERSION; }
const char* source_dir() { return GFX_SOURCE_DIR; }

}  // namespace gfx::vp
