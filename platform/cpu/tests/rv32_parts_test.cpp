// SPDX-License-Identifier: Apache-2.0
// The RV32 simulator's parts that need no simulation: the decoding that
// finds a faulting load or store (its base register and offset, each
// compressed and full encoding), ElfImage on the example firmware's RV32
// build (entry, segments, function symbols) and on bytes that are not an
// executable, and the scene image in the target's layout (header, pointers
// into the region, every field where gfx3d_scene.h puts it under ILP32).
#include <cstring>

#include <gtest/gtest.h>

#include "../src/rv32_decode.h"
#include "gfx/config/input_error.h"
#include "gfx/cpu/elf_image.h"
#include "gfx/cpu/firmware.h"
#include "gfx/cpu/scene_image.h"

namespace gfx::cpu {
namespace {

TEST(Rv32Decode, LengthsAndMemoryOperands) {
  EXPECT_EQ(rv32::length(0x4501), 2u);   // c.li a0, 0
  EXPECT_EQ(rv32::length(0x0073), 4u);   // low half of ecall
  // lw a0, -8(s1): imm -8, rs1 x9, opcode 0x03
  const auto lw = rv32::memory_operand(0xff84a503u);
  ASSERT_TRUE(lw);
  EXPECT_EQ(lw->base, 9u);
  EXPECT_EQ(lw->offset, -8);
  // sw a1, 12(t0): S-type, imm 12 split 7 + 5 bits
  const auto sw = rv32::memory_operand(0x00b2a623u);
  ASSERT_TRUE(sw);
  EXPECT_EQ(sw->base, 5u);
  EXPECT_EQ(sw->offset, 12);
  // c.lw a0, 4(a1) = 0x41c8; c.sw a0, 64(a1) = 0xc1a8
  const auto clw = rv32::memory_operand(0x41c8u);
  ASSERT_TRUE(clw);
  EXPECT_EQ(clw->base, 11u);
  EXPECT_EQ(clw->offset, 4);
  const auto csw = rv32::memory_operand(0xc1a8u);
  ASSERT_TRUE(csw);
  EXPECT_EQ(csw->base, 11u);
  EXPECT_EQ(csw->offset, 64);
  // c.lwsp a0, 8(sp) = 0x4522; c.swsp ra, 28(sp) = 0xce06
  const auto lwsp = rv32::memory_operand(0x4522u);
  ASSERT_TRUE(lwsp);
  EXPECT_EQ(lwsp->base, 2u);
  EXPECT_EQ(lwsp->offset, 8);
  const auto swsp = rv32::memory_operand(0xce06u);
  ASSERT_TRUE(swsp);
  EXPECT_EQ(swsp->base, 2u);
  EXPECT_EQ(swsp->offset, 28);
  EXPECT_FALSE(rv32::memory_operand(0x00000013u));  // addi x0, x0, 0
  EXPECT_FALSE(rv32::memory_operand(0x0505u));      // c.addi a0, 1
  EXPECT_FALSE(rv32::memory_operand(rv32::kWfi));
}

TEST(ElfImage, TheExampleFirmwaresRv32Build) {
  const auto elf = example_rv32_elf();
  ASSERT_FALSE(elf->segments().empty());
  const auto start = elf->symbol("_start"), exit = elf->symbol("_exit"), main = elf->symbol("main");
  ASSERT_TRUE(start && exit && main);
  EXPECT_EQ(elf->entry(), *start);
  EXPECT_EQ(elf->function_at(*exit), "_exit");
  EXPECT_EQ(elf->function_at(*main + 2), "main");
  EXPECT_EQ(elf->function_at(0x90000000u), "");
  for (const ElfSegment& s : elf->segments()) EXPECT_LE(s.bytes.size(), s.mem_size);
}

TEST(ElfImage, BytesThatAreNoRv32ExecutableAreBadInputNamingTheFile) {
  const unsigned char text[] = "hello";
  EXPECT_THROW(ElfImage::from_memory(text, sizeof text, "t.bin"), config::InputError);
  try {
    const auto elf = example_rv32_elf();
    std::vector<unsigned char> bytes(64);
    ElfImage::from_memory(bytes.data(), bytes.size(), "zeros.elf");
    FAIL() << "zeros accepted";
  } catch (const config::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("zeros.elf: not an ELF file", 0), 0u) << e.what();
  }
}

std::uint32_t word(const std::vector<std::uint8_t>& b, std::uint32_t base, std::uint32_t addr) {
  std::uint32_t v;
  std::memcpy(&v, &b.at(addr - base), 4);
  return v;
}

TEST(SceneImage, Rv32LayoutHasTheHeaderAndPointersIntoTheRegion) {
  program::SceneProgram p;
  program::SceneObject ob;
  ob.positions = {{1.0f, 2.0f, 3.0f}, {4.0f, 5.0f, 6.0f}};
  ob.edges = {{0u, 1u}};
  ob.strips = {{0u, 1u}};
  p.objects.push_back(ob);
  program::FrameSetup f;
  f.view[2][3] = -3.0f;
  f.background = 7u;
  f.color_2d = 9u;
  program::ObjectSetup os;
  os.color = 5u;
  f.objects.push_back(os);
  p.frames = {f, f};
  p.lines_2d = {{10, 20, 30, 40}};
  p.primitive = program::Primitive::line_strip;
  const std::uint32_t base = 0x10000000u;
  const std::vector<std::uint8_t> b = rv32_scene_image(p, base);
  ASSERT_EQ(b.size() % 4, 0u);
  EXPECT_EQ(word(b, base, base), GFX3D_SCENE_MAGIC);
  EXPECT_EQ(word(b, base, base + 4), b.size());
  const std::uint32_t img = base + 8;
  EXPECT_EQ(word(b, base, img + 0), 2u);    // frame_count
  EXPECT_EQ(word(b, base, img + 28), 1u);   // line2d_count
  EXPECT_EQ(word(b, base, img + 36), 1u);   // object_count
  EXPECT_EQ(word(b, base, img + 44), 1u);   // line_strip
  const std::uint32_t objects = word(b, base, img + 40), frames = word(b, base, img + 24);
  for (std::uint32_t ptr : {objects, frames, word(b, base, img + 32)}) {
    EXPECT_GE(ptr, img + 48);
    EXPECT_LT(ptr, base + b.size());
  }
  EXPECT_EQ(word(b, base, objects + 0), 2u);  // vertex_count
  EXPECT_EQ(word(b, base, objects + 4), 1u);  // edge_count
  float z1;
  const std::uint32_t z_bits = word(b, base, word(b, base, objects + 8) + 20);  // positions[5]
  std::memcpy(&z1, &z_bits, 4);
  EXPECT_EQ(z1, 6.0f);
  EXPECT_EQ(word(b, base, word(b, base, objects + 12) + 4), 1u);  // edges[1]
  const std::uint32_t frame1 = frames + 280;
  float v23;
  const std::uint32_t v_bits = word(b, base, frame1 + 64 + 4 * (2 * 4 + 3));  // view[2][3]
  std::memcpy(&v23, &v_bits, 4);
  EXPECT_EQ(v23, -3.0f);
  EXPECT_EQ(word(b, base, frame1 + 260), 7u);  // background
  EXPECT_EQ(word(b, base, frame1 + 272), 9u);  // color_2d
  EXPECT_EQ(word(b, base, word(b, base, frame1 + 276) + 64), 5u);  // objects[0].color
}

}  // namespace
}  // namespace gfx::cpu
