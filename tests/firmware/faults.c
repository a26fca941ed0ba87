/* SPDX-License-Identifier: Apache-2.0 */
/* faults.c: RV32 firmware that breaks the processor's rules after one
 * register access: FAULT_BUS_ERROR stores to an address no region maps,
 * FAULT_ILLEGAL executes an illegal instruction, FAULT_EXIT returns 3. */
#include "gfx3d.h"
#include "xparameters.h"

int main(void) {
  gfx3d_dev dev;
  int rc = gfx3d_init(&dev, XPAR_GFX3D_0_BASEADDR);
  if (rc != GFX3D_OK) return rc;
#if defined(FAULT_BUS_ERROR)
  *(volatile u32*)0x40000000U = 1U;
#elif defined(FAULT_ILLEGAL) && defined(__riscv)
  __asm__ volatile(".word 0xffffffff");
#endif
  return 3;
}
