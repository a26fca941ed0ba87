// SPDX-License-Identifier: Apache-2.0
#include "gfx/testing/source_dir.h"

namespace gfx::testing {

std::string source_dir() { return GFX_SOURCE_DIR; }

}  // namespace gfx::testing
