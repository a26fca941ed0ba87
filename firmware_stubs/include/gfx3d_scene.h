/* SPDX-License-Identifier: Apache-2.0 */
/* gfx3d_scene.h: the scene image the example firmware draws (C99).
 *
 * Plain data in the processor's memory, prepared by the host: the virtual
 * platform builds it from the config's scene and places it in the
 * processor's memory, where gfx3d_scene() finds it (the firmware reads it
 * directly, like the MicroBlaze reading its local memory: those reads are
 * not register accesses). For host-compiled firmware the image holds host
 * pointers; on the RV32 instruction-set simulator it is laid out for the
 * target (ILP32: 32-bit pointers) at XPAR_SCENE_IMAGE_BASEADDR
 * (xparameters.h), behind a struct gfx3d_scene_header. Firmware may also
 * link an image in. Nothing here is computed by the firmware: every matrix
 * is given per frame, so the firmware needs no maths library.
 *
 * Matrices are float[4][4], row-major: m[r][c] is row r, column c, and row r
 * is what gets written to the accelerator as matrix row r (MATRIX_SEL row r,
 * MATRIX_DATA0..3 = m[r][0..3]); the matrix multiplies column vectors.
 *
 * A scene has one or more objects (object_count; 0 = the one object given
 * by vertex_count, edge_count, positions and edges, drawn with each frame's
 * world and color). Per frame the firmware draws the objects in order; for
 * each after the first it waits for the pipeline to drain (gfx3d_wait_idle)
 * and loads that object's world matrix and colour, since the accelerator
 * has no in-band state (gfx3d_regs.h, "Drain"). With line_strip set it
 * streams each object's strips in CONTROL.LINE_STRIP mode, a STRIP_RESTART
 * before every strip but the frame's first. */
#ifndef GFX3D_SCENE_H
#define GFX3D_SCENE_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* What changes from frame to frame. */
/* An object's world matrix and colour in one frame. */
struct gfx3d_object_params {
  float world[4][4]; /* model to world (frame k's animation included) */
  uint32_t color;    /* RGB 6:6:6 of its edges */
};

/* An object's geometry. */
struct gfx3d_object {
  uint32_t vertex_count;
  uint32_t edge_count;
  const float* positions;        /* vertex_count x {x, y, z} (w = 1 is implied) */
  const uint32_t* edges;         /* edge_count x {a, b}: indices into positions (line list) */
  uint32_t strip_count;          /* line strips through the edges (line_strip scenes) */
  const uint32_t* strip_starts;  /* strip_count + 1 offsets into strip_indices */
  const uint32_t* strip_indices; /* indices into positions */
};

struct gfx3d_frame_params {
  float world[4][4];      /* model to world (frame k's rotation included; object_count = 0) */
  float view[4][4];       /* world to camera */
  float projection[4][4]; /* camera to the clip volume */
  float screen[4][4];     /* viewport: normalised coordinates to pixels */
  uint32_t color;         /* RGB 6:6:6 of every edge (GFX3D_RGB666) */
  uint32_t background;    /* RGB 6:6:6 the frame is cleared to */
  uint32_t clip_volume;   /* GFX3D_CLIP_PARALLEL / _PERSPECTIVE / _HOMOGENEOUS */
  float clip_zmin;        /* Foley's z_min of the perspective volume (CLIP_ZMIN) */
  uint32_t color_2d;      /* RGB 6:6:6 of the 2D lines */
  const struct gfx3d_object_params* objects; /* object_count entries (NULL when 0) */
};

struct gfx3d_scene_image {
  uint32_t frame_count;
  uint32_t vertex_count;
  uint32_t edge_count;
  uint32_t normalize;       /* GFX3D_CONTROL_NORM_* bits: units that divide by w */
  const float* positions;   /* vertex_count x {x, y, z} (w = 1 is implied) */
  const uint32_t* edges;    /* edge_count x {a, b}: indices into positions */
  const struct gfx3d_frame_params* frames; /* frame_count entries */
  /* 2D lines in screen space, drawn in 2D mode (CONTROL.MODE_2D: window
   * clip, float to integer, rasterizer; the 3D units are bypassed) after the
   * frame's 3D edges. */
  uint32_t line2d_count;
  const float* lines_2d;    /* line2d_count x {x0, y0, x1, y1}, pixels */
  uint32_t object_count;                   /* 0: the one object above */
  const struct gfx3d_object* objects;      /* object_count entries */
  uint32_t line_strip;                     /* 1: stream the strips (CONTROL.LINE_STRIP) */
};

/* In the processor's memory, the image follows this header (at the
 * header's address + sizeof(struct gfx3d_scene_header)). */
#define GFX3D_SCENE_MAGIC 0x53443347U /* "G3DS" in little-endian bytes */
struct gfx3d_scene_header {
  uint32_t magic; /* GFX3D_SCENE_MAGIC when an image is there */
  uint32_t bytes; /* the header, the image and everything it points to */
};

/* The HAL's (every back end has it): the scene image the platform placed
 * for the firmware, or NULL when there is none (the config has no scene to
 * draw, or no image was placed: the header's magic is not there). */
const struct gfx3d_scene_image* gfx3d_scene(void);

#ifdef __cplusplus
}
#endif

#endif /* GFX3D_SCENE_H */
