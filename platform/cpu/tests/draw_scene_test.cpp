// SPDX-License-Identifier: Apache-2.0
// The driver and the draw_scene example firmware, run on the CPU model
// through the HAL against the real register bank in front of a fake
// accelerator: the register writes for a 1-frame, 2-edge scene image are
// exactly the expected sequence, by interrupt and by polling; an invalid
// scene touches no register; an accelerator error ends the firmware with
// GFX3D_E_DEVICE. One elaboration for the executable (sc_gtest_main.cpp).
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <systemc>

#include "draw_scene.h"
#include "gfx/log/log.h"
#include "gfx/cpu/cpu.h"
#include "gfx/register_bank/register_bank.h"

namespace gfx::cpu::test {
namespace {

namespace rb = gfx::register_bank;
using sc_core::sc_time;
using sc_core::SC_NS;
using sc_core::SC_US;

std::uint32_t bits(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

// A fake accelerator: accepts everything, records it, and reports the
// frame done (or an error) `frame_time` after FRAME_END.
struct FakeAccelerator : sc_core::sc_module, rb::AcceleratorPort {
  rb::RegisterBank* bank = nullptr;
  std::vector<rb::HostVertex> vertices;
  std::vector<std::pair<rb::MatrixSel, std::array<float, 4>>> rows;
  std::vector<rb::FrameConfig> frames;
  sc_time frame_time{2, SC_US};
  bool fail = false;
  sc_core::sc_event done;

  SC_HAS_PROCESS(FakeAccelerator);
  explicit FakeAccelerator(const sc_core::sc_module_name& n) : sc_module(n) {
    SC_METHOD(report);
    sensitive << done;
    dont_initialize();
  }
  void report() {
    if (fail) {
      bank->notify_accelerator_error("fake: test failure");
    } else {
      bank->notify_frame_done();
    }
  }
  void clear() {
    vertices.clear();
    rows.clear();
    frames.clear();
    fail = false;
  }

  void soft_reset() override {}
  void load_matrix_row(rb::MatrixSel m, unsigned, const std::array<float, 4>& v) override {
    rows.emplace_back(m, v);
  }
  void frame_start(const rb::FrameConfig& c) override { frames.push_back(c); }
  void push_vertex(const rb::HostVertex& v, sc_time&) override { vertices.push_back(v); }
  void frame_end(sc_time& delay) override { done.notify(delay + frame_time); }
  rb::Status status() const override { return {}; }
  rb::Counters counters() const override { return {}; }
  std::uint32_t zbt_words() const override { return 0; }
  std::uint64_t zbt_read(std::uint32_t, sc_time&) override { return 0; }
  void zbt_write(std::uint32_t, std::uint64_t, unsigned, sc_time&) override {}
};

struct Bench {
  FakeAccelerator accel{"accel"};
  rb::RegisterBank bank{"bank", accel};  // at XPAR_GFX3D_0_BASEADDR
  sc_core::sc_signal<bool> irq{"irq"};
  Cpu cpu{"cpu"};  // loosely timed, default quantum
  std::vector<rb::AccessRecord> accesses;
  std::vector<std::string> log;
  gfx::log::Capture capture{[this](const std::string& line) { log.push_back(line); }};  // module regs and the rest

  Bench() {
    accel.bank = &bank;
    cpu.bus.bind(bank.bus);
    bank.irq(irq);
    cpu.irq(irq);
    bank.set_access_observer([this](const rb::AccessRecord& r) { accesses.push_back(r); });
  }
  int run(std::function<int()> firmware) {
    accesses.clear();
    log.clear();
    accel.clear();
    cpu.load_firmware(std::move(firmware));
    for (int step = 0; step < 1000 && !cpu.exit_code(); ++step) sc_core::sc_start(sc_time(1, SC_US));
    EXPECT_TRUE(cpu.exit_code().has_value()) << "firmware did not finish";
    return cpu.exit_code().value_or(-100);
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> writes() const {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> w;
    for (const auto& a : accesses) {
      if (a.write) w.emplace_back(a.offset, a.value);
    }
    return w;
  }
  std::vector<std::uint32_t> reads() const {
    std::vector<std::uint32_t> r;
    for (const auto& a : accesses) {
      if (!a.write) r.push_back(a.offset);
    }
    return r;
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

// The scene: three vertices, edges (0, 1) and (1, 2), one frame; each
// matrix has its own entries so a mix-up shows.
struct Scene {
  float positions[9] = {0.5f, -0.25f, 1.0f, 2.0f, 3.0f, -4.0f, -1.5f, 0.0f, 8.0f};
  std::uint32_t edges[4] = {0, 1, 1, 2};
  gfx3d_frame_params frame{};
  gfx3d_scene_image image{};

  Scene() {
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) {
        frame.world[r][c] = 1.0f + 4 * r + c;
        frame.view[r][c] = 100.0f + 4 * r + c;
        frame.projection[r][c] = -0.5f * (4 * r + c);
        frame.screen[r][c] = 1000.0f + 4 * r + c;
      }
    }
    frame.color = GFX3D_RGB666(63, 32, 1);
    frame.background = GFX3D_RGB666(0, 0, 20);
    frame.clip_volume = GFX3D_CLIP_PERSPECTIVE;
    frame.clip_zmin = -0.1f;
    image.frame_count = 1;
    image.vertex_count = 3;
    image.edge_count = 2;
    image.normalize = GFX3D_CONTROL_NORM_PROJECTION;
    image.positions = positions;
    image.edges = edges;
    image.frames = &frame;
  }
};

// The expected register writes, spelled out.
std::vector<std::pair<std::uint32_t, std::uint32_t>> expected_writes(const Scene& s) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> w;
  // gfx3d_init
  w.emplace_back(GFX3D_REG_CONTROL, GFX3D_CONTROL_SOFT_RESET);
  w.emplace_back(GFX3D_REG_IRQ_STATUS, GFX3D_IRQ_FRAME_DONE | GFX3D_IRQ_ERROR);
  w.emplace_back(GFX3D_REG_IRQ_ENABLE, GFX3D_IRQ_FRAME_DONE | GFX3D_IRQ_ERROR);
  w.emplace_back(GFX3D_REG_CONTROL, GFX3D_CONTROL_ENABLE | GFX3D_CONTROL_NORM_PROJECTION);
  // gfx3d_set_mode(scene.normalize): 3D, line list
  w.emplace_back(GFX3D_REG_CONTROL, GFX3D_CONTROL_ENABLE | GFX3D_CONTROL_NORM_PROJECTION);
  // four matrices: one select, then 4 rows of 4 words
  const float(*matrices[4])[4] = {s.frame.world, s.frame.view, s.frame.projection, s.frame.screen};
  for (std::uint32_t m = 0; m < 4; ++m) {
    w.emplace_back(GFX3D_REG_MATRIX_SEL, m);  // row 0
    for (int r = 0; r < 4; ++r) {
      w.emplace_back(GFX3D_REG_MATRIX_DATA0, bits(matrices[m][r][0]));
      w.emplace_back(GFX3D_REG_MATRIX_DATA1, bits(matrices[m][r][1]));
      w.emplace_back(GFX3D_REG_MATRIX_DATA2, bits(matrices[m][r][2]));
      w.emplace_back(GFX3D_REG_MATRIX_DATA3, bits(matrices[m][r][3]));
    }
  }
  w.emplace_back(GFX3D_REG_CLIP_VOLUME, GFX3D_CLIP_PERSPECTIVE);
  w.emplace_back(GFX3D_REG_CLIP_ZMIN, bits(-0.1f));
  w.emplace_back(GFX3D_REG_COLOR, GFX3D_RGB666(63, 32, 1));
  w.emplace_back(GFX3D_REG_BACKGROUND, GFX3D_RGB666(0, 0, 20));
  w.emplace_back(GFX3D_REG_FRAME_START, 1);
  const int vertex_order[4] = {0, 1, 1, 2};  // edge (0, 1), then edge (1, 2)
  for (int v : vertex_order) {
    w.emplace_back(GFX3D_REG_VERTEX_X, bits(s.positions[3 * v]));
    w.emplace_back(GFX3D_REG_VERTEX_Y, bits(s.positions[3 * v + 1]));
    w.emplace_back(GFX3D_REG_VERTEX_Z, bits(s.positions[3 * v + 2]));
    w.emplace_back(GFX3D_REG_VERTEX_W, bits(1.0f));
  }
  w.emplace_back(GFX3D_REG_FRAME_END, 1);
  // gfx3d_wait_frame_done: clear FRAME_DONE
  w.emplace_back(GFX3D_REG_IRQ_STATUS, GFX3D_IRQ_FRAME_DONE);
  return w;
}

std::string name_of(std::uint32_t offset) {
  const rb::Register* r = bench().bank.find(offset);
  return r ? r->name() : "?";
}

void expect_writes(const std::vector<std::pair<std::uint32_t, std::uint32_t>>& got,
                   const std::vector<std::pair<std::uint32_t, std::uint32_t>>& want) {
  EXPECT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < std::min(got.size(), want.size()); ++i) {
    EXPECT_EQ(got[i], want[i]) << "write " << i << ": got " << name_of(got[i].first) << " = 0x"
                               << std::hex << got[i].second << ", want "
                               << name_of(want[i].first) << " = 0x" << want[i].second;
  }
}

TEST(DrawScene, OneFrameTwoEdgesGivesExactlyTheExpectedRegisterWritesByInterrupt) {
  Bench& b = bench();
  Scene scene;
  const std::uint64_t waits_before = b.cpu.stats().irq_waits;
  const int rc = b.run([&] { return draw_scene_main(&scene.image); });
  EXPECT_EQ(rc, GFX3D_OK);
  expect_writes(b.writes(), expected_writes(scene));
  const std::vector<std::uint32_t> reads = b.reads();
  ASSERT_GE(reads.size(), 3u);
  EXPECT_EQ(reads[0], GFX3D_REG_ID);
  EXPECT_EQ(reads[1], GFX3D_REG_VERSION);
  for (std::size_t i = 2; i < reads.size(); ++i) EXPECT_EQ(reads[i], GFX3D_REG_IRQ_STATUS);
  // The frame takes 2 us: the firmware slept on the interrupt meanwhile.
  EXPECT_GE(b.cpu.stats().irq_waits, waits_before + 1);
  EXPECT_LE(reads.size(), 4u);  // one check before sleeping, one after (plus a spurious wake at most)

  // What the accelerator received.
  ASSERT_EQ(b.accel.frames.size(), 1u);
  EXPECT_EQ(b.accel.frames[0].clip_volume, rb::ClipVolume::perspective);
  EXPECT_EQ(b.accel.frames[0].clip_zmin, -0.1f);
  EXPECT_EQ(b.accel.frames[0].normalize, (std::array<bool, 4>{false, false, true, false}));
  EXPECT_FALSE(b.accel.frames[0].line_strip);
  ASSERT_EQ(b.accel.rows.size(), 16u);
  EXPECT_EQ(b.accel.rows[0].first, rb::MatrixSel::world);
  EXPECT_EQ(b.accel.rows[4].first, rb::MatrixSel::view);
  EXPECT_EQ(b.accel.rows[8].first, rb::MatrixSel::projection);
  EXPECT_EQ(b.accel.rows[15].first, rb::MatrixSel::screen);
  EXPECT_EQ(b.accel.rows[15].second[3], 1015.0f);
  ASSERT_EQ(b.accel.vertices.size(), 4u);
  EXPECT_EQ(b.accel.vertices[2].x, 2.0f);  // vertex 1 starts the second edge
  EXPECT_EQ(b.accel.vertices[3].z, 8.0f);
  for (const auto& v : b.accel.vertices) {
    EXPECT_EQ(v.w, 1.0f);
    EXPECT_EQ(v.color, GFX3D_RGB666(63, 32, 1));
  }
  EXPECT_TRUE(b.log.empty());
  EXPECT_EQ(b.bank.frame_state(), rb::FrameState::idle);
}

TEST(DrawScene, PollingGivesTheSameWritesWithoutSleeping) {
  Bench& b = bench();
  Scene scene;
  const std::uint64_t waits_before = b.cpu.stats().irq_waits;
  const int rc = b.run([&] { return draw_scene(&scene.image, XPAR_GFX3D_0_BASEADDR, GFX3D_WAIT_POLL); });
  EXPECT_EQ(rc, GFX3D_OK);
  expect_writes(b.writes(), expected_writes(scene));
  EXPECT_EQ(b.cpu.stats().irq_waits, waits_before);
  // 2 us of polling at 40 ns a read: many reads of IRQ_STATUS.
  EXPECT_GT(b.reads().size(), 20u);
}

TEST(DrawScene, AnInvalidSceneTouchesNoRegister) {
  Bench& b = bench();
  Scene scene;
  scene.edges[3] = 3;  // vertex 3 of 3
  EXPECT_EQ(b.run([&] { return draw_scene_main(&scene.image); }), GFX3D_E_INVALID);
  EXPECT_TRUE(b.accesses.empty());
  EXPECT_EQ(b.run([&] { return draw_scene_main(nullptr); }), GFX3D_E_INVALID);
  EXPECT_TRUE(b.accesses.empty());
}

TEST(DrawScene, AnAcceleratorErrorEndsTheFirmwareWithDeviceError) {
  Bench& b = bench();
  Scene scene;
  const int rc = b.run([&] {
    bench().accel.fail = true;  // after run() cleared it
    return draw_scene_main(&scene.image);
  });
  EXPECT_EQ(rc, GFX3D_E_DEVICE);
  ASSERT_FALSE(b.writes().empty());
  EXPECT_EQ(b.writes().back(), std::make_pair(GFX3D_REG_IRQ_STATUS, GFX3D_IRQ_ERROR));
  ASSERT_EQ(b.log.size(), 1u);
  EXPECT_NE(b.log[0].find("fake: test failure"), std::string::npos);
}

}  // namespace
}  // namespace gfx::cpu::test
