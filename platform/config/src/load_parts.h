// SPDX-License-Identifier: Apache-2.0
// The loader's parts (load_config.cpp), each in its own file: the key tree,
// its walk and the unknown-key message (key_tree.cpp), the rules
// between keys (rules.cpp), and the checks of the text before yaml-cpp
// reads it (yaml_text.cpp). Private to gfx_config.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gfx/config/config.h"
#include "gfx/config/schema.h"

namespace gfx::config::detail {

// The keys as a tree: a section ("platform", "platform.clocks") holds keys,
// lists and sections in schema order, a section's lists after its keys. A
// node is a key (key set), a list (list set) or a section (neither).
struct KeyNode {
  std::string name;  // the last part of the path ("" for the root)
  const KeySpec* key = nullptr;
  const ListSpec* list = nullptr;
  std::vector<KeyNode> children;

  bool is_section() const { return key == nullptr && list == nullptr; }
  // The node at a dotted path below this one ("" = this), or nullptr.
  const KeyNode* find(const std::string& relative) const;
  std::vector<std::string> child_names() const;
};
// The schema's keys and lists.
const KeyNode& key_tree();
// The keys of one item of a list (paths relative to the item).
KeyNode item_tree(const ListSpec& l);

// What walk_keys calls, in the tree's order: keys, sections (their nodes
// between begin_section and end_section) and lists with items (an empty
// list is the default, left out): a list's items between begin_list and
// end_list, each item's keys and sections between begin_item and end_item.
class KeyVisitor {
 public:
  virtual ~KeyVisitor() = default;
  virtual void begin_section(const std::string& name) = 0;
  virtual void end_section() = 0;
  virtual void key(const std::string& name, const KeySpec& k, const Value& v) = 0;
  virtual void begin_list(const std::string& name, const ListSpec& l) = 0;
  virtual void end_list() = 0;
  virtual void begin_item(std::size_t index) = 0;
  virtual void end_item() = 0;
};
// Walks c's keys; with `include`, only the keys it takes (a section none of
// whose keys it takes, and which has no list with items, is left out).
void walk_keys(const Config& c, KeyVisitor& v, const std::function<bool(const KeySpec&)>& include = {});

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
