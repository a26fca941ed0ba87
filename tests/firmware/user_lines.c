/* SPDX-License-Identifier: Apache-2.0 */
/* user_lines.c: a user's own firmware, not drawing the config's scene: per
 * frame a wireframe box in 3D (its own matrices, no gfx3d_scene()) and a
 * fan of 2D lines in 2D mode; three frames, the box moving. Built both
 * ways (RV32 ELF and host .so) by the normal build; the frames must agree. */
#include "gfx3d.h"
#include "xparameters.h"

static const float box[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
static const u32 box_edges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                     {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

int main(void) {
  gfx3d_dev dev;
  u32 frame, e;
  /* The clipper works in view space, Foley's canonical perspective volume
   * (|x|, |y| <= -z, -1 <= z <= z_min): the view matrix puts the box there
   * (turned 30 degrees about y, 0.6 in front of the eye), the projection
   * divides by w = -z, the screen matrix maps [-1, 1] to the pixels. */
  float world[4][4] = {{0.2f, 0, 0, 0}, {0, 0.2f, 0, 0}, {0, 0, 0.2f, 0}, {0, 0, 0, 1}};
  static const float view[4][4] = {{0.866f, 0, 0.5f, 0}, {0, 1, 0, 0}, {-0.5f, 0, 0.866f, -0.6f}, {0, 0, 0, 1}};
  static const float projection[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, -1, 0}};
  static const float screen[4][4] = {{160, 0, 0, 160}, {0, -120, 0, 120}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  int rc = gfx3d_init(&dev, XPAR_GFX3D_0_BASEADDR);
  if (rc != GFX3D_OK) return rc;
  for (frame = 0; frame < 3U; ++frame) {
    world[0][3] = -0.3f + 0.3f * (float)frame; /* the box moves right, out of the volume */
    gfx3d_set_mode(&dev, GFX3D_CONTROL_NORM_PROJECTION);
    gfx3d_load_matrix(&dev, GFX3D_MATRIX_WORLD, (const float(*)[4])world);
    gfx3d_load_matrix(&dev, GFX3D_MATRIX_VIEW, view);
    gfx3d_load_matrix(&dev, GFX3D_MATRIX_PROJECTION, projection);
    gfx3d_load_matrix(&dev, GFX3D_MATRIX_SCREEN, screen);
    gfx3d_set_clip_volume(&dev, GFX3D_CLIP_PERSPECTIVE, -0.1f);
    gfx3d_set_color(&dev, GFX3D_RGB666(63, 40, 0));
    gfx3d_set_background(&dev, GFX3D_RGB666(0, 0, 8 * frame));
    gfx3d_frame_start(&dev);
    for (e = 0; e < 12U; ++e) gfx3d_line(&dev, box[box_edges[e][0]], box[box_edges[e][1]]);
    gfx3d_wait_idle(&dev); /* then 2D mode inside the frame */
    gfx3d_set_mode(&dev, GFX3D_CONTROL_MODE_2D);
    gfx3d_set_color(&dev, GFX3D_RGB666(0, 63, 20));
    for (e = 0; e < 16U; ++e) {
      gfx3d_vertex(&dev, 10.0f, 230.0f, 0.0f, 1.0f);
      gfx3d_vertex(&dev, 20.0f * (float)e, 10.0f + 5.0f * (float)frame, 0.0f, 1.0f);
    }
    gfx3d_frame_end(&dev);
    rc = gfx3d_wait_frame_done(&dev, frame % 2U ? GFX3D_WAIT_POLL : GFX3D_WAIT_IRQ);
    if (rc != GFX3D_OK) return rc;
  }
  return 0;
}
