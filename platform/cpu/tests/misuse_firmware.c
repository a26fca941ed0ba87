/* SPDX-License-Identifier: Apache-2.0 */
/* misuse_firmware.c: see misuse_firmware.h. Compiled as C99. */
#include "misuse_firmware.h"

#include "gfx3d.h"
#include "gfx_hal.h"
#include "xil_io.h"

static const float kA[3] = {4.0f, 5.0f, 6.0f};
static const float kB[3] = {7.0f, 8.0f, 9.0f};
static const float kC[3] = {1.0f, 2.0f, 3.0f};
static const float kBad[4] = {7.0f, 7.0f, 7.0f, 7.0f};
static const float kGood[4] = {10.0f, 11.0f, 12.0f, 13.0f};

static u32 rd(const gfx3d_dev* dev, u32 offset) { return Xil_In32(dev->base + offset); }

static void wr(const gfx3d_dev* dev, u32 offset, u32 value) { Xil_Out32(dev->base + offset, value); }

/* Step 3 of every program: sleep until the interrupt line is high, record
 * ERROR and IRQ_STATUS, acknowledge the error. */
static void observe(gfx3d_dev* dev, struct misuse_report* r) {
  gfx_hal_wait_for_interrupt();
  r->error = gfx3d_errors(dev);
  r->irq_status = rd(dev, GFX3D_REG_IRQ_STATUS);
  gfx3d_clear_errors(dev, r->error);
  wr(dev, GFX3D_REG_IRQ_STATUS, GFX3D_IRQ_ERROR);
}

/* A correct frame: one line, then wait for FRAME_DONE by interrupt. */
static int one_line_frame(gfx3d_dev* dev, const float a[3], const float b[3]) {
  gfx3d_frame_start(dev);
  gfx3d_line(dev, a, b);
  gfx3d_frame_end(dev);
  return gfx3d_wait_frame_done(dev, GFX3D_WAIT_IRQ);
}

static int finish(gfx3d_dev* dev, struct misuse_report* r, int rc) {
  r->error_after = gfx3d_errors(dev);
  return rc;
}

int misuse_matrix_in_frame(UINTPTR base, struct misuse_report* r, int after_frame_end) {
  gfx3d_dev dev;
  int rc = gfx3d_init(&dev, base);
  if (rc != GFX3D_OK) return rc;
  gfx3d_frame_start(&dev);
  gfx3d_line(&dev, kA, kB);
  if (after_frame_end) gfx3d_frame_end(&dev);
  gfx3d_load_matrix_row(&dev, GFX3D_MATRIX_WORLD, 2U, kBad); /* the misuse */
  observe(&dev, r);
  if (!after_frame_end) gfx3d_frame_end(&dev);
  rc = gfx3d_wait_frame_done(&dev, GFX3D_WAIT_IRQ);
  if (rc != GFX3D_OK) return rc;
  gfx3d_load_matrix_row(&dev, GFX3D_MATRIX_WORLD, 2U, kGood); /* between frames: loaded */
  r->check = rd(&dev, GFX3D_REG_MATRIX_SEL);
  return finish(&dev, r, one_line_frame(&dev, kA, kB));
}

int misuse_matrix_busy_then_idle(UINTPTR base, struct misuse_report* r) {
  gfx3d_dev dev;
  int rc = gfx3d_init(&dev, base);
  if (rc != GFX3D_OK) return rc;
  gfx3d_frame_start(&dev);
  gfx3d_line(&dev, kA, kB);
  gfx3d_load_matrix_row(&dev, GFX3D_MATRIX_WORLD, 2U, kBad); /* the misuse: vertices in flight */
  observe(&dev, r);
  gfx3d_wait_idle(&dev);
  gfx3d_load_matrix_row(&dev, GFX3D_MATRIX_WORLD, 2U, kGood); /* drained: loaded inside the frame */
  r->check = rd(&dev, GFX3D_REG_MATRIX_SEL);
  gfx3d_line(&dev, kA, kB);
  gfx3d_frame_end(&dev);
  return finish(&dev, r, gfx3d_wait_frame_done(&dev, GFX3D_WAIT_IRQ));
}

