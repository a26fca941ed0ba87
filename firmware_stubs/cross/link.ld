/* SPDX-License-Identifier: Apache-2.0 */
/* link.ld: the bare-metal memory map: 64 KiB of local memory at 0 (the
 * MicroBlaze's LMB block RAM) for code, data and stack. The accelerator's
 * registers are at XPAR_GFX3D_0_BASEADDR, outside this memory. */
OUTPUT_ARCH(riscv)
ENTRY(_start)
MEMORY { LMB (rwx) : ORIGIN = 0x00000000, LENGTH = 64K }
SECTIONS {
  .text : { *(.text.init) *(.text .text.*) } > LMB
  .rodata : { *(.rodata .rodata.* .srodata .srodata.*) } > LMB
  .data : { *(.data .data.* .sdata .sdata.*) } > LMB
  __global_pointer$ = ADDR(.data) + 0x800;
  .bss (NOLOAD) : {
    __bss_start = .;
    *(.sbss .sbss.* .bss .bss.* COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > LMB
  __stack_top = ORIGIN(LMB) + LENGTH(LMB);
  /DISCARD/ : { *(.comment) *(.riscv.attributes) }
}
