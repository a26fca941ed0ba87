// SPDX-License-Identifier: Apache-2.0
// ElfImage: libelf reads the headers, the segments and the symbol table of a
// file held in memory (so a truncated file is found by bounds, not by a
// read that fails half-way).
#include "gfx/cpu/elf_image.h"

#include <gelf.h>
#include <libelf.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <memory>

#include <fmt/format.h>

#include "gfx/config/input_error.h"

namespace gfx::cpu {

namespace {

[[noreturn]] void fail(const std::string& name, const std::string& message) {
  throw config::InputError(name, 0, "", message);
}

std::vector<char> read_all(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) fail(path, "cannot open the firmware file");
  return std::vector<char>(std::istreambuf_iterator<char>(f), {});
}

std::string machine_name(unsigned machine, unsigned elf_class) {
  switch (machine) {
    case EM_RISCV: return elf_class == ELFCLASS64 ? "64-bit RISC-V" : "RISC-V";
    case EM_X86_64: return "x86-64";
    case EM_386: return "x86";
    case EM_AARCH64: return "AArch64";
    case EM_ARM: return "ARM";
    case EM_MICROBLAZE: return "MicroBlaze";
    default: return fmt::format("machine {}", machine);
  }
}

struct ElfCloser {
  void operator()(Elf* e) const { elf_end(e); }
};

}  // namespace

ElfImage ElfImage::from_file(const std::string& path) {
  const std::vector<char> bytes = read_all(path);
  ElfImage image;
  image.name_ = path;
  image.read(bytes.data(), bytes.size());
  return image;
}

ElfImage ElfImage::from_memory(const void* data, std::size_t size, const std::string& name) {
  ElfImage image;
  image.name_ = name;
  image.read(data, size);
  return image;
}

void ElfImage::read(const void* data, std::size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  if (size < 4 || bytes[0] != 0x7f || bytes[1] != 'E' || bytes[2] != 'L' || bytes[3] != 'F')
    fail(name_, "not an ELF file (an RV32 executable or a host .so is expected)");
  if (size < sizeof(Elf32_Ehdr)) fail(name_, fmt::format("truncated: {} bytes, shorter than an ELF header", size));
  elf_version(EV_CURRENT);
  // elf_memory takes a non-const image but only reads it (ELF_C_READ).
  std::vector<char> copy(static_cast<const char*>(data), static_cast<const char*>(data) + size);
  std::unique_ptr<Elf, ElfCloser> elf(elf_memory(copy.data(), copy.size()));
  if (!elf || elf_kind(elf.get()) != ELF_K_ELF) fail(name_, "not an ELF file libelf can read");
  GElf_Ehdr eh;
  if (!gelf_getehdr(elf.get(), &eh)) fail(name_, std::string("bad ELF header: ") + elf_errmsg(-1));
  const unsigned cls = gelf_getclass(elf.get());
  if (eh.e_machine != EM_RISCV || cls != ELFCLASS32)
    fail(name_, fmt::format("an ELF for {}, not RV32: the platform's processor is 32-bit RISC-V (build it with "
                            "firmware_stubs/build-firmware rv32)",
                            machine_name(eh.e_machine, cls)));
  if (eh.e_ident[EI_DATA] != ELFDATA2LSB) fail(name_, "a big-endian ELF: RV32 is little-endian");
  if (eh.e_type == ET_REL) fail(name_, "a relocatable object (.o), not an executable: link it (firmware_stubs/build-firmware rv32)");
  if (eh.e_type != ET_EXEC)
    fail(name_, fmt::format("ELF type {}, not an executable (ET_EXEC): build it with firmware_stubs/build-firmware rv32",
                            eh.e_type));
  size_t phnum = 0;
  if (elf_getphdrnum(elf.get(), &phnum) != 0) fail(name_, "truncated: the program headers cannot be read");
  // The header's own count (libelf counts only the headers the file holds).
  if (eh.e_phnum != PN_XNUM) phnum = eh.e_phnum;
  if (eh.e_phoff + static_cast<std::uint64_t>(phnum) * eh.e_phentsize > size)
    fail(name_, fmt::format("truncated: the program headers end at byte {}, the file has {}",
                            eh.e_phoff + static_cast<std::uint64_t>(phnum) * eh.e_phentsize, size));
  for (size_t i = 0; i < phnum; ++i) {
    GElf_Phdr ph;
    if (!gelf_getphdr(elf.get(), static_cast<int>(i), &ph)) fail(name_, "truncated: a program header cannot be read");
    if (ph.p_type != PT_LOAD || ph.p_memsz == 0) continue;
    if (ph.p_offset + ph.p_filesz > size)
      fail(name_, fmt::format("truncated: segment {} ends at byte {}, the file has {}", i, ph.p_offset + ph.p_filesz,
                              size));
    if (ph.p_filesz > ph.p_memsz || ph.p_vaddr + ph.p_memsz > 0x100000000ull)
      fail(name_, fmt::format("segment {} does not fit a 32-bit address space", i));
    ElfSegment s;
    s.addr = static_cast<std::uint32_t>(ph.p_vaddr);
    s.mem_size = static_cast<std::uint32_t>(ph.p_memsz);
    s.bytes.assign(bytes + ph.p_offset, bytes + ph.p_offset + ph.p_filesz);
    s.executable = (ph.p_flags & PF_X) != 0;
    segments_.push_back(std::move(s));
  }
  if (segments_.empty()) fail(name_, "no loadable segment: nothing to run");
  entry_ = static_cast<std::uint32_t>(eh.e_entry);
  const bool entry_ok = std::any_of(segments_.begin(), segments_.end(), [&](const ElfSegment& s) {
    return s.executable && entry_ >= s.addr && entry_ - s.addr < s.mem_size;
  });
  if (!entry_ok)
    fail(name_, fmt::format("no entry point: 0x{:08x} is in no loadable executable segment", entry_));

  // Symbols: optional (a stripped firmware runs, its PCs are not named).
  for (Elf_Scn* scn = elf_nextscn(elf.get(), nullptr); scn; scn = elf_nextscn(elf.get(), scn)) {
    GElf_Shdr sh;
    if (!gelf_getshdr(scn, &sh) || sh.sh_type != SHT_SYMTAB || sh.sh_entsize == 0) continue;
    if (sh.sh_offset + sh.sh_size > size) continue;
    Elf_Data* d = elf_getdata(scn, nullptr);
    if (!d) continue;
    const std::size_t n = sh.sh_size / sh.sh_entsize;
    for (std::size_t k = 0; k < n; ++k) {
      GElf_Sym sym;
      if (!gelf_getsym(d, static_cast<int>(k), &sym)) break;
      const unsigned type = GELF_ST_TYPE(sym.st_info);
      if (type != STT_FUNC && type != STT_OBJECT && type != STT_NOTYPE) continue;
      const char* nm = elf_strptr(elf.get(), sh.sh_link, sym.st_name);
      if (!nm || !*nm || sym.st_shndx == SHN_UNDEF) continue;
      symbols_.push_back(Symbol{static_cast<std::uint32_t>(sym.st_value), static_cast<std::uint32_t>(sym.st_size),
                                nm, type == STT_FUNC});
    }
  }
  std::sort(symbols_.begin(), symbols_.end(), [](const Symbol& a, const Symbol& b) { return a.addr < b.addr; });
}

