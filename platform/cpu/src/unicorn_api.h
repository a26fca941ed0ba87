// SPDX-License-Identifier: Apache-2.0
// Unicorn's functions, loaded when the first RV32 simulator is made rather
// than when vp starts: libunicorn.so (QEMU's TCG for every architecture,
// about 80,000 relocations) costs about 19 ms of CPU at every process start,
// a fifth of a whole reference run of the sphere, while most runs use host
// firmware and never emulate an instruction. The header gives the types and
// constants; the library is opened with dlopen on first use.
#pragma once

#include <unicorn/unicorn.h>

namespace gfx::cpu::unicorn {

struct Api {
  decltype(&::uc_open) open;
  decltype(&::uc_close) close;
  decltype(&::uc_strerror) strerror;
  decltype(&::uc_mem_map_ptr) mem_map_ptr;
  decltype(&::uc_mmio_map) mmio_map;
  decltype(&::uc_mem_read) mem_read;
  decltype(&::uc_mem_write) mem_write;
  decltype(&::uc_reg_read) reg_read;
  decltype(&::uc_reg_write) reg_write;
  decltype(&::uc_hook_add) hook_add;
  decltype(&::uc_hook_del) hook_del;
  decltype(&::uc_emu_start) emu_start;
  decltype(&::uc_emu_stop) emu_stop;
  decltype(&::uc_ctl) ctl;
};

// The library's file name as the dynamic linker looks it up (its soname).
const char* library_name();

// Opens the library on the first call and resolves every function; throws
// std::runtime_error naming the library and the dynamic linker's reason when
// it cannot (the process goes on: only an RV32 run needs it).
const Api& api();

}  // namespace gfx::cpu::unicorn
