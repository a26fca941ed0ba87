// SPDX-License-Identifier: Apache-2.0
// One logger for the whole platform, on spdlog: each module logs through its
// own named logger, whose level is set on its own (vp run --log LEVEL sets
// every module, --log MODULE=LEVEL one; the flags repeat and combine, later
// ones winning). Every logger writes to one sink: stderr, message only (the
// messages carry their own simulated time where it matters), or a test's
// Capture.
//
// The modules and what they say:
//   regs     debug: every register access (--log-regs = --log regs=debug);
//            warn: register misuse (ERROR register bits), ignored events
//   cpu      error: a CPU model used against its contract (then it throws)
//   cycle    debug: the cycle engine's activations, passes and evaluations
//   systemc  SystemC's own reports: info (e.g. "stopped by user"), warning,
//            error (SC_INFO, SC_WARNING, SC_ERROR and SC_FATAL)
// Levels: trace, debug, info, warn, error, off. Default: warn.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <spdlog/logger.h>

namespace gfx::log {

// The module names above, in that order.
const std::vector<std::string>& modules();

// The module's logger, made on first use at the module's level. Only the
// names of modules() are accepted (std::invalid_argument otherwise).
spdlog::logger& get(std::string_view module);

// Applies one --log value: "LEVEL" (every module) or "MODULE=LEVEL";
// std::invalid_argument with one line naming what is wrong.
void apply(std::string_view spec);
// Every module back to the default level (warn).
void reset();

// Routes SystemC's reports to module `systemc` (SC_ERROR and SC_FATAL keep
// their default actions after logging: they throw or abort as before).
void take_systemc_reports();

// While alive, every logger's lines go to lines() (and to on_line, when
// given) instead of stderr.
class Capture {
 public:
  Capture();
  explicit Capture(std::function<void(const std::string&)> on_line);
  ~Capture();
  Capture(const Capture&) = delete;
  Capture& operator=(const Capture&) = delete;
  std::vector<std::string> lines() const;
  void clear();

 private:
  std::shared_ptr<struct CaptureSink> sink_;
};

}  // namespace gfx::log
