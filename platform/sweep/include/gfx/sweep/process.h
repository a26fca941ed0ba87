// Running a child process with a time limit (posix_spawnp), its stdout and
// stderr into files and stdin from /dev/null. Nothing it does can take the
// caller down: a crash, a non-zero exit or a time-out is only an outcome.
#pragma once

#include <string>
#include <vector>

namespace gfx::sweep {

struct ProcessOutcome {
  bool started = false;     // false: could not spawn (see error)
  bool exited = false;      // ended by exit(); exit_status is valid
  int exit_status = -1;
  int signal = 0;           // the signal that ended it (if not exited)
  bool timed_out = false;   // killed (SIGKILL) when the time limit passed
  double wall_s = 0.0;      // from spawn to reap
  std::string error;        // why it could not start

  bool ok() const { return started && exited && exit_status == 0 && !timed_out; }
};

// argv[0] is looked up in PATH if it has no '/'. time_limit_s <= 0: none.
ProcessOutcome run_process(const std::vector<std::string>& argv, const std::string& stdout_path,
                           const std::string& stderr_path, double time_limit_s);

// "exit status 2: <last line of stderr>", "killed by signal 11 (Segmentation
// fault)", "time limit of 5 s passed (killed)", "cannot start: ..."; "" if ok.
std::string failure_reason(const ProcessOutcome& o, const std::string& stderr_text, double time_limit_s);

// `argv` as one POSIX shell command line (each word quoted where needed).
std::string shell_command(const std::vector<std::string>& argv);

}  // namespace gfx::sweep
