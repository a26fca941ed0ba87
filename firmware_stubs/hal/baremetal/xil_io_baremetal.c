/* xil_io_baremetal.c: the bare-metal HAL back end: volatile pointer
 * accesses, and a sleep instruction to wait for an interrupt. Freestanding
 * C99: no C library. */
#include "gfx_hal.h"
#include "xil_io.h"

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
