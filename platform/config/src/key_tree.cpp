// SPDX-License-Identifier: Apache-2.0
// The shape of the key tree (the sections above the schema's keys) and the
// message for a key that is not in it.
#include <algorithm>

#include "gfx/config/schema.h"
#include "load_parts.h"

namespace gfx::config::detail {

namespace {

KeyNode& child(KeyNode& parent, const std::string& name) {
  for (KeyNode& n : parent.children)
    if (n.name == name) return n;
  KeyNode& n = parent.children.emplace_back();
  n.name = name;
  return n;
}

KeyNode& add_path(KeyNode& root, const std::string& path) {
  KeyNode* node = &root;
  for (const std::string& part : split_path(path)) node = &child(*node, part);
  return *node;
}

// `path` is the section's dotted path ("" for the root).
void add_sections(const KeyNode& n, const std::string& path, std::map<std::string, std::vector<std::string>>& out) {
  if (!n.is_section()) return;
  out[path] = n.child_names();
  for (const KeyNode& c : n.children) add_sections(c, path.empty() ? c.name : path + "." + c.name, out);
}

// Whether walk_keys writes anything of this node.
bool visible(const KeyNode& n, const Config& c, const std::function<bool(const KeySpec&)>& include) {
  if (n.key) return !include || include(*n.key);
  if (n.list) return n.list->size(c) != 0;
  return std::any_of(n.children.begin(), n.children.end(),
                     [&](const KeyNode& k) { return visible(k, c, include); });
}

// The nodes below `n`; `index`: the item whose keys they are (nullptr: the
// config's own keys).
void walk(const KeyNode& n, const Config& c, KeyVisitor& v, const std::function<bool(const KeySpec&)>& include,
          const std::size_t* index) {
  for (const KeyNode& k : n.children) {
    if (!visible(k, c, include)) continue;
    if (k.key) {
      v.key(k.name, *k.key, index ? k.key->get_at(c, *index) : k.key->get(c));
    } else if (k.list) {
      v.begin_list(k.name, *k.list);
      const KeyNode items = item_tree(*k.list);
      for (std::size_t i = 0; i < k.list->size(c); ++i) {
        v.begin_item(i);
        walk(items, c, v, {}, &i);
        v.end_item();
      }
      v.end_list();
    } else {
      v.begin_section(k.name);
      walk(k, c, v, include, index);
      v.end_section();
    }
  }
}

}  // namespace

const KeyNode* KeyNode::find(const std::string& relative) const {
  if (relative.empty()) return this;
  const KeyNode* node = this;
  for (const std::string& part : split_path(relative)) {
    auto it = std::find_if(node->children.begin(), node->children.end(),
                           [&](const KeyNode& n) { return n.name == part; });
    if (it == node->children.end()) return nullptr;
    node = &*it;
  }
  return node;
}

std::vector<std::string> KeyNode::child_names() const {
  std::vector<std::string> names;
  for (const KeyNode& n : children) names.push_back(n.name);
  return names;
}

const KeyNode& key_tree() {
  static const KeyNode root = [] {
    KeyNode r;
    for (const KeySpec& k : schema()) add_path(r, k.path).key = &k;
    for (const ListSpec& l : list_schema()) add_path(r, l.path).list = &l;
    return r;
  }();
  return root;
}

KeyNode item_tree(const ListSpec& l) {
  KeyNode r;
  for (const KeySpec& k : l.items) add_path(r, k.path).key = &k;
  return r;
}

void walk_keys(const Config& c, KeyVisitor& v, const std::function<bool(const KeySpec&)>& include) {
  walk(key_tree(), c, v, include, nullptr);
}

// Every proper prefix of a schema path ("platform", "platform.clocks", ...)
// with its children in schema order.
const std::map<std::string, std::vector<std::string>>& sections() {
  static const std::map<std::string, std::vector<std::string>> m = [] {
    std::map<std::string, std::vector<std::string>> out;
    add_sections(key_tree(), "", out);
    return out;
  }();
  return m;
}

bool is_section(const std::string& path) { return sections().count(path) != 0; }

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

std::string unknown_key_message(const std::string& path) {
  std::string best;
  std::size_t best_d = std::string::npos;
  auto consider = [&](const std::string& candidate) {
    std::size_t d = edit_distance(path, candidate);
    if (d < best_d) best_d = d, best = candidate;
  };
  for (const KeySpec& k : schema()) consider(k.path);
  for (const ListSpec& l : list_schema()) consider(l.path);
  for (const auto& s : sections())
    if (!s.first.empty()) consider(s.first);
  std::size_t dot = path.rfind('.');
  const std::size_t leaf_size = path.size() - (dot == std::string::npos ? 0 : dot + 1);
  if (best_d <= std::clamp<std::size_t>(leaf_size / 3, 1, 3)) return "unknown key (did you mean " + best + "?)";

  std::string parent = dot == std::string::npos ? "" : path.substr(0, dot);
  auto it = sections().find(parent);
  if (it == sections().end()) return "unknown key";
  return "unknown key (expected one of " + join(it->second) + (parent.empty() ? "" : " under " + parent) + ")";
}


}  // namespace gfx::config::detail
