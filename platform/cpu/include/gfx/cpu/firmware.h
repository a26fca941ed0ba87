// SPDX-License-Identifier: Apache-2.0
// Which firmware a run has, decided and checked before anything runs:
//
//   vp run --firmware FILE, else platform.cpu.firmware (a path relative to
//   the config), else the example firmware (`example`), which draws the
//   config's scene on platform.cpu.isa: host (linked into vp) or rv32 (its
//   RV32 build, linked into vp as an ELF image and run on the ISS).
//   An RV32 ELF runs on the instruction-set simulator; a host shared object
//   (firmware_stubs/build-firmware host) is loaded with dlopen and runs on
//   the host-code CPU through its own copy of the vp HAL.
//
// Bad input is a config::InputError (exit 2, one line): a missing file, one
// that is neither an RV32 executable nor a host .so (elf_image.h says how),
// an ELF whose segments are not all in the local memory, a .so without
// main or the vp HAL (or of another HAL ABI), a truncated .so (checked
// before dlopen, which would die of SIGBUS on it), a user firmware at fidelity
// reference (no firmware runs there), memory regions that overlap, and the
// example's RV32 build on a memory map other than the one xparameters.h
// gave it.
#pragma once

#include <memory>
#include <string>

#include "gfx/config/config.h"
#include "gfx/cpu/elf_image.h"
#include "gfx_hal_vp.h"

namespace gfx::cpu {

// A loaded host firmware .so (dlclose when the last user goes).
struct SharedObject {
  void* handle = nullptr;
  int (*main)(void) = nullptr;
  void (*bind)(const gfx_hal_vp_ops*) = nullptr;
  ~SharedObject();
};

struct FirmwareSpec {
  enum class Kind { example, elf, shared_object };
  Kind kind = Kind::example;
  config::Isa isa = config::Isa::host;  // of the processor that runs it
  std::string path;                     // elf, shared_object: the file
  std::shared_ptr<const ElfImage> elf;  // rv32 (the example's or the file's)
  std::shared_ptr<const SharedObject> so;

  // A firmware the user brought (it may draw what the scene does not say).
  bool user() const { return kind != Kind::example; }
  // What stats.json and messages call it: "example", or the file.
  std::string name() const { return user() ? path : "example"; }
};

// `option` is vp run --firmware ("" if not given).
FirmwareSpec resolve_firmware(const config::Config& cfg, const std::string& option);

// vp run --gdb PORT (-1: none) with this firmware: InputError unless it
// runs on the RV32 instruction-set simulator.
void check_debuggable(const FirmwareSpec& firmware, int gdb_port);

// The example firmware's RV32 build, as linked into vp.
std::shared_ptr<const ElfImage> example_rv32_elf();

}  // namespace gfx::cpu
