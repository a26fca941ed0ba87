// SPDX-License-Identifier: Apache-2.0
// SystemC's reports through module `systemc` of the one logger.
#include <systemc>

#include "gfx/log/log.h"

namespace gfx::log {
namespace {

void handler(const sc_core::sc_report& report, const sc_core::sc_actions& actions) {
  if (actions & sc_core::SC_DISPLAY) {
    spdlog::level::level_enum level = spdlog::level::info;
    switch (report.get_severity()) {
      case sc_core::SC_INFO: level = spdlog::level::info; break;
      case sc_core::SC_WARNING: level = spdlog::level::warn; break;
      case sc_core::SC_ERROR: level = spdlog::level::err; break;
      default: level = spdlog::level::critical; break;
    }
    get("systemc").log(level, "SystemC: {}", sc_core::sc_report_compose_message(report));
  }
  // Throwing, stopping and aborting as SystemC would; the display was ours.
  sc_core::sc_report_handler::default_handler(report, actions & ~(sc_core::SC_DISPLAY | sc_core::SC_LOG));
}

}  // namespace

void take_systemc_reports() { sc_core::sc_report_handler::set_handler(&handler); }

}  // namespace gfx::log
