// SPDX-License-Identifier: Apache-2.0
// Firmware that users bring, run by vp (one process a run): the example
// firmware's RV32 build on the instruction-set simulator draws the frames
// of its host build, byte for byte, at lt, at and cycle on the standard
// scenes; the example built as a host .so draws what the linked-in one
// draws; a user's firmware built both ways by build-firmware draws the same
// frames, with every unit elaborated; the scene image reads the same in
// both layouts (or is NULL without a scene); the instruction count is the
// same on two runs; a firmware's exit code reaches stats.json; a truncated
// .so is bad input (exit 2), never a crash in dlopen.
#include <elf.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <tuple>

#include "firmware_helpers.h"

namespace gfx::test {
namespace {

using nlohmann::json;

class ExampleRv32 : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(ExampleRv32, DrawsTheHostBuildsFrames) {
  const auto& [scene, level] = GetParam();
  const FwRun host = run_fw(scene, level, "--set platform.cpu.isa=host", "ex_host_" + scene + level);
  const FwRun rv32 = run_fw(scene, level, "--set platform.cpu.isa=rv32", "ex_rv32_" + scene + level);
  ASSERT_EQ(host.result.status, 0) << host.result.err;
  ASSERT_EQ(rv32.result.status, 0) << rv32.result.err;
  expect_same_frames(host, rv32, scene + " at " + level);
  for (const char* k : {"frames", "vertices_in", "lines_in", "lines_drawn", "lines_rejected", "pixels_written"})
    EXPECT_EQ(host.stats.at(k), rv32.stats.at(k)) << k;
  const json& c = rv32.stats.at("cpu");
  EXPECT_EQ(c.at("isa"), "rv32");
  EXPECT_EQ(c.at("firmware"), "example");
  EXPECT_EQ(c.at("exit_code"), 0);
  EXPECT_GT(c.at("instructions").get<std::uint64_t>(), c.at("writes").get<std::uint64_t>());
  // The same register accesses; time: instructions x CPI plus the bus cycles.
  EXPECT_EQ(c.at("writes"), host.stats.at("cpu").at("writes"));
  EXPECT_EQ(host.stats.at("cpu").at("isa"), "host");
  EXPECT_EQ(host.stats.at("cpu").at("instructions"), 0) << "host code is not counted";
  EXPECT_EQ(host.stats.at("stopped"), "");
  const std::uint64_t bus = (c.at("reads").get<std::uint64_t>() + c.at("writes").get<std::uint64_t>()) * 2;
  EXPECT_EQ(c.at("cycles").get<std::uint64_t>(), c.at("instructions").get<std::uint64_t>() + bus);
  // The scene's elaboration plan applies to the example either way.
  EXPECT_EQ(rv32.stats.at("modules_elaborated"), host.stats.at("modules_elaborated"));
}

INSTANTIATE_TEST_SUITE_P(Scenes, ExampleRv32,
                         ::testing::Combine(::testing::Values("cube", "teapot", "bunny", "objects", "mixed_2d_3d"),
                                            ::testing::Values("lt", "at", "cycle")),
                         [](const auto& i) { return std::get<0>(i.param) + "_" + std::get<1>(i.param); });

// Line strips and 2D-only scenes go through other fields of the image.
TEST(ExampleRv32, StripsAndTwoDOnlyScenesToo) {
  for (const auto& [scene, extra] : {std::pair<std::string, std::string>{"teapot", "--set scene.primitive=line_strip"},
                                     {"objects", "--set scene.primitive=line_strip"},
                                     {"lines_2d", ""}}) {
    const FwRun host = run_fw(scene, "lt", extra, "strip_host_" + scene);
    const FwRun rv32 = run_fw(scene, "lt", extra + " --set platform.cpu.isa=rv32", "strip_rv32_" + scene);
    ASSERT_EQ(rv32.result.status, 0) << rv32.result.err;
    expect_same_frames(host, rv32, scene + " " + extra);
  }
}

TEST(ExampleRv32, InstructionCountIsTheSameOnTwoRuns) {
  for (const std::string level : {"lt", "at", "cycle"}) {
    const FwRun a = run_fw("bunny", level, "--set platform.cpu.isa=rv32", "count_a" + level);
    const FwRun b = run_fw("bunny", level, "--set platform.cpu.isa=rv32", "count_b" + level);
    ASSERT_EQ(a.result.status, 0) << a.result.err;
    ASSERT_EQ(b.result.status, 0) << b.result.err;
    EXPECT_GT(a.stats.at("cpu").at("instructions").get<std::uint64_t>(), 100000u);
    for (const char* k : {"instructions", "cycles", "bus_wait_ns", "reads", "writes"})
      EXPECT_EQ(a.stats.at("cpu").at(k), b.stats.at("cpu").at(k)) << level << " " << k;
    EXPECT_EQ(a.stats.at("sim_time_ps"), b.stats.at("sim_time_ps")) << level;
  }
}

// The processor's time: a slower CPU (CPI 4) takes longer on a scene its
// streaming bounds (every unit pipelined), and draws the same frames.
TEST(ExampleRv32, CpiAndClockSetTheProcessorsTime) {
  std::string fast_pipeline = "--set platform.cpu.isa=rv32";
  for (const char* u : {"world", "view", "clipper", "projection", "screen", "rasterizer"})
    fast_pipeline += fmt::format(" --set ip.{}.ii_cycles=1", u);
  const FwRun one = run_fw("bunny", "at", fast_pipeline + " --set platform.cpu.cpi=1", "cpi1");
  const FwRun four = run_fw("bunny", "at", fast_pipeline + " --set platform.cpu.cpi=4", "cpi4");
  ASSERT_EQ(one.result.status, 0) << one.result.err;
  ASSERT_EQ(four.result.status, 0) << four.result.err;
  // The same program; only its waits for the frame may loop another time.
  const double n1 = one.stats.at("cpu").at("instructions").get<double>(),
               n4 = four.stats.at("cpu").at("instructions").get<double>();
  EXPECT_NEAR(n1, n4, 1e-3 * n1);
  EXPECT_GT(four.stats.at("sim_time_ns").get<double>(), 2.0 * one.stats.at("sim_time_ns").get<double>());
  expect_same_frames(one, four, "cpi 1 and 4");
}

TEST(HostSharedObject, TheExampleAsASharedObjectDrawsTheLinkedInOnesFrames) {
  for (const char* level : {"lt", "at"}) {
    const FwRun linked = run_fw("objects", level, "", std::string("so_linked_") + level);
    const FwRun so = run_fw("objects", level, fmt::format("--firmware '{}'", EXAMPLE_HOST_SO), std::string("so_") + level);
    ASSERT_EQ(so.result.status, 0) << so.result.err;
    expect_same_frames(linked, so, level);
    EXPECT_EQ(so.stats.at("cpu").at("isa"), "host");
    EXPECT_EQ(so.stats.at("cpu").at("firmware"), EXAMPLE_HOST_SO);
    EXPECT_EQ(so.stats.at("cpu").at("writes"), linked.stats.at("cpu").at("writes"));
  }
}

// A user's firmware draws what the scene does not say (its own box and 2D
// lines): every unit is elaborated, and stats.json says why.
TEST(UserFirmware, BuiltBothWaysDrawsTheSameFramesWithEveryUnit) {
  for (const char* level : {"lt", "at", "cycle"}) {
    const FwRun elf =
        run_fw("lines_2d", level, fmt::format("--firmware '{}'", firmware_path("user_lines.elf")), std::string("ul_e") + level);
    const FwRun so =
        run_fw("lines_2d", level, fmt::format("--firmware '{}'", firmware_path("user_lines.so")), std::string("ul_s") + level);
    ASSERT_EQ(elf.result.status, 0) << elf.result.err;
    ASSERT_EQ(so.result.status, 0) << so.result.err;
    EXPECT_EQ(elf.stats.at("frames"), 3);
    expect_same_frames(elf, so, level);
    EXPECT_GT(elf.stats.at("lines_drawn").get<int>(), 12);
    for (const FwRun* r : {&elf, &so}) {
      EXPECT_EQ(r->stats.at("elaborate"), "all") << level;
      EXPECT_NE(r->stats.at("elaborate_why").get<std::string>().find("user"), std::string::npos);
      for (const char* unit : {"world", "view", "clipper", "projection", "screen"})
        EXPECT_NE(std::find(r->stats.at("modules_elaborated").begin(), r->stats.at("modules_elaborated").end(), unit),
                  r->stats.at("modules_elaborated").end())
            << unit << " at " << level;
    }
  }
}

// The config key names the firmware as --firmware does, and the run's
// config.yaml (which records --firmware as the key) repeats the run.
TEST(UserFirmware, TheConfigKeyAndTheRunsConfigYamlRunItToo) {
  const std::string elf = firmware_path("user_lines.elf");
  const FwRun option = run_fw("cube", "at", fmt::format("--firmware '{}'", elf), "key_option");
  const FwRun key = run_fw("cube", "at", fmt::format("--set 'platform.cpu.firmware={}'", elf), "key_set");
  ASSERT_EQ(option.result.status, 0) << option.result.err;
  ASSERT_EQ(key.result.status, 0) << key.result.err;
  expect_same_frames(option, key, "--set platform.cpu.firmware");
  const std::filesystem::path dir = scratch_dir("fw_key_again");
  FwRun again;
  again.dir = dir / "o";
  again.result = run_vp(fmt::format("run '{}' --out '{}'", (option.dir / "config.yaml").string(), again.dir.string()), dir);
  ASSERT_EQ(again.result.status, 0) << again.result.err;
  again.stats = nlohmann::json::parse(slurp(again.dir / "stats.json"));
  expect_same_frames(option, again, "config.yaml");
  EXPECT_EQ(again.stats.at("cpu").at("firmware"), elf);
  for (const char* k : {"instructions", "cycles", "writes"})
    EXPECT_EQ(again.stats.at("cpu").at(k), option.stats.at("cpu").at(k)) << k;
}

TEST(UserFirmware, TheSceneImageReadsTheSameInBothLayouts) {
  for (const auto& [scene, extra] : {std::pair<std::string, std::string>{"objects", ""},
                                     {"teapot", "--set scene.primitive=line_strip"},
                                     {"mixed_2d_3d", ""}}) {
    const FwRun elf = run_fw(scene, "lt", fmt::format("{} --firmware '{}'", extra, firmware_path("scene_probe.elf")),
                             "probe_e_" + scene);
    const FwRun so = run_fw(scene, "lt", fmt::format("{} --firmware '{}'", extra, firmware_path("scene_probe.so")),
                            "probe_s_" + scene);
    // The digest is main's return value: non-zero, so exit 1 with one line.
    EXPECT_EQ(elf.result.status, 1);
    EXPECT_EQ(count_lines(elf.result.err), 1) << elf.result.err;
    const json code = elf.stats.at("cpu").at("exit_code");
    EXPECT_NE(code, 99) << scene << ": no scene image";
    EXPECT_EQ(code, so.stats.at("cpu").at("exit_code")) << scene << ": the RV32 layout reads differently";
  }
  const FwRun none = run_fw("cube", "lt", fmt::format("--set scene.model=none --firmware '{}'", firmware_path("scene_probe.elf")),
                            "probe_none");
  EXPECT_EQ(none.stats.at("cpu").at("exit_code"), 99) << "no scene: gfx3d_scene() is NULL";
}

TEST(UserFirmware, ANonZeroExitCodeIsExitOneWithOneLine) {
  for (const char* fw : {"exit3.elf", "exit3.so"}) {
    const FwRun r = run_fw("cube", "at", fmt::format("--firmware '{}'", firmware_path(fw)), std::string("exit_") + fw);
    EXPECT_EQ(r.result.status, 1) << fw;
    EXPECT_EQ(count_lines(r.result.err), 1) << r.result.err;
    EXPECT_NE(r.result.err.find("returned 3 from main"), std::string::npos) << r.result.err;
    EXPECT_EQ(r.stats.at("cpu").at("exit_code"), 3) << fw;
    EXPECT_EQ(r.stats.at("stopped"), "") << "it ended, it was not cut";
  }
}

#if defined(__x86_64__)
// dlopen maps a .so's loadable segments from the file; cut short, touching
// a page past its end was a SIGBUS. Every length that cuts the headers or a
// loadable segment is bad input, one line naming the file; one that cuts
// only what follows (the section headers) loads and runs.
TEST(HostSharedObject, ATruncatedOneIsBadInputAtEveryLength) {
  std::ifstream in(firmware_path("user_lines.so"), std::ios::binary);
  const std::string so((std::istreambuf_iterator<char>(in)), {});
  ASSERT_GT(so.size(), sizeof(Elf64_Ehdr));
  Elf64_Ehdr eh;
  std::memcpy(&eh, so.data(), sizeof eh);
  std::size_t loads_end = eh.e_phoff + std::size_t{eh.e_phnum} * eh.e_phentsize;
  for (int i = 0; i < eh.e_phnum; ++i) {
    Elf64_Phdr ph;
    std::memcpy(&ph, so.data() + eh.e_phoff + static_cast<std::size_t>(i) * eh.e_phentsize, sizeof ph);
    if (ph.p_type == PT_LOAD) loads_end = std::max<std::size_t>(loads_end, ph.p_offset + ph.p_filesz);
  }
  ASSERT_LT(loads_end, so.size()) << "the section headers follow the segments";
  const std::filesystem::path dir = scratch_dir("so_truncated");
  int cut = 0;
  for (std::size_t len : {std::size_t{10}, std::size_t{100}, std::size_t{2000}, std::size_t{5000}, loads_end / 2,
                          loads_end - 1, loads_end, so.size() - 1}) {
    const std::string file = (dir / fmt::format("cut_{}.so", len)).string();
    std::ofstream(file, std::ios::binary).write(so.data(), static_cast<std::streamsize>(len));
    const FwRun r = run_fw("cube", "lt", fmt::format("--firmware '{}'", file), fmt::format("so_cut_{}", len));
    if (len < loads_end) {
      ++cut;
      EXPECT_EQ(r.result.status, 2) << len << " bytes: " << r.result.err;
      EXPECT_EQ(count_lines(r.result.err), 1) << r.result.err;
      EXPECT_EQ(r.result.err.rfind(file + ": truncated", 0), 0u) << r.result.err;
    } else {
      EXPECT_EQ(r.result.status, 0) << len << " bytes (the segments whole): " << r.result.err;
    }
  }
  EXPECT_GE(cut, 5);
}
#endif

}  // namespace
}  // namespace gfx::test
