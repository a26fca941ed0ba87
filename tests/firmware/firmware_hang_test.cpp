// SPDX-License-Identifier: Apache-2.0
// Hangs end with a line, at every level and on both processors: a firmware
// that forgets FRAME_END and sleeps on the interrupt is a deadlock found at
// once (even with the timed display, whose scan-out never stops), one that
// polls runs into platform.max_sim_time_ms; SIGINT writes what the run has
// and exits 130. RV32 faults (a store outside every region, an illegal
// instruction) stop the run with the PC, the function and the address.
// Every such run writes stats.json ("stopped") and exits 1 with one line.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "firmware_helpers.h"

extern char** environ;

namespace gfx::test {
namespace {

using nlohmann::json;

class Hang : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(Hang, WaitingForAnInterruptThatCannotComeIsADeadlockFoundAtOnce) {
  const auto& [level, ext] = GetParam();
  for (const char* display : {"frame", "timed"}) {
    const FwRun r = run_fw("cube", level,
                           fmt::format("--set display.mode={} --firmware '{}'", display, firmware_path("hang_irq." + ext)),
                           "dl_" + level + ext + display);
    EXPECT_EQ(r.result.status, 1) << r.result.err;
    EXPECT_EQ(count_lines(r.result.err), 1) << r.result.err;
    EXPECT_NE(r.result.err.find("deadlock"), std::string::npos) << r.result.err;
    EXPECT_NE(r.result.err.find("FRAME_END was not written"), std::string::npos) << r.result.err;
    EXPECT_NE(r.result.err.find("last register access: read IRQ_STATUS"), std::string::npos) << r.result.err;
    if (ext == "elf") {
      EXPECT_NE(r.result.err.find(" in gfx_hal_wait_for_interrupt, called from gfx3d_wait_frame_done"), std::string::npos)
          << r.result.err;
    }
    ASSERT_TRUE(r.stats.is_object()) << "no stats.json";
    EXPECT_EQ(r.stats.at("stopped"), "deadlock");
    EXPECT_EQ(r.stats.at("frames"), 0);
    EXPECT_LT(r.stats.at("sim_time_ns").get<double>(), 1e6) << "found at once, not at a limit";
    EXPECT_NE(r.stats.at("stop_message").get<std::string>().find("deadlock"), std::string::npos);
  }
}

TEST_P(Hang, PollingForAFrameThatCannotComeEndsAtTheTimeLimit) {
  const auto& [level, ext] = GetParam();
  const FwRun r = run_fw("cube", level,
                         fmt::format("--set platform.max_sim_time_ms=0.5 --firmware '{}'", firmware_path("hang_poll." + ext)),
                         "tl_" + level + ext);
  EXPECT_EQ(r.result.status, 1) << r.result.err;
  EXPECT_EQ(count_lines(r.result.err), 1) << r.result.err;
  EXPECT_NE(r.result.err.find("simulated time limit"), std::string::npos) << r.result.err;
  EXPECT_NE(r.result.err.find("platform.max_sim_time_ms = 0.5"), std::string::npos) << r.result.err;
  EXPECT_NE(r.result.err.find("IRQ_STATUS"), std::string::npos) << r.result.err;
  if (ext == "elf") {
    EXPECT_NE(r.result.err.find(" in Xil_In32, called from gfx3d_wait_frame_done"), std::string::npos) << r.result.err;
  }
  ASSERT_TRUE(r.stats.is_object()) << "no stats.json";
  EXPECT_EQ(r.stats.at("stopped"), "sim_time_limit");
  EXPECT_DOUBLE_EQ(r.stats.at("sim_time_ns").get<double>(), 0.5e6);
  EXPECT_GT(r.stats.at("cpu").at("reads").get<std::uint64_t>(), 1000u) << "it polled";
}

INSTANTIATE_TEST_SUITE_P(LevelsAndProcessors, Hang,
                         ::testing::Combine(::testing::Values("lt", "at", "cycle"), ::testing::Values("elf", "so")),
                         [](const auto& i) { return std::get<0>(i.param) + "_" + std::get<1>(i.param); });

// A frame that was drawn before the hang is written.
TEST(Hang, FramesFinishedBeforeTheCutAreWritten) {
  const FwRun r = run_fw("cube", "lt",
                         fmt::format("--set platform.max_sim_time_ms=5 --firmware '{}'", firmware_path("user_lines.elf")),
                         "tl_frames");
  // user_lines draws 3 frames in about 0.7 ms; the limit is not reached.
  ASSERT_EQ(r.result.status, 0) << r.result.err;
  const FwRun cut = run_fw("cube", "lt",
                           fmt::format("--set platform.max_sim_time_ms={} --firmware '{}'",
                                       r.stats.at("sim_time_ns").get<double>() * 0.8e-6, firmware_path("user_lines.elf")),
                           "tl_frames_cut");
  EXPECT_EQ(cut.result.status, 1) << cut.result.err;
  EXPECT_EQ(cut.stats.at("stopped"), "sim_time_limit");
  EXPECT_EQ(cut.stats.at("frames"), 2);
  EXPECT_TRUE(std::filesystem::exists(cut.dir / output::frame_file_name(1)));
  EXPECT_FALSE(std::filesystem::exists(cut.dir / output::frame_file_name(2)));
}

TEST(Rv32Faults, AStoreOutsideEveryRegionIsABusErrorWithPcFunctionAndAddress) {
  for (const char* level : {"lt", "at", "cycle"}) {
    const FwRun r = run_fw("cube", level, fmt::format("--firmware '{}'", firmware_path("bus_error.elf")),
                           std::string("buserr_") + level);
    EXPECT_EQ(r.result.status, 1);
    EXPECT_EQ(count_lines(r.result.err), 1) << r.result.err;
    EXPECT_NE(r.result.err.find("bus error at pc 0x"), std::string::npos) << r.result.err;
    EXPECT_NE(r.result.err.find(" in main: a 4-byte write of 0x40000000, outside every mapped region"), std::string::npos)
        << r.result.err;
    EXPECT_EQ(r.stats.at("stopped"), "bus_error");
    EXPECT_GT(r.stats.at("cpu").at("writes").get<int>(), 0) << "the register accesses before it happened";
  }
}

TEST(Rv32Faults, AnIllegalInstructionStopsTheRunWithItsPc) {
  const FwRun r = run_fw("cube", "lt", fmt::format("--firmware '{}'", firmware_path("illegal.elf")), "illegal");
  EXPECT_EQ(r.result.status, 1);
  EXPECT_EQ(count_lines(r.result.err), 1) << r.result.err;
  EXPECT_NE(r.result.err.find("illegal instruction 0xffffffff at pc 0x"), std::string::npos) << r.result.err;
  EXPECT_NE(r.result.err.find(" in main"), std::string::npos) << r.result.err;
  EXPECT_EQ(r.stats.at("stopped"), "illegal_instruction");
}

// SIGINT: the run stops where it is, writes what it has, exits 130.
TEST(Sigint, WritesWhatItHasAndExits130) {
  for (const char* fw : {"hang_poll.elf", "hang_poll.so"}) {
    const std::filesystem::path dir = scratch_dir(std::string("sigint_") + fw);
    const std::filesystem::path out = dir / "o";
    const std::string vp = VP_BINARY, config = repo_path("configs/scenes/cube.yaml"), firmware = firmware_path(fw);
    std::vector<std::string> args = {vp, "run", config, "--set", "platform.fidelity=lt", "--set",
                                     "platform.max_sim_time_ms=0", "--firmware", firmware, "--out", out.string()};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, (dir / "err.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_t pid = 0;
    ASSERT_EQ(posix_spawn(&pid, vp.c_str(), &fa, nullptr, argv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&fa);
    // vp catches SIGINT before it makes the output folder: wait for that
    // (the limit is a hang guard, not a timing assumption).
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!std::filesystem::exists(out) && std::chrono::steady_clock::now() < give_up)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    kill(pid, SIGINT);
    int status = 0, rc = 0;
    while ((rc = waitpid(pid, &status, WNOHANG)) == 0 && std::chrono::steady_clock::now() < give_up)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (rc == 0) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      FAIL() << fw << ": vp did not end after SIGINT";
    }
    ASSERT_TRUE(WIFEXITED(status)) << fw << ": died of signal " << WTERMSIG(status);
    EXPECT_EQ(WEXITSTATUS(status), 130) << fw;
    const std::string err = slurp(dir / "err.txt");
    EXPECT_EQ(count_lines(err), 1) << err;
    EXPECT_NE(err.find("interrupted (SIGINT)"), std::string::npos) << err;
    const json s = json::parse(slurp(out / "stats.json"));
    EXPECT_EQ(s.at("stopped"), "interrupted");
  }
}

}  // namespace
}  // namespace gfx::test
