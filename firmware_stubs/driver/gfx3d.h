/* SPDX-License-Identifier: Apache-2.0 */
/* gfx3d.h: the driver of the gfx3d accelerator (C99, freestanding).
 *
 * Every device access goes through Xil_In32 / Xil_Out32 (xil_io.h), so the
 * same driver runs on the virtual platform and on bare metal. The register
 * map is gfx3d_regs.h. Typical use:
 *
 *   gfx3d_dev dev;
 *   if (gfx3d_init(&dev, XPAR_GFX3D_0_BASEADDR) != GFX3D_OK) ...;
 *   gfx3d_set_mode(&dev, GFX3D_CONTROL_NORM_PROJECTION);
 *   gfx3d_load_matrix(&dev, GFX3D_MATRIX_WORLD, world);   (and the other three)
 *   gfx3d_set_clip_volume(&dev, GFX3D_CLIP_PERSPECTIVE, z_min);
 *   gfx3d_set_color(&dev, GFX3D_RGB666(63, 63, 0));
 *   gfx3d_set_background(&dev, 0);
 *   gfx3d_frame_start(&dev);
 *   gfx3d_line(&dev, a, b);                                 (for each edge)
 *   gfx3d_frame_end(&dev);
 *   gfx3d_wait_frame_done(&dev, GFX3D_WAIT_IRQ);
 *
 * The driver writes arguments as given and does not mask them: a value the
 * device does not define (matrix or row beyond 3, a colour beyond RGB 6:6:6,
 * CLIP_VOLUME 3, ...) reaches the device, which refuses it and reports it in
 * ERROR (gfx3d_regs.h, "Misuse"), instead of being silently aliased here.
 */
#ifndef GFX3D_H
#define GFX3D_H

#include "gfx3d_regs.h"
#include "xil_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Return codes (0 or negative). */
#define GFX3D_OK 0
#define GFX3D_E_NO_DEVICE (-1)    /* ID or major version do not match */
#define GFX3D_E_DEVICE (-2)       /* the device reported an error (see gfx3d_errors) */
#define GFX3D_E_INVALID (-3)      /* bad argument */

typedef struct gfx3d_dev {
  UINTPTR base; /* register bank base address */
  u32 version;  /* VERSION as read by gfx3d_init */
} gfx3d_dev;

enum gfx3d_wait_mode {
  GFX3D_WAIT_IRQ = 0, /* sleep on the interrupt line between checks */
  GFX3D_WAIT_POLL = 1 /* read IRQ_STATUS in a loop */
};

struct gfx3d_counters {
  u32 vertices_in;
  u32 lines_in;
  u32 lines_drawn;
  u32 lines_clipped;
  u32 lines_rejected;
  u32 pixels_written;
  u32 float_overflow;
  u32 float_underflow;
  u32 float_invalid;
  u32 float_div_by_zero;
  u32 frames_done;
};

/* Checks ID and version, soft-resets the accelerator, clears pending
 * interrupts, enables the FRAME_DONE and ERROR interrupts and sets
 * CONTROL = ENABLE | the reset mode. */
int gfx3d_init(gfx3d_dev* dev, UINTPTR base);

/* CONTROL = ENABLE | flags (GFX3D_CONTROL_MODE_2D, _LINE_STRIP, _NORM_*).
 * Between frames: takes effect at the next frame start. Inside a frame: only
 * after gfx3d_wait_idle() (else refused, GFX3D_ERR_SEQUENCE); then at once. */
void gfx3d_set_mode(gfx3d_dev* dev, u32 flags);

/* Loads one row (4 float32) / a whole 4x4 row-major matrix into matrix
 * `which` (GFX3D_MATRIX_WORLD, _VIEW, _PROJECTION, _SCREEN). */
void gfx3d_load_matrix_row(gfx3d_dev* dev, u32 which, u32 row, const float values[4]);
void gfx3d_load_matrix(gfx3d_dev* dev, u32 which, const float m[4][4]);

void gfx3d_set_clip_volume(gfx3d_dev* dev, u32 volume, float z_min);
void gfx3d_set_color(gfx3d_dev* dev, u32 rgb666);
void gfx3d_set_background(gfx3d_dev* dev, u32 rgb666);

/* Pushes one vertex (the write of w pushes; stalls while the FIFO is full). */
void gfx3d_vertex(gfx3d_dev* dev, float x, float y, float z, float w);
/* Pushes a line as two vertices {x, y, z, 1}: a line-list line. */
void gfx3d_line(gfx3d_dev* dev, const float a[3], const float b[3]);
/* Pushes count vertices {x, y, z, 1} from xyz (3 floats each). */
void gfx3d_vertices(gfx3d_dev* dev, const float* xyz, u32 count);

/* Line strip: the next vertex starts a new strip (STRIP_RESTART). */
void gfx3d_strip_restart(gfx3d_dev* dev);

/* Polls STATUS until IDLE: no vertex in flight anywhere. Inside a frame,
 * matrices and the CONTROL mode may be changed after it (several objects in
 * one frame, each with its own world matrix). */
void gfx3d_wait_idle(gfx3d_dev* dev);

void gfx3d_frame_start(gfx3d_dev* dev);
void gfx3d_frame_end(gfx3d_dev* dev);

/* Waits until IRQ_STATUS.FRAME_DONE, then clears it: GFX3D_OK. If
 * IRQ_STATUS.ERROR is set first, clears that bit and returns GFX3D_E_DEVICE
 * (the ERROR register keeps the cause). */
int gfx3d_wait_frame_done(gfx3d_dev* dev, enum gfx3d_wait_mode mode);

u32 gfx3d_status(gfx3d_dev* dev);
u32 gfx3d_errors(gfx3d_dev* dev);
void gfx3d_clear_errors(gfx3d_dev* dev, u32 bits);
void gfx3d_read_counters(gfx3d_dev* dev, struct gfx3d_counters* out);

/* The ZBT window: one 36-bit word as lo (bits 31:0) and hi (bits 35:32). */
void gfx3d_zbt_write(gfx3d_dev* dev, u32 addr, u32 lo, u32 hi, u32 lanes);
u32 gfx3d_zbt_read(gfx3d_dev* dev, u32 addr, u32* hi);

/* The float32 bit pattern of f (what the registers hold). */
u32 gfx3d_float_bits(float f);

#ifdef __cplusplus
}
#endif

#endif /* GFX3D_H */