int misuse_mode_busy_then_idle(UINTPTR base, struct misuse_report* r) {
  gfx3d_dev dev;
  int rc = gfx3d_init(&dev, base);
  if (rc != GFX3D_OK) return rc;
  gfx3d_frame_start(&dev);
  gfx3d_line(&dev, kA, kB);
  gfx3d_set_mode(&dev, GFX3D_CONTROL_NORM_PROJECTION | GFX3D_CONTROL_LINE_STRIP); /* the misuse */
  observe(&dev, r);
  r->value = rd(&dev, GFX3D_REG_CONTROL);
  gfx3d_wait_idle(&dev);
  gfx3d_set_mode(&dev, GFX3D_CONTROL_NORM_PROJECTION | GFX3D_CONTROL_LINE_STRIP); /* drained: at once */
  r->check = rd(&dev, GFX3D_REG_CONTROL);
  gfx3d_vertex(&dev, kA[0], kA[1], kA[2], 1.0f);
  gfx3d_vertex(&dev, kB[0], kB[1], kB[2], 1.0f);
  gfx3d_strip_restart(&dev);
  gfx3d_vertex(&dev, kC[0], kC[1], kC[2], 1.0f);
  gfx3d_frame_end(&dev);
  return finish(&dev, r, gfx3d_wait_frame_done(&dev, GFX3D_WAIT_IRQ));
}

int misuse_strip_restart_in_list(UINTPTR base, struct misuse_report* r) {
  gfx3d_dev dev;
  int rc = gfx3d_init(&dev, base);
  if (rc != GFX3D_OK) return rc;
  gfx3d_frame_start(&dev);
  gfx3d_strip_restart(&dev); /* the misuse: line-list frame */
  observe(&dev, r);
  gfx3d_line(&dev, kA, kB);
  gfx3d_frame_end(&dev);
  return finish(&dev, r, gfx3d_wait_frame_done(&dev, GFX3D_WAIT_IRQ));
}

int misuse_vertex_while_disabled(UINTPTR base, struct misuse_report* r) {
  gfx3d_dev dev;
  int rc = gfx3d_init(&dev, base);
  if (rc != GFX3D_OK) return rc;
  gfx3d_frame_start(&dev);
  wr(&dev, GFX3D_REG_CONTROL, GFX3D_CONTROL_NORM_PROJECTION); /* ENABLE cleared */
  gfx3d_vertex(&dev, kC[0], kC[1], kC[2], 1.0f);              /* the misuse */
  observe(&dev, r);
  gfx3d_set_mode(&dev, GFX3D_CONTROL_NORM_PROJECTION); /* enabled again */
  gfx3d_line(&dev, kA, kB);
  gfx3d_frame_end(&dev);
  return finish(&dev, r, gfx3d_wait_frame_done(&dev, GFX3D_WAIT_IRQ));
}

int misuse_vertex_outside_frame(UINTPTR base, struct misuse_report* r) {
  gfx3d_dev dev;
  int rc = gfx3d_init(&dev, base);
  if (rc != GFX3D_OK) return rc;
  gfx3d_vertex(&dev, kC[0], kC[1], kC[2], 1.0f); /* the misuse */
  observe(&dev, r);
  return finish(&dev, r, one_line_frame(&dev, kA, kB));
}

int misuse_frame_start_in_frame(UINTPTR base, struct misuse_report* r, int after_frame_end) {
  gfx3d_dev dev;
  int rc = gfx3d_init(&dev, base);
  if (rc != GFX3D_OK) return rc;
  gfx3d_frame_start(&dev);
  gfx3d_line(&dev, kA, kB);
  if (after_frame_end) gfx3d_frame_end(&dev);
  gfx3d_frame_start(&dev); /* the misuse */
  r->value = gfx3d_status(&dev);
  observe(&dev, r);
  if (!after_frame_end) gfx3d_frame_end(&dev);
  rc = gfx3d_wait_frame_done(&dev, GFX3D_WAIT_IRQ);
  if (rc != GFX3D_OK) return rc;
  return finish(&dev, r, one_line_frame(&dev, kC, kA));
}

