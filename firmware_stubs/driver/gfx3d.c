/* SPDX-License-Identifier: Apache-2.0 */
/* gfx3d.c: the gfx3d accelerator driver. Freestanding C99: only Xil_In32 /
 * Xil_Out32 / gfx_hal_wait_for_interrupt touch the device. */
#include "gfx3d.h"

#include "gfx_hal.h"
#include "xil_io.h"

static void reg_write(const gfx3d_dev* dev, u32 offset, u32 value) {
  Xil_Out32(dev->base + offset, value);
}

static u32 reg_read(const gfx3d_dev* dev, u32 offset) { return Xil_In32(dev->base + offset); }

u32 gfx3d_float_bits(float f) {
  /* Type punning through a union is defined in C99 (TC3, 6.5.2.3). */
  union {
    float f;
    u32 u;
  } pun;
  pun.f = f;
  return pun.u;
}

int gfx3d_init(gfx3d_dev* dev, UINTPTR base) {
  if (dev == NULL) return GFX3D_E_INVALID;
  dev->base = base;
  if (reg_read(dev, GFX3D_REG_ID) != GFX3D_ID_VALUE) return GFX3D_E_NO_DEVICE;
  dev->version = reg_read(dev, GFX3D_REG_VERSION);
  if ((dev->version >> 16) != GFX3D_VERSION_MAJOR) return GFX3D_E_NO_DEVICE;
  reg_write(dev, GFX3D_REG_CONTROL, GFX3D_CONTROL_SOFT_RESET);
  reg_write(dev, GFX3D_REG_IRQ_STATUS, GFX3D_IRQ_MASK);
  reg_write(dev, GFX3D_REG_IRQ_ENABLE, GFX3D_IRQ_FRAME_DONE | GFX3D_IRQ_ERROR);
  gfx3d_set_mode(dev, GFX3D_CONTROL_RESET);
  return GFX3D_OK;
}

void gfx3d_set_mode(gfx3d_dev* dev, u32 flags) {
  const u32 mode_bits = GFX3D_CONTROL_MODE_2D | GFX3D_CONTROL_LINE_STRIP | GFX3D_CONTROL_NORM_MASK;
  reg_write(dev, GFX3D_REG_CONTROL, GFX3D_CONTROL_ENABLE | (flags & mode_bits));
}

static void write_row_data(gfx3d_dev* dev, const float values[4]) {
  u32 c;
  for (c = 0; c < 4U; ++c) reg_write(dev, GFX3D_REG_MATRIX_DATA(c), gfx3d_float_bits(values[c]));
}

void gfx3d_load_matrix_row(gfx3d_dev* dev, u32 which, u32 row, const float values[4]) {
  reg_write(dev, GFX3D_REG_MATRIX_SEL, GFX3D_MATRIX_SEL_VALUE(which, row));
  write_row_data(dev, values);
}

void gfx3d_load_matrix(gfx3d_dev* dev, u32 which, const float m[4][4]) {
  u32 r;
  /* One select, then the row advances by itself after each MATRIX_DATA3. */
  reg_write(dev, GFX3D_REG_MATRIX_SEL, GFX3D_MATRIX_SEL_VALUE(which, 0U));
  for (r = 0; r < 4U; ++r) write_row_data(dev, m[r]);
}

void gfx3d_set_clip_volume(gfx3d_dev* dev, u32 volume, float z_min) {
  reg_write(dev, GFX3D_REG_CLIP_VOLUME, volume);
  reg_write(dev, GFX3D_REG_CLIP_ZMIN, gfx3d_float_bits(z_min));
}

void gfx3d_set_color(gfx3d_dev* dev, u32 rgb666) {
  reg_write(dev, GFX3D_REG_COLOR, rgb666);
}

void gfx3d_set_background(gfx3d_dev* dev, u32 rgb666) {
  reg_write(dev, GFX3D_REG_BACKGROUND, rgb666);
}

void gfx3d_vertex(gfx3d_dev* dev, float x, float y, float z, float w) {
  reg_write(dev, GFX3D_REG_VERTEX_X, gfx3d_float_bits(x));
  reg_write(dev, GFX3D_REG_VERTEX_Y, gfx3d_float_bits(y));
  reg_write(dev, GFX3D_REG_VERTEX_Z, gfx3d_float_bits(z));
  reg_write(dev, GFX3D_REG_VERTEX_W, gfx3d_float_bits(w));
}

