// SPDX-License-Identifier: Apache-2.0
// The processor's keys (platform.cpu.*) against the fidelity.
#pragma once

#include <string>
#include <vector>

#include "gfx/config/config.h"

namespace gfx::config {

// At fidelity reference no processor runs: a platform.cpu.* key other than
// its default is an InputError where it was set (apply_overrides checks it).
void check_processor_keys(const Config& c);

// "platform.cpu.KEY=default" for each, for a run a tool derives at reference
// from a config that may set them.
std::vector<std::string> processor_default_overrides();

}  // namespace gfx::config
