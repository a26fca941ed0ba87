/* SPDX-License-Identifier: Apache-2.0 */
/* example_rv32_elf.c: the example firmware's RV32 build (made by the normal
 * build with firmware_stubs/build-firmware rv32) linked into vp as bytes:
 * gfx_example_rv32_elf .. gfx_example_rv32_elf_end. GFX_EXAMPLE_RV32_ELF is
 * its path, a string literal from CMake. */
__asm__(".section .rodata\n"
        ".balign 16\n"
        ".globl gfx_example_rv32_elf\n"
        "gfx_example_rv32_elf:\n"
        ".incbin \"" GFX_EXAMPLE_RV32_ELF "\"\n"
        ".globl gfx_example_rv32_elf_end\n"
        "gfx_example_rv32_elf_end:\n"
        ".previous\n");