int misuse_read_write_only(UINTPTR base, struct misuse_report* r, u32 offset) {
  gfx3d_dev dev;
  int rc = gfx3d_init(&dev, base);
  if (rc != GFX3D_OK) return rc;
  r->value = rd(&dev, offset); /* the misuse */
  observe(&dev, r);
  return finish(&dev, r, one_line_frame(&dev, kA, kB));
}

int misuse_zbt_write_beyond(UINTPTR base, struct misuse_report* r, u32 bad_addr) {
  gfx3d_dev dev;
  u32 hi = 0;
  int rc = gfx3d_init(&dev, base);
  if (rc != GFX3D_OK) return rc;
  gfx3d_zbt_write(&dev, bad_addr, 0xABCDEU, 0x3U, GFX3D_ZBT_LANES_MASK); /* the misuse */
  r->value = rd(&dev, GFX3D_REG_ZBT_ADDR);
  observe(&dev, r);
  gfx3d_zbt_write(&dev, 5U, 0x12345U, 0x1U, GFX3D_ZBT_LANES_MASK);
  r->check = gfx3d_zbt_read(&dev, 5U, &hi) | (hi << 28);
  return finish(&dev, r, GFX3D_OK);
}

int misuse_zbt_read_beyond(UINTPTR base, struct misuse_report* r, u32 bad_addr) {
  gfx3d_dev dev;
  int rc = gfx3d_init(&dev, base);
  if (rc != GFX3D_OK) return rc;
  wr(&dev, GFX3D_REG_ZBT_ADDR, bad_addr);
  r->value = rd(&dev, GFX3D_REG_ZBT_DATA); /* the misuse */
  r->check = rd(&dev, GFX3D_REG_ZBT_RDATA_HI);
  observe(&dev, r);
  gfx3d_zbt_write(&dev, 5U, 0x12345U, 0x1U, GFX3D_ZBT_LANES_MASK);
  if (gfx3d_zbt_read(&dev, 5U, NULL) != 0x12345U) return GFX3D_E_DEVICE;
  return finish(&dev, r, GFX3D_OK);
}

int misuse_zbt_run_off_the_end(UINTPTR base, struct misuse_report* r, u32 words) {
  gfx3d_dev dev;
  int rc = gfx3d_init(&dev, base);
  if (rc != GFX3D_OK) return rc;
  wr(&dev, GFX3D_REG_ZBT_ADDR, words - 2U);
  wr(&dev, GFX3D_REG_ZBT_DATA, 0x111U);
  wr(&dev, GFX3D_REG_ZBT_DATA, 0x222U);
  wr(&dev, GFX3D_REG_ZBT_DATA, 0x333U); /* the misuse: one past the last word */
  r->value = rd(&dev, GFX3D_REG_ZBT_ADDR);
  observe(&dev, r);
  r->check = gfx3d_zbt_read(&dev, 0U, NULL);
  return finish(&dev, r, GFX3D_OK);
}

