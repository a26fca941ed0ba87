/* SPDX-License-Identifier: Apache-2.0 */
/* xil_io.h: memory-mapped I/O in the shape of the Xilinx standalone BSP.
 *
 * Two back ends implement these functions (link exactly one):
 *   hal/vp/         each access is a TLM-2.0 transaction issued by the
 *                   virtual platform's CPU model (gfx::cpu::Cpu);
 *   hal/baremetal/  volatile pointer accesses on the real processor.
 * Unlike the BSP (static inline functions), these are out-of-line so that
 * the same driver object code works with either back end. */
#ifndef XIL_IO_H
#define XIL_IO_H

#include "xil_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Reads the 32-bit word at Addr (4-byte aligned). */
u32 Xil_In32(UINTPTR Addr);

/* Writes Value to the 32-bit word at Addr (4-byte aligned). */
void Xil_Out32(UINTPTR Addr, u32 Value);

#ifdef __cplusplus
}
#endif

#endif /* XIL_IO_H */
