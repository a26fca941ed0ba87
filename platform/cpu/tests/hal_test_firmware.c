/* SPDX-License-Identifier: Apache-2.0 */
/* hal_test_firmware.c: see hal_test_firmware.h. Compiled as C99. */
#include "hal_test_firmware.h"

#include "gfx_hal.h"
#include "xil_io.h"

int hal_test_program(UINTPTR base) {
  u32 i;
  u32 v;
  for (i = 0; i < 8U; ++i) Xil_Out32(base + 4U * i, 0x100U + i);
  v = Xil_In32(base + 0x40U);
  Xil_Out32(base + 0x44U, v + 1U);
  gfx_hal_wait_for_interrupt();
  Xil_Out32(base + 0x48U, 0xD0EU);
  return (int)(v & 0x7FFFU);
}

int hal_test_wait_twice(UINTPTR base) {
  gfx_hal_wait_for_interrupt();
  gfx_hal_wait_for_interrupt();
  Xil_Out32(base, 1U);
  return 7;
}
