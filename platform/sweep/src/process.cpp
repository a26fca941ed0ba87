// SPDX-License-Identifier: Apache-2.0
#include "gfx/sweep/process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>

#include <fmt/format.h>

extern char** environ;

namespace gfx::sweep {

ProcessOutcome run_process(const std::vector<std::string>& argv, const std::string& stdout_path,
                           const std::string& stderr_path, double time_limit_s) {
  ProcessOutcome o;
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (stderr_path == stdout_path)
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
  else
    posix_spawn_file_actions_addopen(&actions, 2, stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);

  const auto t0 = std::chrono::steady_clock::now();
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    o.error = fmt::format("{}: {}", argv.empty() ? "" : argv[0], std::strerror(rc));
    return o;
  }
  o.started = true;

  // Without a limit, wait; with one, poll for the end, sleeping a little
  // longer each time (1 ms up to 20 ms).
  const auto deadline = t0 + std::chrono::duration<double>(time_limit_s);
  int status = 0;
  rusage ru{};
  auto nap = std::chrono::milliseconds(1);
  for (;;) {
    const pid_t r = wait4(pid, &status, time_limit_s > 0 ? WNOHANG : 0, &ru);
    if (r == pid) break;
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) {
      o.error = std::string("waitpid: ") + std::strerror(errno);
      return o;
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      kill(pid, SIGKILL);
      while (wait4(pid, &status, 0, &ru) < 0 && errno == EINTR) {
      }
      o.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(nap);
    nap = std::min(nap * 2, std::chrono::milliseconds(20));
  }
  o.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  o.cpu_s = ru.ru_utime.tv_sec + ru.ru_utime.tv_usec * 1e-6 + ru.ru_stime.tv_sec + ru.ru_stime.tv_usec * 1e-6;
  o.max_rss_kb = ru.ru_maxrss;
  if (WIFEXITED(status)) {
    o.exited = true;
    o.exit_status = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    o.signal = WTERMSIG(status);
  }
  return o;
}

ProcessOutcome run_captured(const std::vector<std::string>& argv, double time_limit_s) {
  char path[] = "/tmp/gfx_child_XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0) {
    ProcessOutcome o;
    o.error = std::string("cannot create a temporary file for its output: ") + std::strerror(errno);
    return o;
  }
  close(fd);
  ProcessOutcome o = run_process(argv, path, path, time_limit_s);
  if (std::FILE* f = std::fopen(path, "r")) {
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) o.output.append(buf, n);
    std::fclose(f);
  }
  std::remove(path);
  return o;
}

namespace {

std::string last_line(const std::string& text) {
  std::size_t end = text.find_last_not_of(" \t\r\n");
  if (end == std::string::npos) return "";
  std::size_t start = text.rfind('\n', end);
  start = start == std::string::npos ? 0 : start + 1;
  return text.substr(start, end - start + 1);
}

}  // namespace

std::string failure_reason(const ProcessOutcome& o, const std::string& stderr_text, double time_limit_s) {
  if (!o.started) return "cannot start: " + o.error;
  if (o.timed_out) return fmt::format("time limit of {} s passed (killed)", time_limit_s);
  if (!o.error.empty()) return o.error;
  if (!o.exited) {
    const char* name = strsignal(o.signal);
    return fmt::format("killed by signal {} ({})", o.signal, name ? name : "unknown");
  }
  if (o.exit_status == 0) return "";
  const std::string line = last_line(stderr_text);
  return fmt::format("exit status {}", o.exit_status) + (line.empty() ? "" : ": " + line);
}

std::string shell_command(const std::vector<std::string>& argv) {
  std::string cmd;
  for (const std::string& a : argv) {
    const bool plain = !a.empty() && a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                         "0123456789_-./=:+,@%") == std::string::npos;
    std::string word = "'";
    for (char c : a) word += c == '\'' ? std::string("'\\''") : std::string(1, c);
    word += "'";
    cmd += (cmd.empty() ? "" : " ") + (plain ? a : word);
  }
  return cmd;
}

}  // namespace gfx::sweep