void gfx3d_line(gfx3d_dev* dev, const float a[3], const float b[3]) {
  gfx3d_vertex(dev, a[0], a[1], a[2], 1.0f);
  gfx3d_vertex(dev, b[0], b[1], b[2], 1.0f);
}

void gfx3d_vertices(gfx3d_dev* dev, const float* xyz, u32 count) {
  u32 i;
  for (i = 0; i < count; ++i) gfx3d_vertex(dev, xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2], 1.0f);
}

void gfx3d_frame_start(gfx3d_dev* dev) { reg_write(dev, GFX3D_REG_FRAME_START, 1U); }

void gfx3d_strip_restart(gfx3d_dev* dev) { reg_write(dev, GFX3D_REG_STRIP_RESTART, 1U); }

void gfx3d_wait_idle(gfx3d_dev* dev) {
  while ((reg_read(dev, GFX3D_REG_STATUS) & GFX3D_STATUS_IDLE) == 0U) {
  }
}

void gfx3d_frame_end(gfx3d_dev* dev) { reg_write(dev, GFX3D_REG_FRAME_END, 1U); }

int gfx3d_wait_frame_done(gfx3d_dev* dev, enum gfx3d_wait_mode mode) {
  for (;;) {
    u32 pending = reg_read(dev, GFX3D_REG_IRQ_STATUS);
    if (pending & GFX3D_IRQ_ERROR) {
      reg_write(dev, GFX3D_REG_IRQ_STATUS, GFX3D_IRQ_ERROR);
      return GFX3D_E_DEVICE;
    }
    if (pending & GFX3D_IRQ_FRAME_DONE) {
      reg_write(dev, GFX3D_REG_IRQ_STATUS, GFX3D_IRQ_FRAME_DONE);
      return GFX3D_OK;
    }
    if (mode == GFX3D_WAIT_IRQ) gfx_hal_wait_for_interrupt();
  }
}

u32 gfx3d_status(gfx3d_dev* dev) { return reg_read(dev, GFX3D_REG_STATUS); }

u32 gfx3d_errors(gfx3d_dev* dev) { return reg_read(dev, GFX3D_REG_ERROR); }

void gfx3d_clear_errors(gfx3d_dev* dev, u32 bits) { reg_write(dev, GFX3D_REG_ERROR, bits); }

void gfx3d_read_counters(gfx3d_dev* dev, struct gfx3d_counters* out) {
  out->vertices_in = reg_read(dev, GFX3D_REG_CNT_VERTICES_IN);
  out->lines_in = reg_read(dev, GFX3D_REG_CNT_LINES_IN);
  out->lines_drawn = reg_read(dev, GFX3D_REG_CNT_LINES_DRAWN);
  out->lines_clipped = reg_read(dev, GFX3D_REG_CNT_LINES_CLIPPED);
  out->lines_rejected = reg_read(dev, GFX3D_REG_CNT_LINES_REJECTED);
  out->pixels_written = reg_read(dev, GFX3D_REG_CNT_PIXELS_WRITTEN);
  out->float_overflow = reg_read(dev, GFX3D_REG_CNT_FLOAT_OVERFLOW);
  out->float_underflow = reg_read(dev, GFX3D_REG_CNT_FLOAT_UNDERFLOW);
  out->float_invalid = reg_read(dev, GFX3D_REG_CNT_FLOAT_INVALID);
  out->float_div_by_zero = reg_read(dev, GFX3D_REG_CNT_FLOAT_DIV_BY_ZERO);
  out->frames_done = reg_read(dev, GFX3D_REG_CNT_FRAMES_DONE);
}

void gfx3d_zbt_write(gfx3d_dev* dev, u32 addr, u32 lo, u32 hi, u32 lanes) {
  reg_write(dev, GFX3D_REG_ZBT_ADDR, addr);
  reg_write(dev, GFX3D_REG_ZBT_LANES, lanes);
  reg_write(dev, GFX3D_REG_ZBT_WDATA_HI, hi);
  reg_write(dev, GFX3D_REG_ZBT_DATA, lo);
}

u32 gfx3d_zbt_read(gfx3d_dev* dev, u32 addr, u32* hi) {
  u32 lo;
  reg_write(dev, GFX3D_REG_ZBT_ADDR, addr);
  lo = reg_read(dev, GFX3D_REG_ZBT_DATA);
  if (hi != NULL) *hi = reg_read(dev, GFX3D_REG_ZBT_RDATA_HI);
  return lo;
}
