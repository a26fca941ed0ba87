/* SPDX-License-Identifier: Apache-2.0 */
/* xil_io_vp.c: the virtual platform's HAL back end. Every access goes to
 * the CPU model bound with gfx_hal_vp_bind (see gfx_hal_vp.h). Host code:
 * may use the C library. */
#include "gfx_hal_vp.h"

#include <stdio.h>
#include <stdlib.h>

#include "gfx3d_scene.h"
#include "gfx_hal.h"
#include "xil_io.h"

static const struct gfx_hal_vp_ops* g_bound_ops;

void gfx_hal_vp_bind(const struct gfx_hal_vp_ops* ops) { g_bound_ops = ops; }

const struct gfx_hal_vp_ops* gfx_hal_vp_bound(void) { return g_bound_ops; }

uint32_t gfx_hal_vp_abi(void) { return GFX_HAL_VP_ABI; }

static const struct gfx_hal_vp_ops* bound_or_abort(const char* call, UINTPTR addr) {
  if (g_bound_ops == NULL) {
    fprintf(stderr,
            "gfx_hal_vp: %s(0x%08lx) called with no CPU model bound (firmware must run on a "
            "gfx::cpu::Cpu thread)\n",
            call, (unsigned long)addr);
    abort();
  }
  return g_bound_ops;
}

u32 Xil_In32(UINTPTR Addr) {
  const struct gfx_hal_vp_ops* ops = bound_or_abort("Xil_In32", Addr);
  return ops->read32(ops->context, Addr);
}

void Xil_Out32(UINTPTR Addr, u32 Value) {
  const struct gfx_hal_vp_ops* ops = bound_or_abort("Xil_Out32", Addr);
  ops->write32(ops->context, Addr, Value);
}

void gfx_hal_wait_for_interrupt(void) {
  const struct gfx_hal_vp_ops* ops = bound_or_abort("gfx_hal_wait_for_interrupt", 0);
  ops->wait_for_interrupt(ops->context);
}

const struct gfx3d_scene_image* gfx3d_scene(void) {
  const struct gfx_hal_vp_ops* ops = bound_or_abort("gfx3d_scene", 0);
  return ops->scene != NULL ? ops->scene(ops->context) : NULL;
}
