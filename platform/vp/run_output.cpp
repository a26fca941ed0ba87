// SPDX-License-Identifier: Apache-2.0
#include "run_output.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <regex>
#include <system_error>

#include <fmt/format.h>

#include "gfx/config/input_error.h"
#include "gfx/config/schema.h"
#include "gfx/scene/mesh.h"
#include "gfx/sweep/metrics.h"

namespace gfx::vp {

bool load_config_and_scene(const std::string& config, const std::vector<std::string>& overrides, config::Config& cfg,
                           program::SceneProgram& prog) {
  try {
    cfg = config::load_config(config, overrides);
    prog = program::build_scene_program(cfg);
  } catch (const config::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return false;
  }
  return true;
}

namespace fs = std::filesystem;

std::string prepare_out_dir(const std::string& dir) {
  std::error_code ec, ec_dir;
  fs::create_directories(dir, ec);
  if (!ec && !fs::is_directory(dir, ec_dir)) ec = ec_dir ? ec_dir : std::make_error_code(std::errc::not_a_directory);
  if (!ec && ::access(dir.c_str(), W_OK | X_OK) != 0) ec = std::error_code(errno, std::generic_category());
  return ec ? ec.message() : std::string();
}

std::string cannot_write(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return "is a folder";
  const bool existed = fs::exists(path, ec);
  std::FILE* f = std::fopen(path.c_str(), "a");
  if (!f) return std::strerror(errno);
  std::fclose(f);
  if (!existed) fs::remove(path, ec);
  return std::string();
}

std::string vcd_file(const std::string& option) {
  if (option.empty()) return option;
  return option.size() > 4 && option.compare(option.size() - 4, 4, ".vcd") == 0 ? option : option + ".vcd";
}

int remove_earlier_frames(const std::string& dir) {
  static const std::regex written(R"((frame|scanout)_[0-9]{4,}\.png)");
  int removed = 0;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    if (!e.is_regular_file(ec) || !std::regex_match(e.path().filename().string(), written)) continue;
    if (fs::remove(e.path(), ec)) ++removed;
  }
  return removed;
}

namespace {

bool names_a_file(const std::string& v) {
  return !v.empty() && v != "none" && v != "example" && !scene::is_builtin_model(v);  // example: the firmware's
}

std::string absolute_file(const config::Config& cfg, const std::string& v) {
  return fs::absolute(cfg.resolve_path(v)).lexically_normal().string();
}

}  // namespace

std::string effective_config_yaml(const config::Config& cfg, const std::vector<std::string>& overrides) {
  config::Config c = cfg;
  for (const config::KeySpec& k : config::schema()) {
    if (!k.file_path) continue;
    const std::string v = std::get<std::string>(k.get(c));
    if (names_a_file(v)) k.set(c, absolute_file(cfg, v));
  }
  for (const config::ListSpec& l : config::list_schema())
    for (const config::KeySpec& k : l.items) {
      if (!k.file_path) continue;
      for (std::size_t i = 0; i < l.size(c); ++i) {
        const std::string v = std::get<std::string>(k.get_at(c, i));
        if (names_a_file(v)) k.set_at(c, i, absolute_file(cfg, v));
      }
    }
  std::string head = fmt::format("# The effective config of a vp run (vp {}): {}", version(),
                                 cfg.path.empty() ? std::string("the defaults") : cfg.path);
  for (const std::string& o : overrides) head += "\n#   --set " + o;
  head +=
      "\n# Every key, with the value the run used; files as absolute paths. `vp run` takes this file as it is\n"
      "# and reproduces the run (vp keys describes each key).\n";
  return head + config::dump_yaml(c, true);
}

void add_run_facts(output::RunStats& stats, const config::Config& cfg, const std::vector<std::string>& overrides) {
  for (output::StageStats& s : stats.stages) {
    try {
      s.clock_mhz = cfg.platform.clocks.mhz(cfg.ip.stage(s.name).clock);
    } catch (const std::out_of_range&) {
      s.clock_mhz = cfg.platform.clocks.sys_mhz;  // a stage the config does not time
    }
  }
  stats.config_path = cfg.path;
  stats.overrides = overrides;
  stats.version = version();
  if (stats.sim_time_ps > 0) {
    const sweep::BoundingUnit b = sweep::bounding_unit(output::to_json(stats), cfg);
    stats.bounding_stage = b.name;
    stats.bounding_stage_busy_pct = 100.0 * b.busy_ns / stats.sim_time_ns();
  }
}

}  // namespace gfx::vp
