/* SPDX-License-Identifier: Apache-2.0 */
/* hal_test_firmware.h: a small C firmware program that exercises the HAL
 * (Xil_Out32, Xil_In32, gfx_hal_wait_for_interrupt), for the CPU tests. */
#ifndef HAL_TEST_FIRMWARE_H
#define HAL_TEST_FIRMWARE_H

#include "xil_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Writes 0x100 + i to base + 4 i (i = 0..7), reads base + 0x40 into v,
 * writes v + 1 to base + 0x44, waits for the interrupt, writes 0xD0E to
 * base + 0x48. Returns v & 0x7FFF. */
int hal_test_program(UINTPTR base);

/* Waits for the interrupt twice, then writes 1 to base. Returns 7. */
int hal_test_wait_twice(UINTPTR base);

#ifdef __cplusplus
}
#endif

#endif /* HAL_TEST_FIRMWARE_H */