int misuse_irq_not_acknowledged(UINTPTR base, struct misuse_report* r, int enabled) {
  gfx3d_dev dev;
  int rc = gfx3d_init(&dev, base);
  if (rc != GFX3D_OK) return rc;
  if (!enabled) wr(&dev, GFX3D_REG_IRQ_ENABLE, GFX3D_IRQ_ERROR);
  gfx3d_frame_start(&dev);
  gfx3d_line(&dev, kA, kB);
  gfx3d_frame_end(&dev);
  while ((rd(&dev, GFX3D_REG_IRQ_STATUS) & GFX3D_IRQ_FRAME_DONE) == 0U) {
  } /* seen, never acknowledged: the misuse */
  gfx3d_frame_start(&dev);
  gfx3d_line(&dev, kC, kA);
  gfx3d_frame_end(&dev);
  while (rd(&dev, GFX3D_REG_CNT_FRAMES_DONE) < 2U) {
  }
  r->value = rd(&dev, GFX3D_REG_CNT_FRAMES_DONE);
  if (enabled) {
    observe(&dev, r); /* the line has been high since frame 1 */
  } else {
    r->error = gfx3d_errors(&dev);
    r->irq_status = rd(&dev, GFX3D_REG_IRQ_STATUS);
  }
  wr(&dev, GFX3D_REG_IRQ_STATUS, GFX3D_IRQ_MASK); /* acknowledge everything */
  wr(&dev, GFX3D_REG_IRQ_ENABLE, GFX3D_IRQ_FRAME_DONE | GFX3D_IRQ_ERROR);
  rc = one_line_frame(&dev, kA, kB);
  r->check = rd(&dev, GFX3D_REG_IRQ_STATUS);
  return finish(&dev, r, rc);
}

int misuse_matrix_select(UINTPTR base, struct misuse_report* r, u32 which, u32 row) {
  gfx3d_dev dev;
  u32 c;
  int rc = gfx3d_init(&dev, base);
  if (rc != GFX3D_OK) return rc;
  gfx3d_load_matrix_row(&dev, which, row, kBad); /* the misuse */
  for (c = 0; c < 4U; ++c) wr(&dev, GFX3D_REG_MATRIX_DATA(c), gfx3d_float_bits(kBad[c]));
  r->value = rd(&dev, GFX3D_REG_MATRIX_SEL);
  observe(&dev, r);
  gfx3d_load_matrix_row(&dev, GFX3D_MATRIX_VIEW, 1U, kGood);
  r->check = rd(&dev, GFX3D_REG_MATRIX_SEL);
  return finish(&dev, r, one_line_frame(&dev, kA, kB));
}

int misuse_clip_volume(UINTPTR base, struct misuse_report* r) {
  gfx3d_dev dev;
  int rc = gfx3d_init(&dev, base);
  if (rc != GFX3D_OK) return rc;
  gfx3d_set_clip_volume(&dev, 3U, -0.25f); /* the misuse: there are three volumes, 0-2 */
  r->value = rd(&dev, GFX3D_REG_CLIP_VOLUME);
  observe(&dev, r);
  rc = one_line_frame(&dev, kA, kB);
  if (rc != GFX3D_OK) return rc;
  gfx3d_set_clip_volume(&dev, GFX3D_CLIP_PARALLEL, -0.25f);
  return finish(&dev, r, one_line_frame(&dev, kA, kB));
}

int misuse_clip_zmin(UINTPTR base, struct misuse_report* r, float z_min) {
  gfx3d_dev dev;
  int rc = gfx3d_init(&dev, base);
  if (rc != GFX3D_OK) return rc;
  gfx3d_set_clip_volume(&dev, GFX3D_CLIP_PERSPECTIVE, z_min); /* the misuse */
  r->value = rd(&dev, GFX3D_REG_CLIP_ZMIN);
  observe(&dev, r);
  rc = one_line_frame(&dev, kA, kB);
  if (rc != GFX3D_OK) return rc;
  gfx3d_set_clip_volume(&dev, GFX3D_CLIP_PERSPECTIVE, -0.25f);
  return finish(&dev, r, one_line_frame(&dev, kA, kB));
}

int misuse_color_rgb888(UINTPTR base, struct misuse_report* r) {
  gfx3d_dev dev;
  int rc = gfx3d_init(&dev, base);
  if (rc != GFX3D_OK) return rc;
  gfx3d_set_color(&dev, 0xFF8040U); /* the misuse: RGB 8:8:8, not GFX3D_RGB666 */
  r->value = rd(&dev, GFX3D_REG_COLOR);
  observe(&dev, r);
  gfx3d_frame_start(&dev);
  gfx3d_line(&dev, kA, kB);
  gfx3d_set_color(&dev, GFX3D_RGB666(63, 32, 16));
  gfx3d_line(&dev, kC, kA);
  gfx3d_frame_end(&dev);
  return finish(&dev, r, gfx3d_wait_frame_done(&dev, GFX3D_WAIT_IRQ));
}

