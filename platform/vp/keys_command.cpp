// SPDX-License-Identifier: Apache-2.0
// `vp keys [PATTERN]`: every config key with its default, description and
// type, from the schema (the table the loader checks configs against), one
// line a key, in the order of configs/default.yaml. PATTERN selects keys:
// a key or a section ("ip.clipper"), dotted parts with '*' for one part
// ("ip.*.fifo_depth"; a shorter pattern matches the keys under what it
// matches), or any other text found in the key's path ("fifo").
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.h"
#include "gfx/config/config.h"
#include "gfx/config/schema.h"

namespace gfx::vp {

namespace {

struct KeyRow {
  std::string key, value, doc;
};

bool matches(const std::string& pattern, const std::string& key) {
  if (pattern.empty() || key == pattern || key.compare(0, pattern.size() + 1, pattern + ".") == 0) return true;
  if (pattern.find('*') == std::string::npos) return key.find(pattern) != std::string::npos;
  const std::vector<std::string> want = config::split_path(pattern), have = config::split_path(key);
  if (want.size() > have.size()) return false;
  for (std::size_t i = 0; i < want.size(); ++i)
    if (want[i] != "*" && want[i] != have[i]) return false;
  return true;
}

// The description, with the values it takes unless it says them already.
std::string described(const config::KeySpec& k) {
  const std::string t = config::type_text(k);
  return k.doc.find(t) != std::string::npos ? k.doc : k.doc + " (" + t + ")";
}

std::vector<KeyRow> rows() {
  std::vector<KeyRow> out;
  const config::Config defaults;
  for (const config::KeySpec& k : config::schema())
    out.push_back({k.path, config::value_text(k, k.get(defaults)), described(k)});
  for (const config::ListSpec& l : config::list_schema()) {
    std::string items;
    for (const std::string& c : l.children("")) items += (items.empty() ? "" : ", ") + c;
    out.push_back({l.path, "[]", l.doc + " (a list of mappings: " + items + ")"});
    config::Config one;
    l.resize(one, 1);
    for (const config::KeySpec& k : l.items) {
      const bool required = std::find(l.required.begin(), l.required.end(), k.path) != l.required.end();
      out.push_back({l.path + "[]." + k.path, required ? "(required)" : config::value_text(k, k.get_at(one, 0)),
                     described(k)});
    }
  }
  return out;
}

int keys_command(const std::string& pattern) {
  std::vector<KeyRow> shown;
  for (KeyRow& r : rows())
    if (matches(pattern, r.key)) shown.push_back(std::move(r));
  if (shown.empty()) {
    std::fprintf(stderr, "vp keys: no key matches \"%s\" (vp keys with no pattern lists them all)\n", pattern.c_str());
    return 2;
  }
  std::size_t kw = 3, vw = 7;
  for (const KeyRow& r : shown) {
    kw = std::max(kw, r.key.size());
    vw = std::max(vw, std::min<std::size_t>(r.value.size(), 24));
  }
  std::printf("%s\n", fmt::format("{:<{}}  {:<{}}  {}", "KEY", kw, "DEFAULT", vw, "DESCRIPTION (VALUES)").c_str());
  for (const KeyRow& r : shown) std::printf("%s\n", fmt::format("{:<{}}  {:<{}}  {}", r.key, kw, r.value, vw, r.doc).c_str());
  return 0;
}

}  // namespace

Command register_keys(CLI::App& app) {
  auto pattern = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("keys", "List the config keys: default, description and values, from the schema");
  cmd->add_option("pattern", *pattern, "A key, a section (ip.clipper), a pattern with * for one part (ip.*.fifo_depth), "
                                       "or text in the key (fifo)");
  cmd->footer(
      "Examples:\n"
      "  vp keys                    every key\n"
      "  vp keys ip.clipper         the clipper's timing\n"
      "  vp keys 'ip.*.ii_cycles'   one key of every stage\n"
      "  vp keys clock              every key with \"clock\" in its path\n"
      "A config file sets them as YAML (configs/default.yaml sets every one); vp run --set KEY=VALUE overrides one.");
  return Command{cmd, [pattern] { return keys_command(*pattern); }};
}

}  // namespace gfx::vp
