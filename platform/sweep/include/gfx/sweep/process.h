// SPDX-License-Identifier: Apache-2.0
// The one child-process runner: a program (posix_spawnp) with stdin from
// /dev/null, its stdout and stderr into files or captured together, an
// optional time limit, and what it cost (wall and CPU time, peak memory).
// Nothing it does can take the caller down: a crash, a non-zero exit or a
// time-out is only an outcome. `vp sweep`'s points, `vp bench`'s timed runs,
// `vp tradeoff` and `vp reproduce-thesis` all start their children here.
#pragma once

#include <string>
#include <vector>

namespace gfx::sweep {

struct ProcessOutcome {
  bool started = false;     // false: could not spawn (see error)
  bool exited = false;      // ended by exit(); exit_status is valid
  int exit_status = -1;     // -1 unless it exited
  int signal = 0;           // the signal that ended it (if not exited)
  bool timed_out = false;   // killed (SIGKILL) when the time limit passed
  double wall_s = 0.0;      // from spawn to reap
  double cpu_s = 0.0;       // its user + system time
  long max_rss_kb = 0;      // its peak resident set
  std::string output;       // run_captured: stdout and stderr together
  std::string error;        // why it could not start

  bool ok() const { return started && exited && exit_status == 0 && !timed_out; }
};

// argv[0] is looked up in PATH if it has no '/'. time_limit_s <= 0: none
// (then the caller blocks until the child ends, so wall_s is not rounded up
// to a polling step). stdout_path == stderr_path: both into one file.
ProcessOutcome run_process(const std::vector<std::string>& argv, const std::string& stdout_path,
                           const std::string& stderr_path, double time_limit_s);

// The same with stdout and stderr together in `output` (through a temporary
// file, so a child writing much never blocks on a pipe).
ProcessOutcome run_captured(const std::vector<std::string>& argv, double time_limit_s = 0);

// "exit status 2: <last line of stderr>", "killed by signal 11 (Segmentation
// fault)", "time limit of 5 s passed (killed)", "cannot start: ..."; "" if ok.
std::string failure_reason(const ProcessOutcome& o, const std::string& stderr_text, double time_limit_s);

// `argv` as one POSIX shell command line (each word quoted where needed).
std::string shell_command(const std::vector<std::string>& argv);

}  // namespace gfx::sweep
