/* SPDX-License-Identifier: Apache-2.0 */
/* crt0.S: minimal start-up for the bare-metal RV32 build (MicroBlaze V is
 * RISC-V): set the global pointer and the stack, zero .bss, call main, then
 * _exit(main's return value). _exit sleeps forever; the virtual platform's
 * instruction-set simulator ends the firmware there and reads the exit code
 * from a0 (firmware may also call _exit itself). */
  .section .text.init, "ax"
  .globl _start
_start:
  .option push
  .option norelax
  la gp, __global_pointer$
  .option pop
  la sp, __stack_top
  la t0, __bss_start
  la t1, __bss_end
1:
  bgeu t0, t1, 2f
  sw zero, 0(t0)
  addi t0, t0, 4
  j 1b
2:
  call main
  tail _exit

  .globl _exit
  .type _exit, @function
_exit:
  wfi
  j _exit
  .size _exit, . - _exit
