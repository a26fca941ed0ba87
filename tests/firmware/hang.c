/* SPDX-License-Identifier: Apache-2.0 */
/* hang.c: a firmware that forgets FRAME_END and waits for its frame:
 * HANG_POLL set polls IRQ_STATUS (the run ends at platform.max_sim_time_ms),
 * else it sleeps on the interrupt (a deadlock: nothing can raise it). */
#include "gfx3d.h"
#include "xparameters.h"

#ifndef HANG_POLL
#define HANG_POLL 0
#endif

int main(void) {
  gfx3d_dev dev;
  static const float a[3] = {0.1f, 0.2f, 0.3f}, b[3] = {0.4f, 0.5f, 0.6f};
  int rc = gfx3d_init(&dev, XPAR_GFX3D_0_BASEADDR);
  if (rc != GFX3D_OK) return rc;
  gfx3d_frame_start(&dev);
  gfx3d_line(&dev, a, b);
  /* gfx3d_frame_end(&dev) forgotten */
  return gfx3d_wait_frame_done(&dev, HANG_POLL ? GFX3D_WAIT_POLL : GFX3D_WAIT_IRQ);
}
