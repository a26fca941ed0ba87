// SPDX-License-Identifier: Apache-2.0
// Unicorn is opened when the RV32 simulator first needs it, not when a
// program linked with the CPU models starts (vp, this test): a run with host
// firmware never pays for loading it. Its own executable, so that no other
// test has made a simulator in the process before it looks.
#include <dlfcn.h>

#include <cstdint>

#include <gtest/gtest.h>

#include "../src/unicorn_api.h"

namespace gfx::cpu {
namespace {

bool loaded(const char* name) {
  void* h = dlopen(name, RTLD_NOW | RTLD_NOLOAD);
  if (h == nullptr) return false;
  dlclose(h);  // the reference RTLD_NOLOAD took
  return true;
}

TEST(UnicornLoad, NotAtStartOnlyWhenFirstUsedAndThenItRuns) {
  const char* name = unicorn::library_name();
  EXPECT_FALSE(loaded(name)) << name << " is loaded before anything asked for it (linked again?)";
  const unicorn::Api& uc = unicorn::api();
  EXPECT_TRUE(loaded(name));
  EXPECT_EQ(&uc, &unicorn::api()) << "loaded once";

  // An engine from the loaded functions: a RISCV32 core that runs `addi a0, zero, 42`.
  uc_engine* engine = nullptr;
  ASSERT_EQ(uc.open(UC_ARCH_RISCV, UC_MODE_RISCV32, &engine), UC_ERR_OK);
  alignas(4096) static std::uint8_t memory[4096] = {};
  const std::uint32_t addi = 0x02a00513u;  // addi a0, zero, 42
  for (int i = 0; i < 4; ++i) memory[i] = static_cast<std::uint8_t>(addi >> (8 * i));
  ASSERT_EQ(uc.mem_map_ptr(engine, 0, sizeof memory, UC_PROT_ALL, memory), UC_ERR_OK);
  ASSERT_EQ(uc.emu_start(engine, 0, 4, 0, 1), UC_ERR_OK);
  std::uint32_t a0 = 0;
  ASSERT_EQ(uc.reg_read(engine, UC_RISCV_REG_A0, &a0), UC_ERR_OK);
  EXPECT_EQ(a0, 42u);
  EXPECT_STREQ(uc.strerror(UC_ERR_OK), "OK (UC_ERR_OK)");
  EXPECT_EQ(uc.close(engine), UC_ERR_OK);
}

}  // namespace
}  // namespace gfx::cpu
