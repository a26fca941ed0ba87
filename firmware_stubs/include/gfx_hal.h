/* SPDX-License-Identifier: Apache-2.0 */
/* gfx_hal.h: the one HAL call the Xilinx BSP has no simple form for:
 * sleeping until an interrupt (on the MicroBlaze `mbar 16` with the
 * interrupt controller set up; on RISC-V `wfi`).
 *
 * gfx_hal_wait_for_interrupt() returns once the processor's interrupt line
 * is (or may be) high; it may also return spuriously, so callers re-check
 * the device's status register in a loop. On the virtual platform it blocks
 * the firmware thread until the CPU model's irq input is high (at once if it
 * already is). Interrupts are level-sensitive: the caller clears the source
 * (IRQ_STATUS, write one to clear) before waiting again. */
#ifndef GFX_HAL_H
#define GFX_HAL_H

#ifdef __cplusplus
extern "C" {
#endif

void gfx_hal_wait_for_interrupt(void);

#ifdef __cplusplus
}
#endif

#endif /* GFX_HAL_H */
