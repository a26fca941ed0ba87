/* SPDX-License-Identifier: Apache-2.0 */
/* gfx_hal_vp.h: how the virtual platform's CPU model plugs into the C HAL.
 *
 * The firmware calls Xil_In32 / Xil_Out32 / gfx_hal_wait_for_interrupt /
 * gfx3d_scene; the vp back end forwards each call to the operations table
 * bound here. The C++ CPU model (gfx::cpu::Cpu) binds its table while its
 * SC_THREAD runs firmware and turns each call into a TLM-2.0 transaction on
 * its initiator socket (or a wait on its irq input).
 *
 * The binding is one process-wide pointer, not thread-local: SystemC
 * threads are coroutines on one OS thread, so thread_local could not tell
 * two CPU threads apart. Instead the CPU model rebinds its own table before
 * returning from every callback (every place where its thread can have been
 * suspended and another CPU's firmware have run), so firmware code always
 * runs with its own CPU bound. Calling the HAL with nothing bound prints one
 * line and aborts.
 *
 * Host firmware as a shared object (firmware_stubs/build-firmware host)
 * carries its own copy of this back end: vp finds the object's
 * gfx_hal_vp_bind and gfx_hal_vp_abi with dlsym and binds its table there.
 * GFX_HAL_VP_ABI changes whenever the table does, so an object built against
 * another table is refused instead of called wrongly. */
#ifndef GFX_HAL_VP_H
#define GFX_HAL_VP_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define GFX_HAL_VP_ABI 2U

struct gfx3d_scene_image;

struct gfx_hal_vp_ops {
  void* context; /* passed back to every operation (the CPU model) */
  uint32_t (*read32)(void* context, uintptr_t addr);
  void (*write32)(void* context, uintptr_t addr, uint32_t value);
  void (*wait_for_interrupt)(void* context);
  /* The scene image (host pointers), or NULL: what gfx3d_scene() returns. */
  const struct gfx3d_scene_image* (*scene)(void* context);
};

/* Binds ops (NULL unbinds). The table must outlive the binding. */
void gfx_hal_vp_bind(const struct gfx_hal_vp_ops* ops);

/* The table bound now, or NULL. */
const struct gfx_hal_vp_ops* gfx_hal_vp_bound(void);

/* GFX_HAL_VP_ABI as this back end was compiled. */
uint32_t gfx_hal_vp_abi(void);

#ifdef __cplusplus
}
#endif

#endif /* GFX_HAL_VP_H */
