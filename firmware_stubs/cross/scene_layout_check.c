/* SPDX-License-Identifier: Apache-2.0 */
/* scene_layout_check.c: compiled with the RV32 cross compiler (no code):
 * fails the build if the target's layout of gfx3d_scene.h is not the one
 * the virtual platform serialises (platform/cpu/src/scene_image.cpp). */
#include <stddef.h>

#include "gfx3d_scene.h"

#define GFX3D_LAYOUT(name, cond) typedef char gfx3d_layout_##name[(cond) ? 1 : -1]

GFX3D_LAYOUT(header, sizeof(struct gfx3d_scene_header) == 8);
GFX3D_LAYOUT(image, sizeof(struct gfx3d_scene_image) == 48);
GFX3D_LAYOUT(image_frames, offsetof(struct gfx3d_scene_image, frames) == 24);
GFX3D_LAYOUT(image_lines, offsetof(struct gfx3d_scene_image, lines_2d) == 32);
GFX3D_LAYOUT(image_objects, offsetof(struct gfx3d_scene_image, objects) == 40);
GFX3D_LAYOUT(image_strip, offsetof(struct gfx3d_scene_image, line_strip) == 44);
GFX3D_LAYOUT(object, sizeof(struct gfx3d_object) == 28);
GFX3D_LAYOUT(object_edges, offsetof(struct gfx3d_object, edges) == 12);
GFX3D_LAYOUT(object_indices, offsetof(struct gfx3d_object, strip_indices) == 24);
GFX3D_LAYOUT(params, sizeof(struct gfx3d_object_params) == 68);
GFX3D_LAYOUT(params_color, offsetof(struct gfx3d_object_params, color) == 64);
GFX3D_LAYOUT(frame, sizeof(struct gfx3d_frame_params) == 280);
GFX3D_LAYOUT(frame_view, offsetof(struct gfx3d_frame_params, view) == 64);
GFX3D_LAYOUT(frame_color, offsetof(struct gfx3d_frame_params, color) == 256);
GFX3D_LAYOUT(frame_zmin, offsetof(struct gfx3d_frame_params, clip_zmin) == 268);
GFX3D_LAYOUT(frame_objects, offsetof(struct gfx3d_frame_params, objects) == 276);
