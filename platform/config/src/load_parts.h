// SPDX-License-Identifier: Apache-2.0
// The loader's parts (load_config.cpp), each in its own file: the shape of
// the key tree and the unknown-key message (key_tree.cpp), the rules
// between keys (rules.cpp), and the checks of the text before yaml-cpp
// reads it (yaml_text.cpp). Private to gfx_config.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gfx/config/config.h"

namespace gfx::config::detail {

// Every proper prefix of a schema path ("platform", "platform.clocks", ...)
// with its children in schema order.
const std::map<std::string, std::vector<std::string>>& sections();
bool is_section(const std::string& path);
std::string join(const std::vector<std::string>& v, const char* sep = ", ");
// "unknown key (did you mean ...?)" or "(expected one of ... under ...)".
std::string unknown_key_message(const std::string& path);

// The rules between keys (a FIFO threshold within its depth, the frame
// buffers in the ZBT, the camera, ...); throws the InputError of the first
// one broken, at the key of it that was set.
void check_rules(const Config& c);

// A control byte: "not a text file", at its line and column.
void reject_binary(const std::string& text, const std::string& file);
// Text on which yaml-cpp would loop (a document starting where the
// previous one did): "not valid YAML: nothing can be read from here on".
void check_documents(const std::string& text, const std::string& file);
// The first line up to `last` whose indentation has a tab (line, column).
std::optional<std::pair<int, int>> tab_indentation(const std::string& text, int last);

}  // namespace gfx::config::detail
