/* SPDX-License-Identifier: Apache-2.0 */
/* draw_scene.h: the example firmware that draws a scene image's edges, one
 * frame per gfx3d_frame_params entry (C99). */
#ifndef DRAW_SCENE_H
#define DRAW_SCENE_H

#include "gfx3d.h"
#include "gfx3d_scene.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Checks the scene (every edge index < vertex_count, arrays present):
 * GFX3D_OK or GFX3D_E_INVALID. */
int draw_scene_check(const struct gfx3d_scene_image* scene);

/* Draws every frame of scene on the accelerator at base; waits for each
 * frame by interrupt or polling. GFX3D_OK, or the first error (nothing is
 * drawn if the scene is invalid). */
int draw_scene(const struct gfx3d_scene_image* scene, UINTPTR base, enum gfx3d_wait_mode wait);

/* draw_scene at XPAR_GFX3D_0_BASEADDR, by interrupt. */
int draw_scene_main(const struct gfx3d_scene_image* scene);

/* The example firmware's whole program (examples/example_main.c's main):
 * draws the scene image the platform placed (gfx3d_scene()) with
 * draw_scene_main; GFX3D_E_INVALID when there is none. */
int draw_scene_firmware(void);

#ifdef __cplusplus
}
#endif

#endif /* DRAW_SCENE_H */
