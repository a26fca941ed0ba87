// SPDX-License-Identifier: Apache-2.0
// The effective config as JSON (for stats.json and debugging): every key of
// the schema, nested by its dotted path.
#pragma once

#include <nlohmann/json.hpp>

#include "gfx/config/config.h"

namespace gfx::config {

nlohmann::json to_json(const Config& c);

}  // namespace gfx::config
