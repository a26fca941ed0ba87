// SPDX-License-Identifier: Apache-2.0
// GDB on the RV32 firmware: vp run --gdb 0 waits for gdb-multiarch on a
// free port (it says which); a scripted `gdb-multiarch -batch` session
// breaks in the driver (gfx3d_frame_start), continues to it, reads a
// variable (the device's base address) and a register, steps, deletes the
// breakpoint and continues to the end; vp then finishes the run, whose
// frames equal a run without GDB. Timeouts here are hang guards only.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <regex>
#include <thread>

#include "firmware_helpers.h"

extern char** environ;

namespace gfx::test {
namespace {

pid_t spawn(std::vector<std::string> args, const std::filesystem::path& out, const std::filesystem::path& err) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

// The exit status, or -1 if it had to be killed after `limit`.
int wait_for(pid_t pid, std::chrono::seconds limit) {
  const auto give_up = std::chrono::steady_clock::now() + limit;
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > give_up) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Gdb, BreakInTheDriverContinueReadAVariableThenRunToTheEnd) {
  ASSERT_FALSE(std::string(GDB_MULTIARCH).empty()) << "gdb-multiarch is not installed (scripts/install-deps)";
  const std::filesystem::path dir = scratch_dir("gdb");
  const std::string config = repo_path("configs/scenes/cube.yaml");
  const pid_t vp = spawn({VP_BINARY, "run", config, "--set", "platform.fidelity=lt", "--set", "platform.cpu.isa=rv32",
                          "--gdb", "0", "--out", (dir / "o").string()},
                         dir / "vp_out.txt", dir / "vp_err.txt");
  ASSERT_GT(vp, 0);
  // vp says where it listens before it waits.
  std::smatch m;
  std::string said;
  const std::regex listening("waiting for GDB on 127\\.0\\.0\\.1:([0-9]+)");
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!std::regex_search(said = slurp(dir / "vp_err.txt"), m, listening) && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(std::regex_search(said, m, listening)) << "vp said: " << said;
  const std::string port = m[1];

  const pid_t gdb = spawn({GDB_MULTIARCH, "-batch", "-nx", "-ex", "set pagination off", "-ex",
                           "target remote 127.0.0.1:" + port, "-ex", "break gfx3d_frame_start", "-ex", "continue",
                           "-ex", "print/x dev->base", "-ex", "print/x $pc", "-ex", "stepi",
                           "-ex", "print/x $sp", "-ex", "delete", "-ex", "continue", EXAMPLE_RV32_ELF},
                          dir / "gdb_out.txt", dir / "gdb_err.txt");
  ASSERT_GT(gdb, 0);
  EXPECT_EQ(wait_for(gdb, std::chrono::seconds(120)), 0) << slurp(dir / "gdb_err.txt");
  EXPECT_EQ(wait_for(vp, std::chrono::seconds(120)), 0) << slurp(dir / "vp_err.txt");
  const std::string out = slurp(dir / "gdb_out.txt") + slurp(dir / "gdb_err.txt");
  // The example's RV32 build is link-time optimised: the driver's function
  // may be inlined in several places (breakpoint 1.1, 1.2, ...).
  std::smatch bp;
  ASSERT_TRUE(std::regex_search(out, bp, std::regex("Breakpoint 1 at (0x[0-9a-f]+)"))) << out;
  EXPECT_TRUE(std::regex_search(out, std::regex("Breakpoint 1(\\.[0-9]+)?, gfx3d_frame_start \\(dev=(dev@entry=)?0x[0-9a-f]+\\)")))
      << out;
  EXPECT_NE(out.find("$1 = 0x80000000"), std::string::npos) << "dev->base: " << out;
  EXPECT_NE(out.find("$2 = " + bp[1].str()), std::string::npos) << "pc at the breakpoint: " << out;
  EXPECT_TRUE(std::regex_search(out, std::regex("\\n0x[0-9a-f]+ in [A-Za-z_0-9]+ \\("))) << "stepi moved on: " << out;
  EXPECT_TRUE(std::regex_search(out, std::regex("\\$3 = 0xf[0-9a-f]{3}\\n"))) << "sp near the top of the 64 KiB: " << out;
  EXPECT_NE(out.find("exited normally"), std::string::npos) << out;

  // The run went on to its end: the frames of a run without GDB.
  const FwRun plain = run_fw("cube", "lt", "--set platform.cpu.isa=rv32", "gdb_plain");
  FwRun debugged;
  debugged.dir = dir / "o";
  debugged.stats = nlohmann::json::parse(slurp(dir / "o" / "stats.json"));
  expect_same_frames(plain, debugged, "with GDB");
}

TEST(Gdb, IsRefusedForHostFirmware) {
  const FwRun r = run_fw("cube", "lt", "--gdb 0", "gdb_host");
  EXPECT_EQ(r.result.status, 2);
  EXPECT_EQ(count_lines(r.result.err), 1) << r.result.err;
  EXPECT_NE(r.result.err.find("--gdb needs an RV32 firmware"), std::string::npos) << r.result.err;
}

}  // namespace
}  // namespace gfx::test
