/* gfx3d_scene.h: the scene image the example firmware draws (C99).
 *
 * Plain data in the processor's memory, prepared by the host: on the virtual
 * platform the C++ side fills it and hands its address to the firmware (the
 * firmware reads it directly, like the MicroBlaze reading its local memory:
 * those reads are not bus transactions and cost no simulated time); on bare
 * metal it is linked in. Nothing here is computed by the firmware: every
 * matrix is given per frame, so the firmware needs no maths library.
 *
 * Matrices are float[4][4], row-major: m[r][c] is row r, column c, and row r
 * is what gets written to the accelerator as matrix row r (MATRIX_SEL row r,
 * MATRIX_DATA0..3 = m[r][0..3]); the matrix multiplies column vectors. */
#ifndef GFX3D_SCENE_H
#define GFX3D_SCENE_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* What changes from frame to frame. */
struct gfx3d_frame_params {
  float world[4][4];      /* model to world (frame k's rotation included) */
  float view[4][4];       /* world to camera */
  float projection[4][4]; /* camera to the clip volume */
  float screen[4][4];     /* viewport: normalised coordinates to pixels */
  uint32_t color;         /* RGB 6:6:6 of every edge (GFX3D_RGB666) */
  uint32_t background;    /* RGB 6:6:6 the frame is cleared to */
  uint32_t clip_volume;   /* GFX3D_CLIP_PARALLEL / _PERSPECTIVE / _HOMOGENEOUS */
  float clip_zmin;        /* Foley's z_min of the perspective volume (CLIP_ZMIN) */
  uint32_t color_2d;      /* RGB 6:6:6 of the 2D lines */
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
};

#ifdef __cplusplus
}
#endif

#endif /* GFX3D_SCENE_H */
