// SPDX-License-Identifier: Apache-2.0
// Firmware misuse (gfx3d_regs.h "Misuse"; docs/firmware_misuse.md):
// each test runs one small C firmware program (misuse_firmware.c) on the CPU
// model, through the HAL, against the real register bank in front of a fake
// accelerator, and checks that the misuse has its defined behaviour: its
// ERROR bit (exactly), IRQ_STATUS.ERROR and the interrupt line (the firmware
// sleeps on it, so a missing interrupt hangs the firmware and fails the
// test), exactly one log line naming the register, its address and the
// reason, nothing wrong reaching the accelerator, and the correct accesses
// after it working (the firmware returns GFX3D_OK, later frames are drawn).
// One elaboration for the executable (sc_gtest_main.cpp).
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <systemc>

#include "gfx/log/log.h"
#include "gfx/cpu/cpu.h"
#include "gfx/register_bank/register_bank.h"
#include "gfx3d.h"
#include "misuse_firmware.h"

namespace gfx::cpu::test {
namespace {

namespace rb = gfx::register_bank;
using sc_core::sc_time;
using sc_core::SC_NS;
using sc_core::SC_US;

constexpr std::uint64_t kBase = XPAR_GFX3D_0_BASEADDR;
constexpr std::uint32_t kZbtWords = 4096;

std::uint32_t bits(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

// The accelerator behind the bank: records what reaches it, reports each
// frame done `frame_time` after FRAME_END, has a small ZBT.
struct FakeAccelerator : sc_core::sc_module, rb::AcceleratorPort {
  struct Row {
    rb::MatrixSel matrix;
    unsigned row;
    std::array<float, 4> values;
    std::size_t vertices_before;  // vertices that had reached the accelerator
  };
  rb::RegisterBank* bank = nullptr;
  std::vector<rb::HostVertex> vertices;
  std::vector<Row> rows;
  std::vector<rb::FrameConfig> frames;
  std::vector<rb::FrameConfig> modes;  // set_frame_mode calls
  std::vector<std::size_t> restarts;   // vertices before each strip restart
  bool in_flight = false;              // vertices pushed since the last drain
  bool drain_started = false;
  unsigned frames_ended = 0;
  std::vector<std::uint64_t> zbt = std::vector<std::uint64_t>(kZbtWords, 0);
  unsigned zbt_writes = 0;
  sc_time frame_time{2, SC_US};
  sc_core::sc_event done;

  SC_HAS_PROCESS(FakeAccelerator);
  explicit FakeAccelerator(const sc_core::sc_module_name& n) : sc_module(n) {
    SC_METHOD(report);
    sensitive << done;
    dont_initialize();
  }
  void report() { bank->notify_frame_done(); }
  void clear() {
    vertices.clear();
    rows.clear();
    frames.clear();
    modes.clear();
    restarts.clear();
    in_flight = false;
    drain_started = false;
    frames_ended = 0;
    std::fill(zbt.begin(), zbt.end(), 0);
    zbt_writes = 0;
  }

  void soft_reset() override { done.cancel(); }
  void load_matrix_row(rb::MatrixSel m, unsigned row, const std::array<float, 4>& v) override {
    rows.push_back({m, row, v, vertices.size()});
  }
  void frame_start(const rb::FrameConfig& c) override { frames.push_back(c); }
  void push_vertex(const rb::HostVertex& v, sc_time&) override {
    vertices.push_back(v);
    in_flight = true;
    drain_started = false;
  }
  // The first STATUS read starts the drain, the next finds it done.
  void check_idle(sc_time&) override {
    if (drain_started) in_flight = false;
    drain_started = true;
  }
  void set_frame_mode(const rb::FrameConfig& c) override { modes.push_back(c); }
  void strip_restart(sc_time&) override { restarts.push_back(vertices.size()); }
  void frame_end(sc_time& delay) override {
    ++frames_ended;
    done.notify(delay + frame_time);
  }
  rb::Status status() const override {
    rb::Status s;
    s.idle = !in_flight;
    return s;
  }
  rb::Counters counters() const override { return {}; }
  std::uint32_t zbt_words() const override { return kZbtWords; }
  std::uint64_t zbt_read(std::uint32_t addr, sc_time&) override { return zbt.at(addr); }
  void zbt_write(std::uint32_t addr, std::uint64_t data, unsigned lanes, sc_time&) override {
    EXPECT_EQ(lanes, GFX3D_ZBT_LANES_MASK);
    ++zbt_writes;
    zbt.at(addr) = data;
  }
};

// Counts the rising edges of the interrupt line.
struct IrqWatch : sc_core::sc_module {
  sc_core::sc_in<bool> line{"line"};
  unsigned rises = 0;
  SC_HAS_PROCESS(IrqWatch);
  explicit IrqWatch(const sc_core::sc_module_name& n) : sc_module(n) {
    SC_METHOD(edge);
    sensitive << line.pos();
    dont_initialize();
  }
  void edge() { ++rises; }
};

struct Bench {
  FakeAccelerator accel{"accel"};
  rb::RegisterBank bank{"bank", accel};  // at XPAR_GFX3D_0_BASEADDR
  sc_core::sc_signal<bool> irq{"irq"};
  Cpu cpu{"cpu"};  // loosely timed, default quantum
  IrqWatch watch{"watch"};
  std::vector<std::string> log;
  gfx::log::Capture capture{[this](const std::string& line) { log.push_back(line); }};  // module regs and the rest
  std::vector<rb::AccessRecord> accesses;
  misuse_report report{};

  Bench() {
    accel.bank = &bank;
    cpu.bus.bind(bank.bus);
    bank.irq(irq);
    cpu.irq(irq);
    watch.line(irq);
    bank.set_access_observer([this](const rb::AccessRecord& r) { accesses.push_back(r); });
  }
  // Runs one firmware program to its end (a hang fails the test).
  int run(std::function<int(misuse_report*)> firmware) {
    log.clear();
    accesses.clear();
    accel.clear();
    report = misuse_report{};
    watch.rises = 0;
    cpu.load_firmware([this, firmware] { return firmware(&report); });
    for (int step = 0; step < 200 && !cpu.exit_code(); ++step) sc_core::sc_start(sc_time(1, SC_US));
    EXPECT_TRUE(cpu.exit_code().has_value()) << "firmware did not finish (asleep on an interrupt that never came?)";
    // Let a frame-done still in flight land here, not in the next test.
    sc_core::sc_start(sc_time(3, SC_US));
    return cpu.exit_code().value_or(-100);
  }
};

Bench& bench() {
  static Bench* b = [] {
    auto* made = new Bench;
    sc_core::sc_start(sc_core::SC_ZERO_TIME);
    return made;
  }();
  return *b;
}

std::string hex(std::uint64_t v) {
  char text[24];
  std::snprintf(text, sizeof text, "0x%08llx", static_cast<unsigned long long>(v));
  return text;
}

// Exactly one log line, and it names the register, its address and the
// reason; a misuse by a bus access carries the time of that access (the
// CPU's, which runs ahead of SystemC time when loosely timed).
void expect_one_line(const Bench& b, const std::string& reg, std::uint32_t offset, const std::string& reason,
                     bool by_access = true) {
  ASSERT_EQ(b.log.size(), 1u) << (b.log.empty() ? std::string("(none)") : b.log[0]);
  const std::string& line = b.log[0];
  EXPECT_NE(line.find(reg), std::string::npos) << line;
  EXPECT_NE(line.find("at " + hex(kBase + offset)), std::string::npos) << line;
  EXPECT_NE(line.find(reason), std::string::npos) << line;
  EXPECT_EQ(line.find('\n'), std::string::npos) << line;
  if (by_access) {
    bool timed = false;
    for (const rb::AccessRecord& a : b.accesses) {
      timed = timed || (a.offset == offset && line.rfind("bank: " + rb::ns(a.time) + ": ", 0) == 0);
    }
    EXPECT_TRUE(timed) << "no access to the register at the time of: " << line;
  }
}

// The misuse set exactly `error` and raised the ERROR interrupt; after the
// correct accesses ERROR is clear and the bank is idle.
void expect_reported(const Bench& b, std::uint32_t error) {
  EXPECT_EQ(b.report.error, error);
  EXPECT_EQ(b.report.irq_status, GFX3D_IRQ_ERROR);
  EXPECT_GE(b.watch.rises, 1u);
  EXPECT_EQ(b.report.error_after, 0u);
  EXPECT_EQ(b.bank.frame_state(), rb::FrameState::idle);
}

void expect_line_ab(const FakeAccelerator& a, std::size_t first) {
  ASSERT_GE(a.vertices.size(), first + 2);
  EXPECT_EQ(a.vertices[first].x, 4.0f);
  EXPECT_EQ(a.vertices[first].z, 6.0f);
  EXPECT_EQ(a.vertices[first + 1].y, 8.0f);
  EXPECT_EQ(a.vertices[first + 1].w, 1.0f);
}

// ---- matrices ---------------------------------------------------------------

class MatrixInFrame : public ::testing::TestWithParam<int> {};

TEST_P(MatrixInFrame, RowIsRefusedWithTheSequenceErrorAndLoadsAfterFrameDone) {
  const int after_frame_end = GetParam();
  Bench& b = bench();
  EXPECT_EQ(b.run([=](misuse_report* r) { return misuse_matrix_in_frame(kBase, r, after_frame_end); }),
            GFX3D_OK);
  expect_reported(b, GFX3D_ERR_SEQUENCE);
  expect_one_line(b, "MATRIX_DATA3 write of " + hex(bits(7.0f)), GFX3D_REG_MATRIX_DATA3,
                  after_frame_end ? "WORLD row 2 not loaded: the frame is still drawing"
                                  : "WORLD row 2 not loaded: a frame is open");
  // Only the row loaded after FRAME_DONE reached the matrix unit.
  ASSERT_EQ(b.accel.rows.size(), 1u);
  EXPECT_EQ(b.accel.rows[0].matrix, rb::MatrixSel::world);
  EXPECT_EQ(b.accel.rows[0].row, 2u);
  EXPECT_EQ(b.accel.rows[0].values, (std::array<float, 4>{10.0f, 11.0f, 12.0f, 13.0f}));
  EXPECT_EQ(b.report.check, GFX3D_MATRIX_SEL_VALUE(GFX3D_MATRIX_WORLD, 3));  // advanced once
  // Both frames drawn, each with its line.
  EXPECT_EQ(b.accel.frames.size(), 2u);
  EXPECT_EQ(b.accel.frames_ended, 2u);
  expect_line_ab(b.accel, 0);
  expect_line_ab(b.accel, 2);
  EXPECT_EQ(b.bank.stats().matrix_rows_refused >= 1, true);
}

INSTANTIATE_TEST_SUITE_P(OpenOrDrawing, MatrixInFrame, ::testing::Values(0, 1),
                         [](const ::testing::TestParamInfo<int>& i) {
                           return std::string(i.param ? "AfterFrameEnd" : "AfterFrameStart");
                         });

TEST(FirmwareMisuse, MatrixWhileVerticesAreInFlightIsRefusedAndLoadsOnceDrained) {
  Bench& b = bench();
  EXPECT_EQ(b.run([](misuse_report* r) { return misuse_matrix_busy_then_idle(kBase, r); }), GFX3D_OK);
  expect_reported(b, GFX3D_ERR_SEQUENCE);
  expect_one_line(b, "MATRIX_DATA3 write of " + hex(bits(7.0f)), GFX3D_REG_MATRIX_DATA3,
                  "WORLD row 2 not loaded: a frame is open and vertices are in flight");
  // The row loaded after gfx3d_wait_idle, inside the frame, between its two lines.
  ASSERT_EQ(b.accel.rows.size(), 1u);
  EXPECT_EQ(b.accel.rows[0].values, (std::array<float, 4>{10.0f, 11.0f, 12.0f, 13.0f}));
  EXPECT_EQ(b.accel.rows[0].vertices_before, 2u);
  EXPECT_EQ(b.report.check, GFX3D_MATRIX_SEL_VALUE(GFX3D_MATRIX_WORLD, 3));
  EXPECT_EQ(b.accel.frames.size(), 1u);
  EXPECT_EQ(b.accel.vertices.size(), 4u);
  EXPECT_EQ(b.bank.stats().matrix_rows_in_frame, 1u);
}

TEST(FirmwareMisuse, ModeChangeWhileVerticesAreInFlightIsRefusedAndAppliesOnceDrained) {
  Bench& b = bench();
  EXPECT_EQ(b.run([](misuse_report* r) { return misuse_mode_busy_then_idle(kBase, r); }), GFX3D_OK);
  expect_reported(b, GFX3D_ERR_SEQUENCE);
  expect_one_line(b, "CONTROL write of", GFX3D_REG_CONTROL, "mode change inside a frame while vertices are in flight");
  EXPECT_EQ(b.report.value, GFX3D_CONTROL_ENABLE | GFX3D_CONTROL_NORM_PROJECTION);  // unchanged
  EXPECT_EQ(b.report.check, GFX3D_CONTROL_ENABLE | GFX3D_CONTROL_NORM_PROJECTION | GFX3D_CONTROL_LINE_STRIP);
  ASSERT_EQ(b.accel.modes.size(), 1u);  // applied inside the frame, once
  EXPECT_TRUE(b.accel.modes[0].line_strip);
  EXPECT_TRUE(b.accel.modes[0].normalize[GFX3D_MATRIX_PROJECTION]);
  ASSERT_EQ(b.accel.frames.size(), 1u);
  EXPECT_FALSE(b.accel.frames[0].line_strip);  // the frame started as a line list
  EXPECT_EQ(b.accel.restarts, (std::vector<std::size_t>{4}));
  EXPECT_EQ(b.accel.vertices.size(), 5u);
}

TEST(FirmwareMisuse, StripRestartInALineListFrameIsIgnored) {
  Bench& b = bench();
  EXPECT_EQ(b.run([](misuse_report* r) { return misuse_strip_restart_in_list(kBase, r); }), GFX3D_OK);
  expect_reported(b, GFX3D_ERR_SEQUENCE);
  expect_one_line(b, "STRIP_RESTART write of 0x00000001", GFX3D_REG_STRIP_RESTART, "in line-list mode");
  EXPECT_TRUE(b.accel.restarts.empty());
  expect_line_ab(b.accel, 0);
}

struct BadSelect {
  const char* what;
  std::uint32_t which, row, written, reserved;
};
class MatrixSelect : public ::testing::TestWithParam<BadSelect> {};

TEST_P(MatrixSelect, BeyondThreeIsRefusedAndLoadsNoRowUntilAValidSelect) {
  const BadSelect p = GetParam();
  Bench& b = bench();
  EXPECT_EQ(b.run([=](misuse_report* r) { return misuse_matrix_select(kBase, r, p.which, p.row); }), GFX3D_OK);
  expect_reported(b, GFX3D_ERR_VALUE);
  expect_one_line(b, "MATRIX_SEL write of " + hex(p.written), GFX3D_REG_MATRIX_SEL,
                  "reserved bits " + hex(p.reserved));
  EXPECT_EQ(b.report.value, 0u);  // MATRIX_SEL kept its value (reset: WORLD row 0)
  // Neither of the two rows written after the bad select reached any matrix
  // (no aliasing onto WORLD); the correct load did.
  ASSERT_EQ(b.accel.rows.size(), 1u);
  EXPECT_EQ(b.accel.rows[0].matrix, rb::MatrixSel::view);
  EXPECT_EQ(b.accel.rows[0].row, 1u);
  EXPECT_EQ(b.accel.rows[0].values, (std::array<float, 4>{10.0f, 11.0f, 12.0f, 13.0f}));
  EXPECT_EQ(b.report.check, GFX3D_MATRIX_SEL_VALUE(GFX3D_MATRIX_VIEW, 2));
  EXPECT_TRUE(b.bank.matrix_selected());
  EXPECT_EQ(b.accel.frames_ended, 1u);
}

INSTANTIATE_TEST_SUITE_P(All, MatrixSelect,
                         ::testing::Values(BadSelect{"Matrix4", 4, 0, 0x004, 0x004},
                                           BadSelect{"Row4", GFX3D_MATRIX_VIEW, 4, 0x401, 0x400}),
                         [](const ::testing::TestParamInfo<BadSelect>& i) { return std::string(i.param.what); });

// ---- vertices ---------------------------------------------------------------

TEST(FirmwareMisuse, VertexWhileDisabledIsRefusedAndTheFrameGoesOn) {
  Bench& b = bench();
  EXPECT_EQ(b.run([](misuse_report* r) { return misuse_vertex_while_disabled(kBase, r); }), GFX3D_OK);
  expect_reported(b, GFX3D_ERR_SEQUENCE);
  expect_one_line(b, "VERTEX_W write of 0x3f800000", GFX3D_REG_VERTEX_W, "CONTROL.ENABLE = 0: vertex refused");
  ASSERT_EQ(b.accel.vertices.size(), 2u);  // {1, 2, 3} never arrived
  expect_line_ab(b.accel, 0);
  EXPECT_EQ(b.accel.frames.size(), 1u);
  EXPECT_EQ(b.accel.frames_ended, 1u);
}

TEST(FirmwareMisuse, VertexOutsideAFrameIsRefused) {
  Bench& b = bench();
  EXPECT_EQ(b.run([](misuse_report* r) { return misuse_vertex_outside_frame(kBase, r); }), GFX3D_OK);
  expect_reported(b, GFX3D_ERR_SEQUENCE);
  expect_one_line(b, "VERTEX_W", GFX3D_REG_VERTEX_W, "outside a frame (no FRAME_START): vertex refused");
  ASSERT_EQ(b.accel.vertices.size(), 2u);
  expect_line_ab(b.accel, 0);
}

TEST(FirmwareMisuse, OddLineListEndsTheFrameWithTheSequenceError) {
  Bench& b = bench();
  EXPECT_EQ(b.run([](misuse_report* r) { return misuse_odd_line_list(kBase, r); }), GFX3D_OK);
  expect_reported(b, GFX3D_ERR_SEQUENCE);
  expect_one_line(b, "FRAME_END", GFX3D_REG_FRAME_END, "3 vertices in line-list mode");
  EXPECT_EQ(b.accel.vertices.size(), 5u);  // 3, then 2: the frame was ended as usual
  EXPECT_EQ(b.accel.frames_ended, 2u);
}

// Not a misuse: VERTEX_X..Z hold their values.
TEST(FirmwareMisuse, VertexWAloneReusesTheHeldXyzWithoutAnError) {
  Bench& b = bench();
  EXPECT_EQ(b.run([](misuse_report* r) { return vertex_w_alone_reuses_xyz(kBase, r); }), GFX3D_OK);
  EXPECT_EQ(b.report.error, 0u);
  EXPECT_EQ(b.report.error_after, 0u);
  EXPECT_TRUE(b.log.empty());
  ASSERT_EQ(b.accel.vertices.size(), 2u);
  EXPECT_EQ(b.accel.vertices[1].x, 1.0f);
  EXPECT_EQ(b.accel.vertices[1].y, 2.0f);
  EXPECT_EQ(b.accel.vertices[1].z, 3.0f);
  EXPECT_EQ(b.accel.vertices[1].w, 2.0f);
}

// ---- frames -------------------------------------------------------------------

class FrameStartInFrame : public ::testing::TestWithParam<int> {};

TEST_P(FrameStartInFrame, IsIgnoredWithTheSequenceErrorAndTheFrameFinishes) {
  const int after_frame_end = GetParam();
  Bench& b = bench();
  EXPECT_EQ(b.run([=](misuse_report* r) { return misuse_frame_start_in_frame(kBase, r, after_frame_end); }),
            GFX3D_OK);
  expect_reported(b, GFX3D_ERR_SEQUENCE);
  expect_one_line(b, "FRAME_START write of 0x00000001", GFX3D_REG_FRAME_START,
                  after_frame_end ? "the previous frame is not done" : "a frame is open");
  // The frame in progress was neither restarted nor cleared again.
  const std::uint32_t status_errors = GFX3D_STATUS_ERROR | (GFX3D_ERR_SEQUENCE << GFX3D_STATUS_ERRORS_SHIFT);
  EXPECT_EQ(b.report.value,
            GFX3D_STATUS_BUSY | (after_frame_end ? 0u : GFX3D_STATUS_FRAME_ACTIVE) | status_errors);
  EXPECT_EQ(b.accel.frames.size(), 2u);  // the first frame and the later one, no third
  EXPECT_EQ(b.accel.frames_ended, 2u);
  expect_line_ab(b.accel, 0);
}

INSTANTIATE_TEST_SUITE_P(OpenOrDrawing, FrameStartInFrame, ::testing::Values(0, 1),
                         [](const ::testing::TestParamInfo<int>& i) {
                           return std::string(i.param ? "AfterFrameEnd" : "AfterFrameStart");
                         });

class ReadWriteOnly : public ::testing::TestWithParam<std::uint32_t> {};

TEST_P(ReadWriteOnly, ReadsZeroSetsTheWoReadErrorAndStartsNothing) {
  const std::uint32_t offset = GetParam();
  Bench& b = bench();
  EXPECT_EQ(b.run([=](misuse_report* r) { return misuse_read_write_only(kBase, r, offset); }), GFX3D_OK);
  expect_reported(b, GFX3D_ERR_WO_READ);
  expect_one_line(b, std::string(b.bank.find(offset)->name()) + " read", offset,
                  "write-only register: reads 0");
  EXPECT_EQ(b.report.value, 0u);
  EXPECT_EQ(b.accel.frames.size(), 1u);  // only the correct frame
  EXPECT_EQ(b.accel.frames_ended, 1u);
}

INSTANTIATE_TEST_SUITE_P(All, ReadWriteOnly, ::testing::Values(GFX3D_REG_FRAME_START, GFX3D_REG_FRAME_END),
                         [](const ::testing::TestParamInfo<std::uint32_t>& i) {
                           return std::string(i.param == GFX3D_REG_FRAME_START ? "FrameStart" : "FrameEnd");
                         });

// ---- ZBT window ---------------------------------------------------------------

class ZbtWriteBeyond : public ::testing::TestWithParam<std::uint32_t> {};

TEST_P(ZbtWriteBeyond, IsDroppedWithTheRangeErrorAndNeverWraps) {
  const std::uint32_t bad = GetParam();
  Bench& b = bench();
  EXPECT_EQ(b.run([=](misuse_report* r) { return misuse_zbt_write_beyond(kBase, r, bad); }), GFX3D_OK);
  expect_reported(b, GFX3D_ERR_ZBT_RANGE);
  expect_one_line(b, "ZBT_DATA write of 0x000abcde", GFX3D_REG_ZBT_DATA,
                  "ZBT_ADDR = " + hex(bad) + " is beyond the 4096 words");
  EXPECT_EQ(b.report.value, bad);  // ZBT_ADDR kept as written, not advanced
  // Only the correct write reached the ZBT; 0x100005 did not alias onto word 5.
  EXPECT_EQ(b.accel.zbt_writes, 1u);
  EXPECT_EQ(b.accel.zbt[5], 0x100012345ull);  // hi 1, lo 0x12345
  EXPECT_EQ(b.report.check, 0x10012345u);  // read back: lo | hi << 28
}

INSTANTIATE_TEST_SUITE_P(All, ZbtWriteBeyond, ::testing::Values(kZbtWords, 0x100005u, 0xFFFFFFFFu),
                         [](const ::testing::TestParamInfo<std::uint32_t>& i) {
                           return std::string(i.param == kZbtWords ? "JustPastTheEnd"
                                              : i.param == 0x100005u ? "Beyond20Bits" : "AllOnes");
                         });

TEST(FirmwareMisuse, ZbtReadBeyondTheWindowReadsZero) {
  Bench& b = bench();
  EXPECT_EQ(b.run([](misuse_report* r) {
              bench().accel.zbt[1] = 0xFFFFFFFFFull;  // a wrap onto word 1 would show
              return misuse_zbt_read_beyond(kBase, r, kZbtWords + 1);
            }),
            GFX3D_OK);
  expect_reported(b, GFX3D_ERR_ZBT_RANGE);
  expect_one_line(b, "ZBT_DATA read", GFX3D_REG_ZBT_DATA, "reads 0");
  EXPECT_EQ(b.report.value, 0u);
  EXPECT_EQ(b.report.check, 0u);  // ZBT_RDATA_HI
}

TEST(FirmwareMisuse, ZbtAutoIncrementStopsAtTheEndInsteadOfWrapping) {
  Bench& b = bench();
  EXPECT_EQ(b.run([](misuse_report* r) { return misuse_zbt_run_off_the_end(kBase, r, kZbtWords); }), GFX3D_OK);
  expect_reported(b, GFX3D_ERR_ZBT_RANGE);
  expect_one_line(b, "ZBT_DATA write of 0x00000333", GFX3D_REG_ZBT_DATA,
                  "ZBT_ADDR = " + hex(kZbtWords) + " is beyond");
  EXPECT_EQ(b.report.value, kZbtWords);  // one past the last word
  EXPECT_EQ(b.accel.zbt_writes, 2u);
  EXPECT_EQ(b.accel.zbt[kZbtWords - 2], 0x111u);
  EXPECT_EQ(b.accel.zbt[kZbtWords - 1], 0x222u);
  EXPECT_EQ(b.accel.zbt[0], 0u);
  EXPECT_EQ(b.report.check, 0u);  // word 0 read back: not overwritten
}

// ---- interrupts -----------------------------------------------------------------

TEST(FirmwareMisuse, FrameDoneNeverAcknowledgedSetsTheOverrunErrorAndTheLineStaysHigh) {
  Bench& b = bench();
  EXPECT_EQ(b.run([](misuse_report* r) { return misuse_irq_not_acknowledged(kBase, r, 1); }), GFX3D_OK);
  EXPECT_EQ(b.report.error, GFX3D_ERR_IRQ_OVERRUN);
  EXPECT_EQ(b.report.irq_status, GFX3D_IRQ_FRAME_DONE | GFX3D_IRQ_ERROR);  // FRAME_DONE still pending
  EXPECT_EQ(b.report.value, 2u);  // CNT_FRAMES_DONE counted both frames
  expect_one_line(b, "IRQ_STATUS", GFX3D_REG_IRQ_STATUS, "frame 2 done while FRAME_DONE", /*by_access=*/false);
  // The line rose at the first frame and stayed high (no second rise) until
  // the firmware acknowledged; then the third frame raised it once more.
  EXPECT_EQ(b.watch.rises, 2u);
  EXPECT_EQ(b.report.check, 0u);        // the driver acknowledged frame 3
  EXPECT_EQ(b.report.error_after, 0u);
  EXPECT_EQ(b.accel.frames_ended, 3u);
  EXPECT_EQ(b.bank.stats().irq_overruns >= 1, true);
}

TEST(FirmwareMisuse, PendingFrameDoneWithTheInterruptMaskedIsNotAnError) {
  Bench& b = bench();
  EXPECT_EQ(b.run([](misuse_report* r) { return misuse_irq_not_acknowledged(kBase, r, 0); }), GFX3D_OK);
  EXPECT_EQ(b.report.error, 0u);
  EXPECT_EQ(b.report.irq_status, GFX3D_IRQ_FRAME_DONE);
  EXPECT_EQ(b.report.value, 2u);
  EXPECT_TRUE(b.log.empty());
  EXPECT_EQ(b.report.error_after, 0u);
  EXPECT_EQ(b.accel.frames_ended, 3u);
}

TEST(FirmwareMisuse, WithTheErrorInterruptMaskedTheLineStaysLowUntilEnabled) {
  Bench& b = bench();
  EXPECT_EQ(b.run([](misuse_report* r) { return misuse_with_error_irq_disabled(kBase, r); }), GFX3D_OK);
  EXPECT_EQ(b.report.value, 0u);
  EXPECT_EQ(b.report.error, GFX3D_ERR_WO_READ);
  EXPECT_EQ(b.report.irq_status, GFX3D_IRQ_ERROR);  // recorded, not signalled
  EXPECT_EQ(b.report.check, GFX3D_IRQ_ERROR);       // what woke the firmware
  expect_one_line(b, "FRAME_START read", GFX3D_REG_FRAME_START, "write-only");
  // One rise when ERROR was enabled, one for the frame after; none at the misuse.
  EXPECT_EQ(b.watch.rises, 2u);
  EXPECT_EQ(b.report.error_after, 0u);
}

// ---- values -----------------------------------------------------------------------

TEST(FirmwareMisuse, ClipVolumeOutOfRangeIsIgnoredAndTheFrameKeepsTheOldVolume) {
  Bench& b = bench();
  EXPECT_EQ(b.run([](misuse_report* r) { return misuse_clip_volume(kBase, r); }), GFX3D_OK);
  expect_reported(b, GFX3D_ERR_VALUE);
  expect_one_line(b, "CLIP_VOLUME write of 0x00000003", GFX3D_REG_CLIP_VOLUME, "no such clip volume");
  EXPECT_EQ(b.report.value, GFX3D_CLIP_PERSPECTIVE);  // the reset value, kept
  ASSERT_EQ(b.accel.frames.size(), 2u);
  EXPECT_EQ(b.accel.frames[0].clip_volume, rb::ClipVolume::perspective);
  EXPECT_EQ(b.accel.frames[0].clip_zmin, -0.25f);  // the valid half of the call
  EXPECT_EQ(b.accel.frames[1].clip_volume, rb::ClipVolume::parallel);
}

struct BadZmin {
  const char* what;
  float z_min;
};
class ClipZmin : public ::testing::TestWithParam<BadZmin> {};

TEST_P(ClipZmin, OutOfRangeIsIgnored) {
  const BadZmin p = GetParam();
  Bench& b = bench();
  EXPECT_EQ(b.run([=](misuse_report* r) { return misuse_clip_zmin(kBase, r, p.z_min); }), GFX3D_OK);
  expect_reported(b, GFX3D_ERR_VALUE);
  expect_one_line(b, "CLIP_ZMIN write of " + hex(bits(p.z_min)), GFX3D_REG_CLIP_ZMIN,
                  "must be in (-1, 0]");
  EXPECT_EQ(b.report.value, GFX3D_CLIP_ZMIN_RESET);
  ASSERT_EQ(b.accel.frames.size(), 2u);
  EXPECT_EQ(b.accel.frames[0].clip_zmin, 0.0f);
  EXPECT_EQ(b.accel.frames[1].clip_zmin, -0.25f);
}

INSTANTIATE_TEST_SUITE_P(All, ClipZmin,
                         ::testing::Values(BadZmin{"Positive", 0.5f}, BadZmin{"BackPlane", -1.0f},
                                           BadZmin{"BehindBackPlane", -2.0f},
                                           BadZmin{"NaN", std::numeric_limits<float>::quiet_NaN()},
                                           BadZmin{"Infinity", -std::numeric_limits<float>::infinity()}),
                         [](const ::testing::TestParamInfo<BadZmin>& i) { return std::string(i.param.what); });

TEST(FirmwareMisuse, ColorWithReservedBitsIsIgnoredAndTheNextColorWorks) {
  Bench& b = bench();
  EXPECT_EQ(b.run([](misuse_report* r) { return misuse_color_rgb888(kBase, r); }), GFX3D_OK);
  expect_reported(b, GFX3D_ERR_VALUE);
  expect_one_line(b, "COLOR write of 0x00ff8040", GFX3D_REG_COLOR, "reserved bits 0x00fc0000");
  EXPECT_EQ(b.report.value, GFX3D_COLOR_RESET);
  ASSERT_EQ(b.accel.vertices.size(), 4u);
  EXPECT_EQ(b.accel.vertices[0].color, GFX3D_COLOR_RESET);
  EXPECT_EQ(b.accel.vertices[1].color, GFX3D_COLOR_RESET);
  EXPECT_EQ(b.accel.vertices[2].color, GFX3D_RGB666(63, 32, 16));
  EXPECT_EQ(b.accel.vertices[3].color, GFX3D_RGB666(63, 32, 16));
}

TEST(FirmwareMisuse, WritingACounterIsARoWriteAndTheCounterKeepsCounting) {
  Bench& b = bench();
  EXPECT_EQ(b.run([](misuse_report* r) { return misuse_counter_write(kBase, r); }), GFX3D_OK);
  expect_reported(b, GFX3D_ERR_RO_WRITE);
  expect_one_line(b, "CNT_FRAMES_DONE write of 0x00000000", GFX3D_REG_CNT_FRAMES_DONE,
                  "read-only register: ignored");
  EXPECT_EQ(b.report.check - b.report.value, 1u);  // counting on from where it was
  EXPECT_GE(b.report.value, 1u);
}

}  // namespace
}  // namespace gfx::cpu::test
