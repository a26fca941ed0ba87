// SPDX-License-Identifier: Apache-2.0
// The one logger: levels per module from --log specs, errors that name what
// is wrong, one sink a test can capture, SystemC's reports routed through it.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include <systemc>

#include "gfx/log/log.h"

namespace gfx::log {
namespace {

struct LogTest : ::testing::Test {
  void SetUp() override { reset(); }
  void TearDown() override { reset(); }
};

TEST_F(LogTest, DefaultIsWarnForEveryModule) {
  Capture c;
  for (const std::string& m : modules()) {
    get(m).debug("{} debug", m);
    get(m).info("{} info", m);
    get(m).warn("{} warn", m);
  }
  ASSERT_EQ(c.lines().size(), modules().size());
  for (std::size_t k = 0; k < modules().size(); ++k) EXPECT_EQ(c.lines()[k], modules()[k] + " warn");
}

TEST_F(LogTest, ModuleLevelAndAllLevelCombineLaterWins) {
  Capture c;
  apply("regs=debug");
  get("regs").debug("r");
  get("cycle").debug("c");  // still warn
  apply("off");
  get("regs").error("hidden");
  apply("cycle=trace");
  get("cycle").trace("t");
  get("cpu").error("hidden too");
  EXPECT_EQ(c.lines(), (std::vector<std::string>{"r", "t"}));
}

TEST_F(LogTest, LoggersMadeAfterApplyTakeTheLevel) {
  // get() makes a logger on first use; apply() before it must still count.
  apply("systemc=error");
  Capture c;
  get("systemc").warn("no");
  get("systemc").error("yes");
  EXPECT_EQ(c.lines(), std::vector<std::string>{"yes"});
}

TEST_F(LogTest, BadSpecsNameWhatIsWrong) {
  auto message = [](const std::string& spec) {
    try {
      apply(spec);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("loud"), "--log loud: 'loud' is no level (trace, debug, info, warn, error, off)");
  EXPECT_EQ(message("regs=loud"), "--log regs=loud: 'loud' is no level (trace, debug, info, warn, error, off)");
  EXPECT_EQ(message("gpu=debug"), "--log gpu=debug: 'gpu' is no module (regs, cpu, cycle, systemc)");
  EXPECT_EQ(message("=debug"), "--log =debug: '' is no module (regs, cpu, cycle, systemc)");
  EXPECT_THROW(get("gpu"), std::invalid_argument);
}

TEST_F(LogTest, SystemcReportsGoThroughModuleSystemc) {
  take_systemc_reports();
  Capture c;
  SC_REPORT_INFO("gfx/test", "an info");
  SC_REPORT_WARNING("gfx/test", "a warning");
  ASSERT_EQ(c.lines().size(), 1u) << "info is below the default level";
  EXPECT_NE(c.lines()[0].find("a warning"), std::string::npos) << c.lines()[0];
  EXPECT_EQ(c.lines()[0].rfind("SystemC: Warning: gfx/test", 0), 0u) << c.lines()[0];
  c.clear();
  apply("systemc=info");
  SC_REPORT_INFO("gfx/test", "an info");
  ASSERT_EQ(c.lines().size(), 1u);
  EXPECT_NE(c.lines()[0].find("an info"), std::string::npos);
  c.clear();
  EXPECT_THROW(SC_REPORT_ERROR("gfx/test", "an error"), sc_core::sc_report) << "errors still throw";
  ASSERT_EQ(c.lines().size(), 0u) << "SC_ERROR's default actions do not display";
}

}  // namespace
}  // namespace gfx::log
