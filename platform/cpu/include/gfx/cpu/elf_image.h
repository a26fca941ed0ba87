// SPDX-License-Identifier: Apache-2.0
// An RV32 firmware executable read with libelf: its loadable segments, its
// entry point and its function symbols (to name the function a PC is in).
//
// Accepted: a 32-bit little-endian RISC-V ELF executable (ET_EXEC) whose
// entry point lies in a loadable, executable segment. Anything else is bad
// input, one line naming the file (config::InputError, no line or key):
// not an ELF, another class or machine (a 64-bit RISC-V build, an x86-64
// program), a relocatable object or shared object, a file that ends before
// its headers or a segment's bytes (truncated), no loadable segment, or no
// entry in one.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace gfx::cpu {

struct ElfSegment {
  std::uint32_t addr = 0;            // p_vaddr
  std::uint32_t mem_size = 0;        // p_memsz (bytes past the file's are zero)
  std::vector<std::uint8_t> bytes;   // p_filesz bytes from the file
  bool executable = false;
};

class ElfImage {
 public:
  // Throws config::InputError ("NAME: ...") for anything but an RV32 executable.
  static ElfImage from_file(const std::string& path);
  static ElfImage from_memory(const void* data, std::size_t size, const std::string& name);

  const std::string& name() const { return name_; }
  std::uint32_t entry() const { return entry_; }
  const std::vector<ElfSegment>& segments() const { return segments_; }

  // The function symbol whose [value, value + size) holds addr (or, for
  // symbols without a size, the nearest one below it in the same segment);
  // "" if none.
  std::string function_at(std::uint32_t addr) const;
  // A symbol's value by name (functions and objects).
  std::optional<std::uint32_t> symbol(const std::string& name) const;

 private:
  struct Symbol {
    std::uint32_t addr = 0, size = 0;
    std::string name;
    bool function = false;
  };
  std::string name_;
  std::uint32_t entry_ = 0;
  std::vector<ElfSegment> segments_;
  std::vector<Symbol> symbols_;  // sorted by address

  void read(const void* data, std::size_t size);
};

// What a firmware file holds, from its ELF header (no further checks):
// an RV32 program for the instruction-set simulator, a host shared object
// (dlopen), or something else.
enum class FirmwareFileKind { rv32_elf, host_shared_object, other };
FirmwareFileKind firmware_file_kind(const std::string& path);

// A host shared object's headers and loadable segments all in the file
// (before dlopen, which would die of SIGBUS on a truncated one); throws
// config::InputError ("PATH: truncated: ...") otherwise.
void check_shared_object_file(const std::string& path);

}  // namespace gfx::cpu