int misuse_odd_line_list(UINTPTR base, struct misuse_report* r) {
  gfx3d_dev dev;
  int rc = gfx3d_init(&dev, base);
  if (rc != GFX3D_OK) return rc;
  gfx3d_frame_start(&dev);
  gfx3d_line(&dev, kA, kB);
  gfx3d_vertex(&dev, kC[0], kC[1], kC[2], 1.0f);
  gfx3d_frame_end(&dev); /* the misuse: the third vertex has no partner */
  observe(&dev, r);
  rc = gfx3d_wait_frame_done(&dev, GFX3D_WAIT_IRQ); /* the frame ended as usual */
  if (rc != GFX3D_OK) return rc;
  return finish(&dev, r, one_line_frame(&dev, kA, kB));
}

int misuse_counter_write(UINTPTR base, struct misuse_report* r) {
  gfx3d_dev dev;
  int rc = gfx3d_init(&dev, base);
  if (rc != GFX3D_OK) return rc;
  rc = one_line_frame(&dev, kA, kB);
  if (rc != GFX3D_OK) return rc;
  wr(&dev, GFX3D_REG_CNT_FRAMES_DONE, 0U); /* the misuse: counters are read-only */
  r->value = rd(&dev, GFX3D_REG_CNT_FRAMES_DONE);
  observe(&dev, r);
  rc = one_line_frame(&dev, kA, kB);
  r->check = rd(&dev, GFX3D_REG_CNT_FRAMES_DONE);
  return finish(&dev, r, rc);
}

int misuse_with_error_irq_disabled(UINTPTR base, struct misuse_report* r) {
  gfx3d_dev dev;
  int rc = gfx3d_init(&dev, base);
  if (rc != GFX3D_OK) return rc;
  wr(&dev, GFX3D_REG_IRQ_ENABLE, GFX3D_IRQ_FRAME_DONE);
  r->value = rd(&dev, GFX3D_REG_FRAME_START); /* the misuse */
  r->error = gfx3d_errors(&dev);
  r->irq_status = rd(&dev, GFX3D_REG_IRQ_STATUS);
  wr(&dev, GFX3D_REG_IRQ_ENABLE, GFX3D_IRQ_FRAME_DONE | GFX3D_IRQ_ERROR);
  gfx_hal_wait_for_interrupt(); /* the pending error raises the line now */
  r->check = rd(&dev, GFX3D_REG_IRQ_STATUS);
  gfx3d_clear_errors(&dev, GFX3D_ERR_MASK);
  wr(&dev, GFX3D_REG_IRQ_STATUS, GFX3D_IRQ_MASK);
  return finish(&dev, r, one_line_frame(&dev, kA, kB));
}

int vertex_w_alone_reuses_xyz(UINTPTR base, struct misuse_report* r) {
  gfx3d_dev dev;
  int rc = gfx3d_init(&dev, base);
  if (rc != GFX3D_OK) return rc;
  gfx3d_frame_start(&dev);
  gfx3d_vertex(&dev, kC[0], kC[1], kC[2], 1.0f);
  wr(&dev, GFX3D_REG_VERTEX_W, gfx3d_float_bits(2.0f)); /* pushes {1, 2, 3, 2} */
  gfx3d_frame_end(&dev);
  rc = gfx3d_wait_frame_done(&dev, GFX3D_WAIT_IRQ);
  r->error = gfx3d_errors(&dev);
  r->irq_status = rd(&dev, GFX3D_REG_IRQ_STATUS);
  return finish(&dev, r, rc);
}
