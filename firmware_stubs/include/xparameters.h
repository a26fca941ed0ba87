/* SPDX-License-Identifier: Apache-2.0 */
/* xparameters.h: base addresses, sizes, clocks and interrupt numbers of the
 * gfx3d system, in the shape the Xilinx standalone BSP generates.
 *
 * One MicroBlaze-like CPU, one gfx3d accelerator (register bank plus its
 * window onto the ZBT frame buffer, see gfx3d_regs.h) and one interrupt line
 * from the accelerator to the CPU. The virtual platform's defaults match
 * these values; a platform built with another base address passes it to the
 * driver (gfx3d_init) instead of relying on XPAR_GFX3D_0_BASEADDR. */
#ifndef XPARAMETERS_H
#define XPARAMETERS_H

/* CPU */
#define XPAR_CPU_CORE_CLOCK_FREQ_HZ 100000000U

/* Local memory (the MicroBlaze's LMB block RAM): code, data and stack of a
 * bare-metal firmware (firmware_stubs/cross/link.ld). The virtual platform's
 * platform.cpu.memory_base and memory_bytes default to the same. */
#define XPAR_LMB_BRAM_0_BASEADDR 0x00000000U
#define XPAR_LMB_BRAM_0_HIGHADDR 0x0000FFFFU

/* Where the scene image is placed for the firmware (gfx3d_scene(),
 * gfx3d_scene.h): a read-only memory region whose size the image gives. The
 * virtual platform's platform.cpu.scene_base defaults to it; a firmware for
 * another address is compiled with -DXPAR_SCENE_IMAGE_BASEADDR=... */
#ifndef XPAR_SCENE_IMAGE_BASEADDR
#define XPAR_SCENE_IMAGE_BASEADDR 0x10000000U
#endif

/* gfx3d accelerator: a 4 KiB register bank. The ZBT is reached through the
 * bank's ZBT window registers (GFX3D_REG_ZBT_*), not mapped directly. */
#define XPAR_GFX3D_NUM_INSTANCES 1U
#define XPAR_GFX3D_0_DEVICE_ID 0U
#ifndef XPAR_GFX3D_0_BASEADDR
#define XPAR_GFX3D_0_BASEADDR 0x80000000U
#endif
#define XPAR_GFX3D_0_HIGHADDR (XPAR_GFX3D_0_BASEADDR + 0x00000FFFU)
#define XPAR_GFX3D_0_ZBT_WORDS 262144U /* 256 K words of 36 bits */
#define XPAR_GFX3D_0_WIDTH 320U
#define XPAR_GFX3D_0_HEIGHT 240U

/* Interrupts. The accelerator has one level-sensitive interrupt output,
 * wired to input 0 of the CPU's interrupt controller; its two sources are
 * bits of the accelerator's IRQ_STATUS register. */
#define XPAR_INTC_0_GFX3D_0_VEC_ID 0U
#define XPAR_GFX3D_0_IRQ_FRAME_DONE 0U /* IRQ_STATUS bit: frame drawn */
#define XPAR_GFX3D_0_IRQ_ERROR 1U      /* IRQ_STATUS bit: ERROR set */

#endif /* XPARAMETERS_H */
