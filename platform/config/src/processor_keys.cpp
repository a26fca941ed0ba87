// SPDX-License-Identifier: Apache-2.0
// The processor's keys (platform.cpu.*) against the fidelity: at reference
// no processor runs, so a value other than the default would be ignored
// silently; it is refused instead, where it was set.
#include <fmt/format.h>

#include "gfx/config/config.h"
#include "gfx/config/processor_keys.h"
#include "gfx/config/schema.h"

namespace gfx::config {

namespace {

const std::string kProcessorPrefix = "platform.cpu.";

bool is_processor_key(const KeySpec& k) { return k.path.compare(0, kProcessorPrefix.size(), kProcessorPrefix) == 0; }

}  // namespace

void check_processor_keys(const Config& c) {
  if (c.platform.fidelity != Fidelity::reference) return;
  const Config defaults;
  for (const KeySpec& k : schema()) {
    if (!is_processor_key(k)) continue;
    const std::string value = value_text(k, k.get(c));
    if (value == value_text(k, k.get(defaults))) continue;
    throw c.error_at(k.path, fmt::format("no processor runs at platform.fidelity reference, so {} would be ignored: "
                                         "set platform.fidelity to lt, at or cycle, or leave platform.cpu.* at their "
                                         "defaults",
                                         value));
  }
}

std::vector<std::string> processor_default_overrides() {
  const Config defaults;
  std::vector<std::string> out;
  for (const KeySpec& k : schema())
    if (is_processor_key(k)) out.push_back(k.path + "=" + value_text(k, k.get(defaults)));
  return out;
}

}  // namespace gfx::config
