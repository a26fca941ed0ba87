/* SPDX-License-Identifier: Apache-2.0 */
/* xil_io_baremetal.c: the bare-metal HAL back end: volatile pointer
 * accesses, and a sleep instruction to wait for an interrupt. Freestanding
 * C99: no C library. The same code runs on the virtual platform's RV32
 * instruction-set simulator, whose memory map (the config's) puts the
 * register bank and the scene image where xparameters.h says. */
#include "gfx3d_scene.h"
#include "gfx_hal.h"
#include "xil_io.h"
#include "xparameters.h"

u32 Xil_In32(UINTPTR Addr) { return *(volatile u32*)Addr; }

void Xil_Out32(UINTPTR Addr, u32 Value) { *(volatile u32*)Addr = Value; }

/* Sleeps until an interrupt is pending. The caller re-checks the device in a
 * loop, so a spurious wake-up (or a target without a sleep instruction,
 * where this returns at once and the loop polls) is harmless. */
void gfx_hal_wait_for_interrupt(void) {
#if defined(__riscv)
  __asm__ volatile("wfi" ::: "memory");
#elif defined(__MICROBLAZE__) || defined(__microblaze__)
  __asm__ volatile("mbar 16" ::: "memory");
#endif
}

/* The image behind the header at XPAR_SCENE_IMAGE_BASEADDR, if its magic is
 * there. On a board that region must exist (a loader puts the image there). */
const struct gfx3d_scene_image* gfx3d_scene(void) {
  const struct gfx3d_scene_header* h = (const struct gfx3d_scene_header*)(UINTPTR)XPAR_SCENE_IMAGE_BASEADDR;
  if (h->magic != GFX3D_SCENE_MAGIC) return NULL;
  return (const struct gfx3d_scene_image*)(const void*)(h + 1);
}
