// SPDX-License-Identifier: Apache-2.0
// The loggers, their levels and the one sink (see gfx/log/log.h).
#include "gfx/log/log.h"

#include <algorithm>
#include <map>
#include <mutex>
#include <stdexcept>

#include <fmt/format.h>
#include <spdlog/pattern_formatter.h>
#include <spdlog/sinks/base_sink.h>
#include <spdlog/sinks/dist_sink.h>
#include <spdlog/sinks/stdout_sinks.h>

namespace gfx::log {

struct CaptureSink final : spdlog::sinks::base_sink<std::mutex> {
  std::mutex lines_mutex;
  std::vector<std::string> lines;
  std::function<void(const std::string&)> on_line;

 protected:
  void sink_it_(const spdlog::details::log_msg& msg) override {
    std::lock_guard<std::mutex> lock(lines_mutex);
    lines.emplace_back(msg.payload.data(), msg.payload.size());
    if (on_line) on_line(lines.back());
  }
  void flush_() override {}
};

namespace {

constexpr auto kDefault = spdlog::level::warn;

struct Registry {
  std::mutex mutex;
  std::shared_ptr<spdlog::sinks::dist_sink_mt> sink = std::make_shared<spdlog::sinks::dist_sink_mt>();
  std::shared_ptr<spdlog::sinks::sink> stderr_sink = std::make_shared<spdlog::sinks::stderr_sink_mt>();
  std::map<std::string, std::shared_ptr<spdlog::logger>, std::less<>> loggers;
  std::map<std::string, spdlog::level::level_enum, std::less<>> levels;

  Registry() {
    stderr_sink->set_pattern("%v");
    sink->add_sink(stderr_sink);
    for (const std::string& m : modules()) levels[m] = kDefault;
  }
};

Registry& registry() {
  static Registry r;
  return r;
}

bool known(std::string_view module) {
  const auto& m = modules();
  return std::find(m.begin(), m.end(), module) != m.end();
}

std::string module_list() {
  std::string s;
  for (const std::string& m : modules()) s += (s.empty() ? "" : ", ") + m;
  return s;
}

spdlog::level::level_enum parse_level(std::string_view text, std::string_view spec) {
  static const std::map<std::string_view, spdlog::level::level_enum> names{
      {"trace", spdlog::level::trace}, {"debug", spdlog::level::debug}, {"info", spdlog::level::info},
      {"warn", spdlog::level::warn},   {"error", spdlog::level::err},   {"off", spdlog::level::off}};
  const auto it = names.find(text);
  if (it == names.end())
    throw std::invalid_argument(fmt::format("--log {}: '{}' is no level (trace, debug, info, warn, error, off)", spec,
                                            text));
  return it->second;
}

}  // namespace

const std::vector<std::string>& modules() {
  static const std::vector<std::string> m{"regs", "cpu", "cycle", "systemc"};
  return m;
}

spdlog::logger& get(std::string_view module) {
  if (!known(module))
    throw std::invalid_argument(fmt::format("gfx::log::get: no module '{}' ({})", module, module_list()));
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  auto it = r.loggers.find(module);
  if (it == r.loggers.end()) {
    auto logger = std::make_shared<spdlog::logger>(std::string(module), r.sink);
    logger->set_level(r.levels.find(module)->second);
    it = r.loggers.emplace(std::string(module), std::move(logger)).first;
  }
  return *it->second;
}

void apply(std::string_view spec) {
  const std::size_t eq = spec.find('=');
  std::vector<std::string> targets;
  spdlog::level::level_enum level;
  if (eq == std::string_view::npos) {
    level = parse_level(spec, spec);
    targets = modules();
  } else {
    const std::string_view module = spec.substr(0, eq);
    if (!known(module))
      throw std::invalid_argument(fmt::format("--log {}: '{}' is no module ({})", spec, module, module_list()));
    level = parse_level(spec.substr(eq + 1), spec);
    targets.emplace_back(module);
  }
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  for (const std::string& m : targets) {
    r.levels[m] = level;
    if (auto it = r.loggers.find(m); it != r.loggers.end()) it->second->set_level(level);
  }
}

void reset() {
  for (const std::string& m : modules()) apply(m + "=warn");
}

Capture::Capture() : Capture(nullptr) {}

Capture::Capture(std::function<void(const std::string&)> on_line) : sink_(std::make_shared<CaptureSink>()) {
  sink_->on_line = std::move(on_line);
  registry().sink->set_sinks({sink_});
}

Capture::~Capture() {
  Registry& r = registry();
  r.sink->set_sinks({r.stderr_sink});
}

std::vector<std::string> Capture::lines() const {
  std::lock_guard<std::mutex> lock(sink_->lines_mutex);
  return sink_->lines;
}

void Capture::clear() {
  std::lock_guard<std::mutex> lock(sink_->lines_mutex);
  sink_->lines.clear();
}

}  // namespace gfx::log
