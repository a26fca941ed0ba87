// SPDX-License-Identifier: Apache-2.0
// resolve_firmware: the firmware file named by the command line or the
// config, checked (ELF loaded, .so opened) before the run.
#include "gfx/cpu/firmware.h"

#include <dlfcn.h>

#include <filesystem>

#include <fmt/format.h>

#include "xparameters.h"

// The example firmware's RV32 build (src/example_rv32_elf.c).
extern "C" const unsigned char gfx_example_rv32_elf[];
extern "C" const unsigned char gfx_example_rv32_elf_end[];

namespace gfx::cpu {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& file, const std::string& message) {
  throw config::InputError(file, 0, "", message);
}

std::shared_ptr<const SharedObject> open_shared_object(const std::string& path) {
  check_shared_object_file(path);
  auto so = std::make_shared<SharedObject>();
  const std::string p = path.find('/') == std::string::npos ? "./" + path : path;
  so->handle = dlopen(p.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!so->handle) fail(path, fmt::format("cannot load the shared object: {}", dlerror()));
  so->main = reinterpret_cast<int (*)(void)>(dlsym(so->handle, "main"));
  so->bind = reinterpret_cast<void (*)(const gfx_hal_vp_ops*)>(dlsym(so->handle, "gfx_hal_vp_bind"));
  auto abi = reinterpret_cast<std::uint32_t (*)(void)>(dlsym(so->handle, "gfx_hal_vp_abi"));
  if (!so->main) fail(path, "no main (the firmware's entry is int main(void))");
  if (!so->bind || !abi)
    fail(path, "no vp HAL (gfx_hal_vp_bind, gfx_hal_vp_abi): build it with firmware_stubs/build-firmware host");
  if (abi() != GFX_HAL_VP_ABI)
    fail(path, fmt::format("built against vp HAL ABI {}, this vp has {}: rebuild it with firmware_stubs/build-firmware host",
                           abi(), GFX_HAL_VP_ABI));
  return so;
}

struct Region {
  const char* key;
  std::uint64_t base, end;
};

// Local memory, scene image and register bank must not overlap; every ELF
// segment lies in the local memory.
void check_memory_map(const config::Config& cfg, const ElfImage* elf, const std::string& elf_name) {
  const config::Cpu& c = cfg.platform.cpu;
  const Region regions[] = {
      {"platform.cpu.memory_base", c.memory_base, std::uint64_t{c.memory_base} + c.memory_bytes},
      {"platform.cpu.scene_base", c.scene_base, std::uint64_t{c.scene_base} + 4096},
      {"platform.register_base", cfg.platform.register_base, std::uint64_t{cfg.platform.register_base} + 0x1000}};
  for (const Region& a : regions)
    for (const Region& b : regions)
      if (&a < &b && a.base < b.end && b.base < a.end)
        throw cfg.error_at(cfg.origins.count(b.key) || !cfg.origins.count(a.key) ? b.key : a.key, fmt::format("the RV32 memory map overlaps: [0x{:08x}, 0x{:08x}) ({}) and [0x{:08x}, "
                                              "0x{:08x}) ({})",
                                              a.base, a.end, a.key, b.base, b.end, b.key));
  if (std::uint64_t{c.memory_base} + c.memory_bytes > 0x100000000ull)
    throw cfg.error_at("platform.cpu.memory_bytes", "the local memory ends beyond the 32-bit address space");
  if (!elf) return;
  for (const ElfSegment& s : elf->segments())
    if (s.addr < c.memory_base || std::uint64_t{s.addr} + s.mem_size > std::uint64_t{c.memory_base} + c.memory_bytes)
      fail(elf_name, fmt::format("segment [0x{:08x}, 0x{:08x}) is outside the local memory [0x{:08x}, 0x{:08x}) "
                                 "(platform.cpu.memory_base, memory_bytes)",
                                 s.addr, std::uint64_t{s.addr} + s.mem_size, c.memory_base,
                                 std::uint64_t{c.memory_base} + c.memory_bytes));
}

}  // namespace

SharedObject::~SharedObject() {
  if (handle) dlclose(handle);
}

std::shared_ptr<const ElfImage> example_rv32_elf() {
  static const auto elf = std::make_shared<const ElfImage>(ElfImage::from_memory(
      gfx_example_rv32_elf, static_cast<std::size_t>(gfx_example_rv32_elf_end - gfx_example_rv32_elf),
      "the example firmware's RV32 build"));
  return elf;
}

void check_debuggable(const FirmwareSpec& firmware, int gdb_port) {
  if (gdb_port >= 0 && firmware.isa != config::Isa::rv32)
    fail("vp run", "--gdb needs an RV32 firmware (an ELF, or platform.cpu.isa=rv32); debug host firmware with "
                   "gdb --args build/vp run ...");
}

FirmwareSpec resolve_firmware(const config::Config& cfg, const std::string& option) {
  FirmwareSpec spec;
  const bool from_option = !option.empty();
  const std::string named = from_option ? option : cfg.platform.cpu.firmware;
  const bool reference = cfg.platform.fidelity == config::Fidelity::reference;
  if (named == "example" && !from_option) {
    spec.isa = cfg.platform.cpu.isa;
    if (reference) return spec;  // the reference pipeline draws the scene itself
    if (spec.isa == config::Isa::rv32) {
      if (cfg.platform.register_base != XPAR_GFX3D_0_BASEADDR || cfg.platform.cpu.scene_base != XPAR_SCENE_IMAGE_BASEADDR)
        throw cfg.error_at(cfg.platform.register_base != XPAR_GFX3D_0_BASEADDR ? "platform.register_base"
                                                                               : "platform.cpu.scene_base",
                           fmt::format("the example firmware's RV32 build is compiled for the register bank at 0x{:08x} "
                                       "and the scene image at 0x{:08x} (xparameters.h); build your own with "
                                       "firmware_stubs/build-firmware rv32 -DXPAR_GFX3D_0_BASEADDR=... for another map",
                                       XPAR_GFX3D_0_BASEADDR, XPAR_SCENE_IMAGE_BASEADDR));
      spec.elf = example_rv32_elf();
      check_memory_map(cfg, spec.elf.get(), spec.elf->name());
    }
    return spec;
  }
  // A file: --firmware relative to the working directory, the key to the config.
  spec.path = from_option ? option : cfg.resolve_path(named);
  if (reference) {
    const std::string why = "no firmware runs at platform.fidelity reference (set lt, at or cycle)";
    if (from_option) fail("vp run", "--firmware " + option + ": " + why);
    throw cfg.error_at("platform.cpu.firmware", why);
  }
  std::error_code ec;
  if (!fs::exists(spec.path, ec)) {
    if (from_option) fail(spec.path, "no such firmware file (vp run --firmware)");
    throw cfg.error_at("platform.cpu.firmware",
                       fmt::format("no firmware file {} (the path is relative to the config's folder)", spec.path));
  }
  if (fs::is_directory(spec.path, ec)) fail(spec.path, "a folder, not a firmware file");
  if (firmware_file_kind(spec.path) == FirmwareFileKind::host_shared_object) {
    spec.kind = FirmwareSpec::Kind::shared_object;
    spec.isa = config::Isa::host;
    spec.so = open_shared_object(spec.path);
    return spec;
  }
  spec.kind = FirmwareSpec::Kind::elf;
  spec.isa = config::Isa::rv32;
  spec.elf = std::make_shared<const ElfImage>(ElfImage::from_file(spec.path));
  check_memory_map(cfg, spec.elf.get(), spec.path);
  return spec;
}

}  // namespace gfx::cpu
