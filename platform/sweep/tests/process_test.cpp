// SPDX-License-Identifier: Apache-2.0
// Child processes: exit status, a crash, the time limit, a program that
// does not exist; each becomes an outcome with a reason, never an exception.
#include <cstdio>
#include <fstream>
#include <string>

#include <unistd.h>
#include <iterator>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gfx/sweep/process.h"

namespace gfx::sweep {
namespace {

using ::testing::HasSubstr;

struct Child {
  ProcessOutcome outcome;
  std::string out, err;
};

Child sh(const std::string& script, double limit = 10.0) {
  // CTest runs each test case as its own process, two at a time, and other
  // checkouts may run this suite meanwhile: the files are named by the test
  // case and the process, or one case truncates another's stderr.
  const std::string dir = ::testing::TempDir();
  const std::string base = dir + "/process_test_" + ::testing::UnitTest::GetInstance()->current_test_info()->name() +
                           "_" + std::to_string(::getpid());
  const std::string out = base + ".out", err = base + ".err";
  Child r;
  r.outcome = run_process({"/bin/sh", "-c", script}, out, err, limit);
  std::ifstream o(out), e(err);
  r.out.assign(std::istreambuf_iterator<char>(o), {});
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  std::remove(out.c_str());
  std::remove(err.c_str());
  return r;
}

TEST(Process, ExitStatusAndOutput) {
  const Child ok = sh("echo hello; echo warn >&2");
  EXPECT_TRUE(ok.outcome.ok());
  EXPECT_EQ(ok.out, "hello\n");
  EXPECT_EQ(ok.err, "warn\n");
  EXPECT_EQ(failure_reason(ok.outcome, ok.err, 10), "");

  const Child bad = sh("echo first >&2; echo 'cfg.yaml:3: scene.model: cannot open' >&2; exit 2");
  EXPECT_FALSE(bad.outcome.ok());
  EXPECT_TRUE(bad.outcome.exited);
  EXPECT_EQ(bad.outcome.exit_status, 2);
  EXPECT_EQ(failure_reason(bad.outcome, bad.err, 10), "exit status 2: cfg.yaml:3: scene.model: cannot open");
}

TEST(Process, CrashIsKilledBySignal) {
  const Child r = sh("kill -SEGV $$");
  EXPECT_FALSE(r.outcome.ok());
  EXPECT_FALSE(r.outcome.exited);
  EXPECT_EQ(r.outcome.signal, 11);
  EXPECT_THAT(failure_reason(r.outcome, r.err, 10), HasSubstr("killed by signal 11"));
}

TEST(Process, TimeLimitKills) {
  const Child r = sh("exec sleep 30", 0.2);
  EXPECT_TRUE(r.outcome.timed_out);
  EXPECT_FALSE(r.outcome.ok());
  EXPECT_EQ(failure_reason(r.outcome, r.err, 0.2), "time limit of 0.2 s passed (killed)");
}

TEST(Process, MissingProgram) {
  const ProcessOutcome o = run_process({"/no/such/program"}, "/dev/null", "/dev/null", 1.0);
  EXPECT_FALSE(o.started);
  EXPECT_THAT(failure_reason(o, "", 1.0), HasSubstr("cannot start: /no/such/program"));
}

TEST(Process, CapturedOutputKeepsStdoutAndStderrInOrder) {
  const ProcessOutcome o = run_captured({"/bin/sh", "-c", "echo one; echo two >&2; echo three; exit 3"});
  EXPECT_TRUE(o.started);
  EXPECT_TRUE(o.exited);
  EXPECT_EQ(o.exit_status, 3);
  EXPECT_EQ(o.output, "one\ntwo\nthree\n");
  EXPECT_FALSE(o.ok());
}

TEST(Process, CapturedRunMeasuresWhatItCost) {
  // No time limit: the runner waits, so the wall time is at least the child's sleep.
  const ProcessOutcome o = run_captured({"/bin/sh", "-c", "sleep 0.2"});
  EXPECT_TRUE(o.ok());
  EXPECT_GE(o.wall_s, 0.2);
  EXPECT_GT(o.max_rss_kb, 0);
  EXPECT_GE(o.cpu_s, 0.0);
  EXPECT_EQ(o.output, "");
}

TEST(Process, CapturedCrashAndTimeLimit) {
  const ProcessOutcome crash = run_captured({"/bin/sh", "-c", "echo before; kill -SEGV $$"});
  EXPECT_FALSE(crash.exited);
  EXPECT_EQ(crash.exit_status, -1);
  EXPECT_EQ(crash.signal, 11);
  EXPECT_EQ(crash.output, "before\n");

  const ProcessOutcome slow = run_captured({"/bin/sh", "-c", "exec sleep 30"}, 0.2);
  EXPECT_TRUE(slow.timed_out);
  EXPECT_FALSE(slow.ok());

  const ProcessOutcome missing = run_captured({"/no/such/program"});
  EXPECT_FALSE(missing.started);
  EXPECT_THAT(missing.error, HasSubstr("/no/such/program"));
}

TEST(Process, ShellCommandQuotesWhereNeeded) {
  EXPECT_EQ(shell_command({"/usr/bin/vp", "sweep", "a b.yaml", "--point", "p001", "it's"}),
            "/usr/bin/vp sweep 'a b.yaml' --point p001 'it'\\''s'");
  const Child r = sh(shell_command({"printf", "%s|", "a b", "it's", "$HOME"}));
  EXPECT_EQ(r.out, "a b|it's|$HOME|");
}

}  // namespace
}  // namespace gfx::sweep