std::string ElfImage::function_at(std::uint32_t addr) const {
  const Symbol* best = nullptr;
  for (const Symbol& s : symbols_) {
    if (s.addr > addr) break;
    if (!s.function) continue;
    if (s.size > 0 && addr - s.addr >= s.size) continue;
    best = &s;
  }
  return best ? best->name : std::string();
}

std::optional<std::uint32_t> ElfImage::symbol(const std::string& name) const {
  for (const Symbol& s : symbols_)
    if (s.name == name) return s.addr;
  return std::nullopt;
}

void check_shared_object_file(const std::string& path) {
  const std::vector<char> bytes = read_all(path);
  elf_version(EV_CURRENT);
  std::vector<char> copy(bytes);
  std::unique_ptr<Elf, ElfCloser> elf(elf_memory(copy.data(), copy.size()));
  GElf_Ehdr eh;
  if (!elf || elf_kind(elf.get()) != ELF_K_ELF || !gelf_getehdr(elf.get(), &eh))
    fail(path, fmt::format("truncated: {} bytes, shorter than an ELF header", bytes.size()));
  const std::uint64_t ph_end = eh.e_phoff + std::uint64_t{eh.e_phnum} * eh.e_phentsize;
  if (ph_end > bytes.size())
    fail(path, fmt::format("truncated: the program headers end at byte {}, the file has {}", ph_end, bytes.size()));
  // dlopen maps each loadable segment from the file: a page past its end
  // would be a SIGBUS when the loader touches it, not an error it returns.
  for (int i = 0; i < eh.e_phnum; ++i) {
    GElf_Phdr ph;
    if (!gelf_getphdr(elf.get(), i, &ph)) fail(path, "truncated: a program header cannot be read");
    if (ph.p_type == PT_LOAD && ph.p_offset + ph.p_filesz > bytes.size())
      fail(path, fmt::format("truncated: segment {} ends at byte {}, the file has {}", i, ph.p_offset + ph.p_filesz,
                              bytes.size()));
  }
}

FirmwareFileKind firmware_file_kind(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  unsigned char h[20] = {};
  f.read(reinterpret_cast<char*>(h), sizeof h);
  if (f.gcount() < static_cast<std::streamsize>(sizeof h) || h[0] != 0x7f || h[1] != 'E' || h[2] != 'L' || h[3] != 'F')
    return FirmwareFileKind::other;
  const unsigned type = h[16] | (h[17] << 8), machine = h[18] | (h[19] << 8);  // little-endian hosts and RV32
  if (machine == EM_RISCV && h[EI_CLASS] == ELFCLASS32) return FirmwareFileKind::rv32_elf;
#if defined(__x86_64__)
  if (machine == EM_X86_64 && type == ET_DYN) return FirmwareFileKind::host_shared_object;
#elif defined(__aarch64__)
  if (machine == EM_AARCH64 && type == ET_DYN) return FirmwareFileKind::host_shared_object;
#endif
  (void)type;
  return FirmwareFileKind::other;
}

}  // namespace gfx::cpu
