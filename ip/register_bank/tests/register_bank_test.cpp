// SPDX-License-Identifier: Apache-2.0
// The register bank against gfx3d_regs.h: every register's reset value and
// read-back, read-only and write-one-to-clear behaviour, every error
// response, reserved bits and values refused, the stall on a full vertex
// FIFO, the interrupt, transport_dbg, the ZBT window, the counters and the
// access log. The firmware-misuse rules, each through a C firmware program on
// the CPU model, are tested in platform/cpu/tests/firmware_misuse_test.cpp.
#include <map>
#include <set>

#include "gfx/log/log.h"
#include "bank_bench.h"

namespace gfx::register_bank::test {
namespace {

using tlm::TLM_ADDRESS_ERROR_RESPONSE;
using tlm::TLM_BURST_ERROR_RESPONSE;
using tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE;
using tlm::TLM_OK_RESPONSE;

// Expected reset values (what a read returns after reset), from the
// register map's list.
#define RESET_ENTRY_(NAME, member, offset, access, reset, write_mask) {GFX3D_REG_##NAME, reset},
const std::map<std::uint32_t, std::uint32_t> kResetValues = {GFX3D_REGISTERS(RESET_ENTRY_)};
#undef RESET_ENTRY_

// Spelled out by hand, to check the list against (the access types).
const std::set<std::uint32_t> kReadOnly = {
    GFX3D_REG_ID,
    GFX3D_REG_VERSION,
    GFX3D_REG_STATUS,
    GFX3D_REG_CNT_VERTICES_IN,
    GFX3D_REG_CNT_LINES_IN,
    GFX3D_REG_CNT_LINES_DRAWN,
    GFX3D_REG_CNT_LINES_CLIPPED,
    GFX3D_REG_CNT_LINES_REJECTED,
    GFX3D_REG_CNT_PIXELS_WRITTEN,
    GFX3D_REG_CNT_FLOAT_OVERFLOW,
    GFX3D_REG_CNT_FLOAT_UNDERFLOW,
    GFX3D_REG_CNT_FLOAT_INVALID,
    GFX3D_REG_CNT_FLOAT_DIV_BY_ZERO,
    GFX3D_REG_CNT_FRAMES_DONE,
    GFX3D_REG_ZBT_RDATA_HI,
};

// The list's reset values that are not 0, as documented at the top of
// gfx3d_regs.h (what the firmware and docs promise).
TEST(RegisterMap, TheListHoldsTheDocumentedResetValues) {
  const std::map<std::uint32_t, std::uint32_t> documented = {
      {GFX3D_REG_ID, 0x47463344u},         {GFX3D_REG_VERSION, 0x00010000u}, {GFX3D_REG_CONTROL, 0x00000040u},
      {GFX3D_REG_STATUS, GFX3D_STATUS_IDLE}, {GFX3D_REG_COLOR, 0x3FFFFu},      {GFX3D_REG_CLIP_VOLUME, 1u},
      {GFX3D_REG_VERTEX_W, 0x3F800000u},   {GFX3D_REG_ZBT_LANES, 0xFu}};
  EXPECT_EQ(kResetValues.size(), 39u);
  for (const auto& [offset, value] : kResetValues) {
    const auto it = documented.find(offset);
    EXPECT_EQ(value, it == documented.end() ? 0u : it->second) << "offset 0x" << std::hex << offset;
  }
  EXPECT_EQ(GFX3D_REG_MATRIX_DATA(3), GFX3D_REG_MATRIX_DATA3);
  EXPECT_EQ(GFX3D_REG_ZBT_LANES, 0x210u);
}

TEST(Register, PlainStorageFollowsTheAccessType) {
  sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
  Register rw{"RW", 0x0, Access::rw, 0x5, 0xFF};
  rw.write(0x1234, delay);
  EXPECT_EQ(rw.read(delay), 0x34u);
  Register w1c{"W1C", 0x4, Access::w1c, 0xF};
  w1c.write(0x5, delay);
  EXPECT_EQ(w1c.read(delay), 0xAu);
  Register wo{"WO", 0x8, Access::wo};
  wo.write(0x77, delay);
  EXPECT_EQ(wo.read(delay), 0u);
  unsigned side_effects = 0;
  Register fifo{"FIFO", 0xC, Access::rw};
  fifo.on_read([&](sc_core::sc_time&) { fifo.value = ++side_effects; return fifo.value; }, true);
  EXPECT_EQ(fifo.read(delay), 1u);
  EXPECT_EQ(fifo.peek(), 1u);  // the last value; no second read
  EXPECT_EQ(side_effects, 1u);
  EXPECT_EQ(fifo.reads(), 1u);
  rw.reset();
  EXPECT_EQ(rw.peek(), 0x5u);
  EXPECT_EQ(rw.writes(), 1u);
  EXPECT_EQ(delay, sc_core::SC_ZERO_TIME);
}

TEST(RegisterBank, EveryRegisterIsInTheTestTableAndDecodesAtItsOffset) {
  Bench& b = bench();
  std::set<std::uint32_t> seen;
  for (const Register* r : b.bank.registers()) {
    EXPECT_TRUE(kResetValues.count(r->offset())) << r->name() << " has no expected reset value";
    EXPECT_TRUE(seen.insert(r->offset()).second) << r->name() << " shares its offset";
    EXPECT_EQ(b.bank.find(r->offset()), r);
    EXPECT_EQ(kReadOnly.count(r->offset()) == 1, r->access() == Access::ro) << r->name();
  }
  EXPECT_EQ(seen.size(), kResetValues.size());
}

TEST(RegisterBank, ResetValues) {
  Bench& b = bench();
  b.fresh();
  b.run([&] {
    // Dirty a few registers, then soft-reset through CONTROL.
    b.write(GFX3D_REG_COLOR, 0x12345);
    b.write(GFX3D_REG_IRQ_ENABLE, GFX3D_IRQ_MASK);
    b.write(GFX3D_REG_CLIP_VOLUME, GFX3D_CLIP_HOMOGENEOUS);
    b.write(GFX3D_REG_ZBT_LANES, 0x1);
    b.write(GFX3D_REG_CONTROL, GFX3D_CONTROL_SOFT_RESET | GFX3D_CONTROL_ENABLE);
    for (const auto& [offset, value] : kResetValues) {
      if (b.bank.find(offset)->access() == Access::wo) {  // a bus read would be a misuse
        EXPECT_EQ(b.bank.find(offset)->peek(), value) << "offset 0x" << std::hex << offset;
      } else {
        EXPECT_EQ(b.read(offset), value) << "offset 0x" << std::hex << offset;
      }
    }
  });
  EXPECT_GE(b.port.soft_resets, 2u);
  EXPECT_TRUE(b.log.empty());
}

TEST(RegisterBank, ReadWriteRegistersReadBackTheirMaskedValue) {
  Bench& b = bench();
  b.fresh();
  struct Case {
    std::uint32_t offset, written, read_back;
  };
  const Case cases[] = {
      {GFX3D_REG_CONTROL, 0x000000FDu, 0x000000FDu},  // every bit but soft reset
      {GFX3D_REG_CONTROL, GFX3D_CONTROL_ENABLE | GFX3D_CONTROL_LINE_STRIP, 0x9},
      {GFX3D_REG_IRQ_ENABLE, 0x3u, 0x3},
      {GFX3D_REG_MATRIX_SEL, 0x303u, 0x303},
      {GFX3D_REG_MATRIX_DATA0, bits(1.5f), bits(1.5f)},
      {GFX3D_REG_MATRIX_DATA1, bits(-2.0f), bits(-2.0f)},
      {GFX3D_REG_MATRIX_DATA2, 0xFFFFFFFFu, 0xFFFFFFFFu},
      {GFX3D_REG_COLOR, 0x3FFFFu, 0x3FFFFu},
      {GFX3D_REG_COLOR, 0x0000ABCDu, 0x0000ABCDu},
      {GFX3D_REG_BACKGROUND, 0x3FFFFu, 0x3FFFFu},
      {GFX3D_REG_CLIP_VOLUME, GFX3D_CLIP_PARALLEL, GFX3D_CLIP_PARALLEL},
      {GFX3D_REG_CLIP_VOLUME, GFX3D_CLIP_HOMOGENEOUS, GFX3D_CLIP_HOMOGENEOUS},
      {GFX3D_REG_CLIP_ZMIN, bits(-0.25f), bits(-0.25f)},
      {GFX3D_REG_VERTEX_X, bits(3.0f), bits(3.0f)},
      {GFX3D_REG_VERTEX_Y, bits(-4.0f), bits(-4.0f)},
      {GFX3D_REG_VERTEX_Z, 0x7FC00000u, 0x7FC00000u},  // NaN bits pass untouched
      {GFX3D_REG_CLIP_ZMIN, bits(0.0f), bits(0.0f)},
      {GFX3D_REG_CLIP_ZMIN, bits(-0.0f), bits(-0.0f)},
      {GFX3D_REG_ZBT_ADDR, 0xFFFFFFFFu, 0xFFFFFFFFu},  // all 32 bits: range-checked at ZBT_DATA
      {GFX3D_REG_ZBT_WDATA_HI, 0xFu, 0xFu},
      {GFX3D_REG_ZBT_LANES, 0x5u, 0x5u},
  };
  b.run([&] {
    for (const Case& c : cases) {
      b.write(c.offset, c.written);
      EXPECT_EQ(b.read(c.offset), c.read_back) << "offset 0x" << std::hex << c.offset;
    }
    EXPECT_EQ(b.read(GFX3D_REG_ERROR), 0u);
  });
  EXPECT_TRUE(b.log.empty());
}

// A reserved bit or value refuses the whole write (the register keeps its
// value) with ERROR.VALUE and one log line naming register and address.
TEST(RegisterBank, ReservedBitsAndValuesAreRefusedWholeWithTheValueError) {
  Bench& b = bench();
  struct Case {
    std::uint32_t offset, valid, bad;
    const char* reason;
  };
  const Case cases[] = {
      {GFX3D_REG_CONTROL, GFX3D_CONTROL_ENABLE, 0x100u | GFX3D_CONTROL_SOFT_RESET, "reserved bits 0x00000100"},
      {GFX3D_REG_IRQ_ENABLE, GFX3D_IRQ_ERROR, 0x4u, "reserved bits 0x00000004"},
      {GFX3D_REG_MATRIX_SEL, 0x201u, 0x004u, "reserved bits 0x00000004"},   // matrix 4
      {GFX3D_REG_MATRIX_SEL, 0x201u, 0x401u, "reserved bits 0x00000400"},   // row 4
      {GFX3D_REG_COLOR, 0x12345u, 0xFF8040u, "reserved bits 0x00fc0000"},   // RGB 8:8:8
      {GFX3D_REG_BACKGROUND, 0x00001u, 0x40000u, "reserved bits 0x00040000"},
      {GFX3D_REG_CLIP_VOLUME, GFX3D_CLIP_PARALLEL, 3u, "no such clip volume"},
      {GFX3D_REG_CLIP_ZMIN, bits(-0.5f), bits(0.5f), "(-1, 0]"},
      {GFX3D_REG_CLIP_ZMIN, bits(-0.5f), bits(-1.0f), "(-1, 0]"},
      {GFX3D_REG_CLIP_ZMIN, bits(-0.5f), 0x7FC00000u, "(-1, 0]"},  // NaN
      {GFX3D_REG_ZBT_WDATA_HI, 0x3u, 0x10u, "reserved bits 0x00000010"},
      {GFX3D_REG_ZBT_LANES, 0x3u, 0xF0u, "reserved bits 0x000000f0"},
  };
  for (const Case& c : cases) {
    b.fresh();
    const std::uint64_t soft_resets = b.port.soft_resets;
    b.run([&] {
      b.write(c.offset, c.valid);
      b.write(c.offset, c.bad);
      EXPECT_EQ(b.read(c.offset), c.valid) << b.bank.find(c.offset)->name();
      EXPECT_EQ(b.read(GFX3D_REG_ERROR), GFX3D_ERR_VALUE) << b.bank.find(c.offset)->name();
      EXPECT_EQ(b.read(GFX3D_REG_IRQ_STATUS), GFX3D_IRQ_ERROR);
    });
    EXPECT_EQ(b.port.soft_resets, soft_resets);  // CONTROL's soft reset bit was not applied
    ASSERT_EQ(b.log.size(), 1u) << b.bank.find(c.offset)->name();
    char where[64];
    std::snprintf(where, sizeof where, "%s write of 0x%08x at 0x%08llx", b.bank.find(c.offset)->name(), c.bad,
                  static_cast<unsigned long long>(Bench::base + c.offset));
    EXPECT_NE(b.log[0].find(where), std::string::npos) << b.log[0];
    EXPECT_NE(b.log[0].find(c.reason), std::string::npos) << b.log[0];
  }
}

TEST(RegisterBank, WritesToReadOnlyRegistersAreIgnoredAndSetTheErrorBit) {
  Bench& b = bench();
  b.fresh();
  for (const std::uint32_t offset : kReadOnly) {
    b.log.clear();
    b.run([&] {
      std::uint32_t expected = b.read(offset);
      EXPECT_EQ(b.write_status(offset, 0xA5A5A5A5u), TLM_OK_RESPONSE);
      if (offset == GFX3D_REG_STATUS) {  // STATUS shows the new error
        expected |= GFX3D_STATUS_ERROR | (GFX3D_ERR_RO_WRITE << GFX3D_STATUS_ERRORS_SHIFT);
      }
      EXPECT_EQ(b.read(offset), expected) << "offset 0x" << std::hex << offset;
      EXPECT_EQ(b.read(GFX3D_REG_ERROR), GFX3D_ERR_RO_WRITE);
      b.write(GFX3D_REG_ERROR, GFX3D_ERR_RO_WRITE);
      EXPECT_EQ(b.read(GFX3D_REG_ERROR), 0u);
    });
    ASSERT_EQ(b.log.size(), 1u);
    EXPECT_NE(b.log[0].find(b.bank.find(offset)->name()), std::string::npos) << b.log[0];
    EXPECT_NE(b.log[0].find("read-only"), std::string::npos) << b.log[0];
  }
  EXPECT_EQ(b.bank.registers().size(), kResetValues.size());
}

TEST(RegisterBank, WriteOneToClearRegisters) {
  Bench& b = bench();
  b.fresh();
  b.run([&] {
    // ERROR: two causes set, cleared one at a time; writing 0 clears nothing.
    b.write(GFX3D_REG_CLIP_VOLUME, 3);  // reserved value
    EXPECT_EQ(b.write_status(GFX3D_REG_ID, 0), TLM_OK_RESPONSE);
    EXPECT_EQ(b.read(GFX3D_REG_ERROR), GFX3D_ERR_VALUE | GFX3D_ERR_RO_WRITE);
    EXPECT_EQ(b.read(GFX3D_REG_CLIP_VOLUME), GFX3D_CLIP_PERSPECTIVE);  // 3 was not stored
    b.write(GFX3D_REG_ERROR, 0);
    EXPECT_EQ(b.read(GFX3D_REG_ERROR), GFX3D_ERR_VALUE | GFX3D_ERR_RO_WRITE);
    b.write(GFX3D_REG_ERROR, GFX3D_ERR_VALUE);
    EXPECT_EQ(b.read(GFX3D_REG_ERROR), GFX3D_ERR_RO_WRITE);
    // IRQ_STATUS: both sources pending (error above, frame done below).
    b.write(GFX3D_REG_CONTROL, GFX3D_CONTROL_ENABLE);
    b.write(GFX3D_REG_FRAME_START, 1);
    b.write(GFX3D_REG_FRAME_END, 1);
    b.bank.notify_frame_done();
    EXPECT_EQ(b.read(GFX3D_REG_IRQ_STATUS), GFX3D_IRQ_FRAME_DONE | GFX3D_IRQ_ERROR);
    b.write(GFX3D_REG_IRQ_STATUS, 0);
    EXPECT_EQ(b.read(GFX3D_REG_IRQ_STATUS), GFX3D_IRQ_FRAME_DONE | GFX3D_IRQ_ERROR);
    b.write(GFX3D_REG_IRQ_STATUS, GFX3D_IRQ_FRAME_DONE);
    EXPECT_EQ(b.read(GFX3D_REG_IRQ_STATUS), GFX3D_IRQ_ERROR);
    b.write(GFX3D_REG_IRQ_STATUS, 0xFFFFFFFFu);
    EXPECT_EQ(b.read(GFX3D_REG_IRQ_STATUS), 0u);
  });
}

// ---- error responses -------------------------------------------------------

struct BadAccess {
  const char* what;
  tlm::tlm_command cmd;
  std::uint64_t addr;
  unsigned len;
  bool byte_enables;
  unsigned streaming_width;
  tlm::tlm_response_status expected;
  const char* reason;  // appears in the log line
};

void PrintTo(const BadAccess& p, std::ostream* os) { *os << p.what; }

class RegisterBankBadAccess : public ::testing::TestWithParam<BadAccess> {};

TEST_P(RegisterBankBadAccess, GetsAnErrorResponseAndOneLogLine) {
  const BadAccess& p = GetParam();
  Bench& b = bench();
  b.fresh();
  std::uint32_t color_before = 0;
  unsigned char data[8] = {0x11, 0x22, 0x33, 0x44, 0x55, 0x66, 0x77, 0x88};
  unsigned char enables[8] = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
  tlm::tlm_response_status response = tlm::TLM_INCOMPLETE_RESPONSE;
  std::size_t log_lines = 0;
  b.run([&] {
    color_before = b.read(GFX3D_REG_COLOR);
    log_lines = b.log.size();
    response = b.cpu.access(p.cmd, p.addr, data, p.len, p.byte_enables ? enables : nullptr,
                            p.streaming_width);
  });
  EXPECT_EQ(response, p.expected);
  ASSERT_EQ(b.log.size(), log_lines + 1) << "exactly one log line";
  const std::string& line = b.log.back();
  char addr_text[32];
  std::snprintf(addr_text, sizeof addr_text, "0x%08llx", static_cast<unsigned long long>(p.addr));
  EXPECT_NE(line.find(addr_text), std::string::npos) << line;
  EXPECT_NE(line.find(p.reason), std::string::npos) << line;
  b.run([&] {
    EXPECT_EQ(b.read(GFX3D_REG_ERROR), GFX3D_ERR_BUS);
    EXPECT_EQ(b.read(GFX3D_REG_COLOR), color_before);  // nothing was written
  });
  EXPECT_EQ(b.bank.stats().bus_errors >= 1, true);
}

constexpr std::uint64_t kBase = Bench::base;
INSTANTIATE_TEST_SUITE_P(
    All, RegisterBankBadAccess,
    ::testing::Values(
        BadAccess{"UnmappedHole", tlm::TLM_READ_COMMAND, kBase + 0x01C, 4, false, 0,
                  TLM_ADDRESS_ERROR_RESPONSE, "no register at offset 0x01c"},
        BadAccess{"UnmappedHigh", tlm::TLM_WRITE_COMMAND, kBase + 0xFFC, 4, false, 0,
                  TLM_ADDRESS_ERROR_RESPONSE, "no register at offset 0xffc"},
        BadAccess{"BelowTheBank", tlm::TLM_READ_COMMAND, kBase - 4, 4, false, 0,
                  TLM_ADDRESS_ERROR_RESPONSE, "outside the register bank"},
        BadAccess{"AboveTheBank", tlm::TLM_WRITE_COMMAND, kBase + 0x1000, 4, false, 0,
                  TLM_ADDRESS_ERROR_RESPONSE, "outside the register bank"},
        BadAccess{"Misaligned", tlm::TLM_WRITE_COMMAND, kBase + GFX3D_REG_COLOR + 2, 4, false, 0,
                  TLM_ADDRESS_ERROR_RESPONSE, "misaligned"},
        BadAccess{"OneByte", tlm::TLM_WRITE_COMMAND, kBase + GFX3D_REG_COLOR, 1, false, 0,
                  TLM_BURST_ERROR_RESPONSE, "length 1"},
        BadAccess{"TwoBytes", tlm::TLM_READ_COMMAND, kBase + GFX3D_REG_COLOR, 2, false, 0,
                  TLM_BURST_ERROR_RESPONSE, "length 2"},
        BadAccess{"EightBytes", tlm::TLM_WRITE_COMMAND, kBase + GFX3D_REG_COLOR, 8, false, 0,
                  TLM_BURST_ERROR_RESPONSE, "length 8"},
        BadAccess{"Streaming", tlm::TLM_WRITE_COMMAND, kBase + GFX3D_REG_COLOR, 4, false, 2,
                  TLM_BURST_ERROR_RESPONSE, "streaming width 2"},
        BadAccess{"ByteEnables", tlm::TLM_WRITE_COMMAND, kBase + GFX3D_REG_COLOR, 4, true, 0,
                  TLM_BYTE_ENABLE_ERROR_RESPONSE, "byte enables"}),
    [](const ::testing::TestParamInfo<BadAccess>& param_info) { return std::string(param_info.param.what); });

// ---- matrices, frames, vertices ---------------------------------------------

TEST(RegisterBank, MatrixRowsCommitOnTheFourthWordAndTheRowAdvances) {
  Bench& b = bench();
  b.fresh();
  b.run([&] {
    b.write(GFX3D_REG_MATRIX_SEL, GFX3D_MATRIX_SEL_VALUE(GFX3D_MATRIX_PROJECTION, 0));
    for (unsigned r = 0; r < 4; ++r) {
      for (unsigned c = 0; c < 4; ++c) {
        b.write(GFX3D_REG_MATRIX_DATA(c), bits(10.0f * r + c));
        // Nothing is committed before the row's fourth word.
        EXPECT_EQ(b.port.rows.size(), c == 3 ? r + 1 : r);
      }
      EXPECT_EQ(b.read(GFX3D_REG_MATRIX_SEL),
                GFX3D_MATRIX_SEL_VALUE(GFX3D_MATRIX_PROJECTION, (r + 1) % 4));
    }
    b.write(GFX3D_REG_MATRIX_SEL, GFX3D_MATRIX_SEL_VALUE(GFX3D_MATRIX_SCREEN, 2));
    for (unsigned c = 0; c < 4; ++c) b.write(GFX3D_REG_MATRIX_DATA(c), bits(-1.0f - c));
  });
  ASSERT_EQ(b.port.rows.size(), 5u);
  for (unsigned r = 0; r < 4; ++r) {
    EXPECT_EQ(b.port.rows[r].matrix, MatrixSel::projection);
    EXPECT_EQ(b.port.rows[r].row, r);
    for (unsigned c = 0; c < 4; ++c) EXPECT_EQ(b.port.rows[r].values[c], 10.0f * r + c);
  }
  EXPECT_EQ(b.port.rows[4].matrix, MatrixSel::screen);
  EXPECT_EQ(b.port.rows[4].row, 2u);
  EXPECT_EQ(b.port.rows[4].values, (std::array<float, 4>{-1.0f, -2.0f, -3.0f, -4.0f}));
}

TEST(RegisterBank, FrameStartLatchesTheConfigurationAndVerticesCarryTheColour) {
  Bench& b = bench();
  b.fresh();
  b.run([&] {
    b.write(GFX3D_REG_CONTROL, GFX3D_CONTROL_ENABLE | GFX3D_CONTROL_LINE_STRIP |
                                   GFX3D_CONTROL_NORM_VIEW | GFX3D_CONTROL_NORM_PROJECTION);
    b.write(GFX3D_REG_CLIP_VOLUME, GFX3D_CLIP_PARALLEL);
    b.write(GFX3D_REG_CLIP_ZMIN, bits(-0.125f));
    b.write(GFX3D_REG_BACKGROUND, GFX3D_RGB666(1, 2, 3));
    b.write(GFX3D_REG_FRAME_START, 1);
    EXPECT_EQ(b.read(GFX3D_REG_STATUS), GFX3D_STATUS_BUSY | GFX3D_STATUS_FRAME_ACTIVE);
    b.write(GFX3D_REG_COLOR, GFX3D_RGB666(63, 0, 0));
    b.write(GFX3D_REG_VERTEX_X, bits(1.0f));
    b.write(GFX3D_REG_VERTEX_Y, bits(2.0f));
    b.write(GFX3D_REG_VERTEX_Z, bits(3.0f));
    EXPECT_TRUE(b.port.fifo.empty());  // x, y, z do not push
    b.write(GFX3D_REG_VERTEX_W, bits(4.0f));
    b.write(GFX3D_REG_COLOR, GFX3D_RGB666(0, 63, 0));
    b.write(GFX3D_REG_VERTEX_W, bits(0.5f));  // x, y, z kept from before
    EXPECT_EQ(b.read(GFX3D_REG_STATUS), GFX3D_STATUS_BUSY | GFX3D_STATUS_FRAME_ACTIVE |
                                            (2u << GFX3D_STATUS_FIFO_LEVEL_SHIFT));
    b.write(GFX3D_REG_FRAME_END, 1);
    EXPECT_EQ(b.bank.frame_state(), FrameState::drawing);
    b.port.drain(2);
    EXPECT_EQ(b.read(GFX3D_REG_STATUS), GFX3D_STATUS_BUSY);  // drawing until frame done
    b.bank.notify_frame_done();
    EXPECT_EQ(b.read(GFX3D_REG_STATUS), GFX3D_STATUS_IDLE);
    EXPECT_EQ(b.read(GFX3D_REG_IRQ_STATUS), GFX3D_IRQ_FRAME_DONE);
    EXPECT_EQ(b.read(GFX3D_REG_CNT_FRAMES_DONE), 1u);
    EXPECT_EQ(b.read(GFX3D_REG_ERROR), 0u);
  });
  ASSERT_EQ(b.port.frames_started.size(), 1u);
  const FrameConfig& c = b.port.frames_started[0];
  EXPECT_FALSE(c.mode_2d);
  EXPECT_TRUE(c.line_strip);
  EXPECT_EQ(c.normalize, (std::array<bool, 4>{false, true, true, false}));
  EXPECT_EQ(c.clip_volume, ClipVolume::parallel);
  EXPECT_EQ(c.clip_zmin, -0.125f);
  EXPECT_EQ(c.background, GFX3D_RGB666(1, 2, 3));
  EXPECT_EQ(c.background_word(), (std::uint64_t{GFX3D_RGB666(1, 2, 3)} << 18) | GFX3D_RGB666(1, 2, 3));
  EXPECT_EQ(b.port.frames_ended, 1u);
  ASSERT_EQ(b.port.drained.size(), 2u);
  const HostVertex& v0 = b.port.drained[0];
  const HostVertex& v1 = b.port.drained[1];
  EXPECT_EQ(v0.x, 1.0f);
  EXPECT_EQ(v0.y, 2.0f);
  EXPECT_EQ(v0.z, 3.0f);
  EXPECT_EQ(v0.w, 4.0f);
  EXPECT_EQ(v0.color, GFX3D_RGB666(63, 0, 0));
  EXPECT_EQ(v1.x, 1.0f);
  EXPECT_EQ(v1.w, 0.5f);
  EXPECT_EQ(v1.color, GFX3D_RGB666(0, 63, 0));
}

TEST(RegisterBank, CommandsOutOfSequenceAreRefusedWithTheSequenceError) {
  Bench& b = bench();
  b.fresh();
  b.run([&] {
    b.write(GFX3D_REG_FRAME_START, 1);  // not enabled
    b.write(GFX3D_REG_VERTEX_W, bits(1.0f));  // no frame
    b.write(GFX3D_REG_FRAME_END, 1);  // no frame
    b.write(GFX3D_REG_CONTROL, GFX3D_CONTROL_ENABLE);
    b.write(GFX3D_REG_FRAME_START, 1);
    b.write(GFX3D_REG_FRAME_START, 1);  // frame open
    b.write(GFX3D_REG_FRAME_END, 1);
    b.write(GFX3D_REG_FRAME_START, 1);  // previous frame not done
    b.write(GFX3D_REG_VERTEX_W, bits(1.0f));  // frame closed
    EXPECT_EQ(b.read(GFX3D_REG_ERROR), GFX3D_ERR_SEQUENCE);
    EXPECT_EQ(b.read(GFX3D_REG_IRQ_STATUS), GFX3D_IRQ_ERROR);
  });
  const char* reasons[] = {"FRAME_START write of 0x00000001 at 0x80000080: CONTROL.ENABLE = 0",
                           "VERTEX_W write of 0x3f800000 at 0x8000006c: CONTROL.ENABLE = 0",
                           "FRAME_END write of 0x00000001 at 0x80000084: without an open frame",
                           "FRAME_START write of 0x00000001 at 0x80000080: a frame is open",
                           "previous frame is not done",
                           "after FRAME_END"};
  ASSERT_EQ(b.log.size(), 6u);
  for (unsigned i = 0; i < 6; ++i) EXPECT_NE(b.log[i].find(reasons[i]), std::string::npos) << b.log[i];
  EXPECT_EQ(b.port.frames_started.size(), 1u);
  EXPECT_TRUE(b.port.fifo.empty());
  EXPECT_EQ(b.bank.stats().vertices_refused >= 2, true);
}

TEST(RegisterBank, AFullVertexFifoStallsTheBusAccessAndDropsNothing) {
  Bench& b = bench();
  b.fresh();
  b.port.depth = 3;
  const sc_core::sc_time drain_after(500, sc_core::SC_NS);
  sc_core::sc_time stalled_write_took;
  std::vector<float> pushed;
  b.run([&] {
    b.write(GFX3D_REG_CONTROL, GFX3D_CONTROL_ENABLE);
    b.write(GFX3D_REG_FRAME_START, 1);
    for (int i = 0; i < 3; ++i) {
      b.write(GFX3D_REG_VERTEX_X, bits(static_cast<float>(i)));
      b.write(GFX3D_REG_VERTEX_W, bits(1.0f));
      pushed.push_back(static_cast<float>(i));
    }
    EXPECT_EQ(b.read(GFX3D_REG_STATUS), GFX3D_STATUS_BUSY | GFX3D_STATUS_FRAME_ACTIVE |
                                            GFX3D_STATUS_FIFO_FULL |
                                            (3u << GFX3D_STATUS_FIFO_LEVEL_SHIFT));
    // A drainer takes one vertex 500 ns from now; the fourth push waits for it.
    sc_core::sc_spawn([&] {
      sc_core::wait(drain_after);
      b.port.drain(1);
    });
    b.write(GFX3D_REG_VERTEX_X, bits(3.0f));
    const sc_core::sc_time before = sc_core::sc_time_stamp();
    b.write(GFX3D_REG_VERTEX_W, bits(1.0f));
    pushed.push_back(3.0f);
    stalled_write_took = sc_core::sc_time_stamp() - before;
    b.port.drain(3);
  });
  EXPECT_GE(stalled_write_took, drain_after);
  ASSERT_EQ(b.port.drained.size(), pushed.size());
  for (std::size_t i = 0; i < pushed.size(); ++i) EXPECT_EQ(b.port.drained[i].x, pushed[i]);
  EXPECT_TRUE(b.log.empty());
}

// ---- interrupt ----------------------------------------------------------------

TEST(RegisterBank, InterruptIsGatedByIrqEnableAndClearedByWritingOne) {
  Bench& b = bench();
  b.fresh();
  b.run([&] {
    EXPECT_FALSE(b.irq.read());
    b.write(GFX3D_REG_CONTROL, GFX3D_CONTROL_ENABLE);
    b.write(GFX3D_REG_FRAME_START, 1);
    b.write(GFX3D_REG_FRAME_END, 1);
    b.bank.notify_frame_done();  // raised while disabled: status only
    b.settle();
    EXPECT_FALSE(b.irq.read());
    EXPECT_EQ(b.read(GFX3D_REG_IRQ_STATUS), GFX3D_IRQ_FRAME_DONE);
    b.write(GFX3D_REG_IRQ_ENABLE, GFX3D_IRQ_FRAME_DONE);  // enabling a pending source raises
    EXPECT_TRUE(b.irq.read());
    b.write(GFX3D_REG_IRQ_ENABLE, GFX3D_IRQ_ERROR);  // masked again
    EXPECT_FALSE(b.irq.read());
    b.write(GFX3D_REG_IRQ_ENABLE, GFX3D_IRQ_MASK);
    EXPECT_TRUE(b.irq.read());
    b.write(GFX3D_REG_IRQ_STATUS, GFX3D_IRQ_FRAME_DONE);  // write one to clear
    EXPECT_FALSE(b.irq.read());
    // An error raises the line through IRQ_STATUS.ERROR.
    b.bank.notify_accelerator_error("test: rasterizer overrun");
    b.settle();
    EXPECT_TRUE(b.irq.read());
    EXPECT_EQ(b.read(GFX3D_REG_ERROR), GFX3D_ERR_ACCEL);
    b.write(GFX3D_REG_IRQ_STATUS, GFX3D_IRQ_ERROR);
    EXPECT_FALSE(b.irq.read());
    // A bus error too.
    EXPECT_EQ(b.write_status(0x01C, 0), TLM_ADDRESS_ERROR_RESPONSE);
    EXPECT_TRUE(b.irq.read());
    // Soft reset drops it.
    b.write(GFX3D_REG_CONTROL, GFX3D_CONTROL_SOFT_RESET);
    EXPECT_FALSE(b.irq.read());
  });
  ASSERT_EQ(b.log.size(), 2u);
  EXPECT_NE(b.log[0].find("rasterizer overrun"), std::string::npos);
}

// ---- debug transport, ZBT window, counters, log ---------------------------------

TEST(RegisterBank, TransportDbgHasNoSideEffectsAndStopsAtAHole) {
  Bench& b = bench();
  b.fresh();
  b.run([&] {
    b.write(GFX3D_REG_ZBT_ADDR, 5);
  });
  b.port.zbt[5] = 0xABCDEF012ull;
  const std::uint64_t reads_before = b.bank.stats().reads;
  const std::uint64_t zbt_accesses_before = b.port.zbt_accesses;
  std::uint32_t words[8] = {};
  b.run([&] {
    // ID, VERSION, CONTROL in one debug read.
    EXPECT_EQ(b.cpu.debug(tlm::TLM_READ_COMMAND, Bench::base, reinterpret_cast<unsigned char*>(words), 12), 12u);
    // ERROR, IRQ_ENABLE, IRQ_STATUS, then the hole at 0x01C stops it.
    EXPECT_EQ(b.cpu.debug(tlm::TLM_READ_COMMAND, Bench::base + GFX3D_REG_ERROR,
                          reinterpret_cast<unsigned char*>(words + 3), 20),
              12u);
    // ZBT_DATA: shows its last value without a ZBT access.
    std::uint32_t zbt_word = 1;
    EXPECT_EQ(b.cpu.debug(tlm::TLM_READ_COMMAND, Bench::base + GFX3D_REG_ZBT_DATA,
                          reinterpret_cast<unsigned char*>(&zbt_word), 4),
              4u);
    EXPECT_EQ(zbt_word, 0u);
    // Debug writes: storage of read/write registers, no callbacks.
    std::uint32_t color = 0x1234;
    EXPECT_EQ(b.cpu.debug(tlm::TLM_WRITE_COMMAND, Bench::base + GFX3D_REG_COLOR,
                          reinterpret_cast<unsigned char*>(&color), 4),
              4u);
    std::uint32_t w = bits(2.0f);
    EXPECT_EQ(b.cpu.debug(tlm::TLM_WRITE_COMMAND, Bench::base + GFX3D_REG_VERTEX_W,
                          reinterpret_cast<unsigned char*>(&w), 4),
              4u);
    std::uint32_t soft_reset = GFX3D_CONTROL_SOFT_RESET | GFX3D_CONTROL_ENABLE;
    EXPECT_EQ(b.cpu.debug(tlm::TLM_WRITE_COMMAND, Bench::base + GFX3D_REG_CONTROL,
                          reinterpret_cast<unsigned char*>(&soft_reset), 4),
              4u);
    std::uint32_t ro = 7;
    EXPECT_EQ(b.cpu.debug(tlm::TLM_WRITE_COMMAND, Bench::base + GFX3D_REG_STATUS,
                          reinterpret_cast<unsigned char*>(&ro), 4),
              0u);  // read-only: not written
    EXPECT_EQ(b.cpu.debug(tlm::TLM_READ_COMMAND, Bench::base + 2, reinterpret_cast<unsigned char*>(&ro), 4),
              0u);  // misaligned
  });
  EXPECT_EQ(words[0], GFX3D_ID_VALUE);
  EXPECT_EQ(words[1], GFX3D_VERSION_VALUE);
  EXPECT_EQ(words[2], GFX3D_CONTROL_RESET);
  EXPECT_EQ(b.bank.stats().reads, reads_before);  // debug accesses are not bus reads
  EXPECT_EQ(b.port.zbt_accesses, zbt_accesses_before);
  EXPECT_EQ(b.bank.color.value, 0x1234u);
  EXPECT_TRUE(b.port.fifo.empty());  // the debug write to VERTEX_W pushed nothing
  EXPECT_EQ(b.bank.control.value, GFX3D_CONTROL_ENABLE);  // stored, no soft reset
  EXPECT_EQ(b.bank.zbt_addr.value, 5u);
  EXPECT_TRUE(b.log.empty());
}

TEST(RegisterBank, ZbtWindowReadsAndWrites36BitWordsWithLanesAndAutoIncrement) {
  Bench& b = bench();
  b.fresh();
  b.port.zbt[10] = 0xFFFFFFFFFull;
  b.run([&] {
    b.write(GFX3D_REG_ZBT_ADDR, 10);
    b.write(GFX3D_REG_ZBT_LANES, GFX3D_ZBT_LANES_PIXEL0);  // low pixel only
    b.write(GFX3D_REG_ZBT_WDATA_HI, 0x0);
    b.write(GFX3D_REG_ZBT_DATA, 0x00012345u);
    EXPECT_EQ(b.read(GFX3D_REG_ZBT_ADDR), 11u);
    b.write(GFX3D_REG_ZBT_LANES, 0xF);
    b.write(GFX3D_REG_ZBT_WDATA_HI, 0xA);
    b.write(GFX3D_REG_ZBT_DATA, 0x87654321u);  // word 11
    b.write(GFX3D_REG_ZBT_ADDR, 10);
    EXPECT_EQ(b.read(GFX3D_REG_ZBT_DATA), 0xFFFD2345u);  // bits 17:0 replaced
    EXPECT_EQ(b.read(GFX3D_REG_ZBT_RDATA_HI), 0xFu);
    EXPECT_EQ(b.read(GFX3D_REG_ZBT_DATA), 0x87654321u);
    EXPECT_EQ(b.read(GFX3D_REG_ZBT_RDATA_HI), 0xAu);
    EXPECT_EQ(b.read(GFX3D_REG_ZBT_ADDR), 12u);
    // Beyond the ZBT (1024 words in the fake): error, read 0, nothing written.
    b.write(GFX3D_REG_ZBT_ADDR, 1024);
    EXPECT_EQ(b.read(GFX3D_REG_ZBT_DATA), 0u);
    b.write(GFX3D_REG_ZBT_DATA, 1);
    EXPECT_EQ(b.read(GFX3D_REG_ZBT_ADDR), 1024u);
    EXPECT_EQ(b.read(GFX3D_REG_ERROR), GFX3D_ERR_ZBT_RANGE);
  });
  EXPECT_EQ(b.port.zbt[10], 0xFFFFD2345ull);
  EXPECT_EQ(b.port.zbt[11], 0xA87654321ull);
  EXPECT_EQ(b.log.size(), 2u);
}

TEST(RegisterBank, CountersShowThePipelinesCountsModulo2To32) {
  Bench& b = bench();
  b.fresh();
  b.port.counts = Counters{1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  b.port.counts.pixels_written = 0x100000007ull;  // wraps
  b.run([&] {
    EXPECT_EQ(b.read(GFX3D_REG_CNT_VERTICES_IN), 1u);
    EXPECT_EQ(b.read(GFX3D_REG_CNT_LINES_IN), 2u);
    EXPECT_EQ(b.read(GFX3D_REG_CNT_LINES_DRAWN), 3u);
    EXPECT_EQ(b.read(GFX3D_REG_CNT_LINES_CLIPPED), 4u);
    EXPECT_EQ(b.read(GFX3D_REG_CNT_LINES_REJECTED), 5u);
    EXPECT_EQ(b.read(GFX3D_REG_CNT_PIXELS_WRITTEN), 7u);
    EXPECT_EQ(b.read(GFX3D_REG_CNT_FLOAT_OVERFLOW), 7u);
    EXPECT_EQ(b.read(GFX3D_REG_CNT_FLOAT_UNDERFLOW), 8u);
    EXPECT_EQ(b.read(GFX3D_REG_CNT_FLOAT_INVALID), 9u);
    EXPECT_EQ(b.read(GFX3D_REG_CNT_FLOAT_DIV_BY_ZERO), 10u);
  });
}

TEST(RegisterBank, AccessLogHasOneLinePerAccessWithTimeNameAndValue) {
  Bench& b = bench();
  b.fresh();
  const std::uint64_t writes_before = b.bank.stats().writes;
  const std::uint64_t color_writes_before = b.bank.color.writes();
  gfx::log::apply("regs=debug");  // what vp run --log-regs sets
  b.run([&] {
    b.write(GFX3D_REG_COLOR, 0xABCD);
    b.read(GFX3D_REG_COLOR);
    b.write(GFX3D_REG_VERTEX_X, 0x3FC00000u);  // 1.5f
    b.write(GFX3D_REG_CLIP_ZMIN, 0xBDCCCCCDu);  // -0.1f
  });
  gfx::log::apply("regs=warn");
  ASSERT_EQ(b.log.size(), 4u);
  EXPECT_NE(b.log[0].find(" W COLOR"), std::string::npos) << b.log[0];
  EXPECT_NE(b.log[0].find("0x0000abcd"), std::string::npos) << b.log[0];
  EXPECT_EQ(b.log[0].find('('), std::string::npos) << "COLOR is no float: " << b.log[0];
  EXPECT_NE(b.log[1].find(" R COLOR"), std::string::npos) << b.log[1];
  // One time unit throughout: ns with three decimals, whatever the time.
  for (std::size_t k = 0; k < b.accesses.size(); ++k) {
    const std::string t = fmt::format("{:.3f} ns ", b.accesses[k].time.to_seconds() * 1e9);
    EXPECT_NE(b.log[k].find(t), std::string::npos) << b.log[k] << " has not " << t;
  }
  EXPECT_NE(b.log[2].find("0x3fc00000 (1.5)"), std::string::npos) << "a float register decoded: " << b.log[2];
  EXPECT_NE(b.log[3].find("0xbdcccccd (-0.1)"), std::string::npos) << b.log[3];
  ASSERT_EQ(b.accesses.size(), 4u);
  EXPECT_TRUE(b.accesses[0].write);
  EXPECT_EQ(b.accesses[0].offset, GFX3D_REG_COLOR);
  EXPECT_LT(b.accesses[0].time, b.accesses[1].time);
  EXPECT_EQ(b.bank.stats().writes, writes_before + 3);
  EXPECT_EQ(b.bank.color.writes(), color_writes_before + 1);
}

}  // namespace
}  // namespace gfx::register_bank::test
