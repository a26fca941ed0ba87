/* SPDX-License-Identifier: Apache-2.0 */
/* misuse_firmware.h: small C firmware programs that misuse the gfx3d
 * accelerator on purpose, one misuse each (gfx3d_regs.h, "Misuse";
 * docs/firmware_misuse.md), for firmware_misuse_test.cpp. Each program:
 *   1. gfx3d_init (soft reset, FRAME_DONE and ERROR interrupts enabled);
 *   2. commits the misuse;
 *   3. sleeps on the interrupt (gfx_hal_wait_for_interrupt returns only
 *      while the line is high, so a misuse that did not raise the ERROR
 *      interrupt leaves the firmware asleep and the test fails), then
 *      records ERROR and IRQ_STATUS and acknowledges both;
 *   4. does the correct thing and records what it gave back.
 * Every program returns GFX3D_OK, or the first driver error it met. */
#ifndef MISUSE_FIRMWARE_H
#define MISUSE_FIRMWARE_H

#include "xil_types.h"

#ifdef __cplusplus
extern "C" {
#endif

struct misuse_report {
  u32 error;       /* ERROR after the misuse */
  u32 irq_status;  /* IRQ_STATUS after the misuse */
  u32 value;       /* what the misused read returned / a register right after */
  u32 check;       /* a value read back after the correct accesses */
  u32 error_after; /* ERROR after the correct accesses (0 when all went well) */
};

/* WORLD row 2 loaded after FRAME_START (after_frame_end = 0) or after
 * FRAME_END before FRAME_DONE (1); then again after FRAME_DONE, with
 * MATRIX_DATA0 = 10, 11, 12, 13 the second time (7, 7, 7, 7 the first).
 * check = MATRIX_SEL after the correct load. */
int misuse_matrix_in_frame(UINTPTR base, struct misuse_report* r, int after_frame_end);

/* In a frame, after the line {4, 5, 6} - {7, 8, 9}: WORLD row 2 = 7, 7, 7, 7
 * while the vertices are in flight (refused); then gfx3d_wait_idle and
 * WORLD row 2 = 10, 11, 12, 13 (loaded inside the frame), the line again.
 * check = MATRIX_SEL after the load. */
int misuse_matrix_busy_then_idle(UINTPTR base, struct misuse_report* r);

/* In a frame, after a line: CONTROL's primitive changed to LINE_STRIP while
 * the vertices are in flight (refused; value = CONTROL after it); then
 * gfx3d_wait_idle and the same write (applied at once; check = CONTROL), a
 * strip A, B, a STRIP_RESTART, C, the frame ended. */
int misuse_mode_busy_then_idle(UINTPTR base, struct misuse_report* r);

/* STRIP_RESTART in a line-list frame (refused), then a line. */
int misuse_strip_restart_in_list(UINTPTR base, struct misuse_report* r);

/* In a frame, CONTROL.ENABLE cleared, vertex {1, 2, 3, 1} pushed; then
 * re-enabled and the line {4, 5, 6} - {7, 8, 9} pushed, frame ended. */
int misuse_vertex_while_disabled(UINTPTR base, struct misuse_report* r);

/* Vertex {1, 2, 3, 1} pushed with no frame; then a frame with the line
 * {4, 5, 6} - {7, 8, 9}. */
int misuse_vertex_outside_frame(UINTPTR base, struct misuse_report* r);

/* FRAME_START written again while the frame is open (after_frame_end = 0)
 * or after FRAME_END before FRAME_DONE (1); value = STATUS right after;
 * then the frame is finished and one more frame drawn. */
int misuse_frame_start_in_frame(UINTPTR base, struct misuse_report* r, int after_frame_end);

/* Reads the write-only register at `offset` into value; then one frame. */
int misuse_read_write_only(UINTPTR base, struct misuse_report* r, u32 offset);

/* ZBT_DATA write at word `bad_addr` (lo 0xABCDE, hi 3); value = ZBT_ADDR
 * after it; then word 5 written (lo 0x12345, hi 1) and read back into check. */
int misuse_zbt_write_beyond(UINTPTR base, struct misuse_report* r, u32 bad_addr);

/* ZBT_DATA read at word `bad_addr` into value (ZBT_RDATA_HI into check). */
int misuse_zbt_read_beyond(UINTPTR base, struct misuse_report* r, u32 bad_addr);

/* ZBT_ADDR = words - 2, then three ZBT_DATA writes (lo 0x111, 0x222,
 * 0x333): auto-increment runs off the end; value = ZBT_ADDR after them;
 * then word 0 read back into check. */
int misuse_zbt_run_off_the_end(UINTPTR base, struct misuse_report* r, u32 words);

/* Two frames, FRAME_DONE of the first never acknowledged (polled, not
 * cleared). enabled: IRQ_ENABLE.FRAME_DONE set (the overrun is an error) or
 * not (a polling firmware: no error, no sleep). value = CNT_FRAMES_DONE;
 * then everything acknowledged and a third frame drawn by the driver. */
int misuse_irq_not_acknowledged(UINTPTR base, struct misuse_report* r, int enabled);

/* gfx3d_load_matrix_row(which, row) with which or row beyond 3 (values
 * 7, 7, 7, 7), then four more MATRIX_DATA writes (a second row); value =
 * MATRIX_SEL; then VIEW row 1 = 10, 11, 12, 13 loaded correctly. */
int misuse_matrix_select(UINTPTR base, struct misuse_report* r, u32 which, u32 row);

/* CLIP_VOLUME = 3 with CLIP_ZMIN -0.25; value = CLIP_VOLUME; a frame; then
 * CLIP_VOLUME = PARALLEL and another frame. */
int misuse_clip_volume(UINTPTR base, struct misuse_report* r);

/* CLIP_ZMIN = z_min (out of range); value = CLIP_ZMIN; a frame; then
 * CLIP_ZMIN = -0.25 and another frame. */
int misuse_clip_zmin(UINTPTR base, struct misuse_report* r, float z_min);

/* COLOR = 0xFF8040 (RGB 8:8:8 by mistake); one frame with the line
 * {4, 5, 6} - {7, 8, 9}, then COLOR = GFX3D_RGB666(63, 32, 16) and the line
 * {1, 2, 3} - {4, 5, 6} in the same frame. value = COLOR after the misuse. */
int misuse_color_rgb888(UINTPTR base, struct misuse_report* r);

/* A line-list frame with three vertices; then a frame with two. */
int misuse_odd_line_list(UINTPTR base, struct misuse_report* r);

/* One frame, then CNT_FRAMES_DONE written 0 (to "reset" it); value =
 * CNT_FRAMES_DONE after the write; one more frame; check = CNT_FRAMES_DONE. */
int misuse_counter_write(UINTPTR base, struct misuse_report* r);

/* With IRQ_ENABLE = FRAME_DONE only, reads FRAME_START (value); error and
 * irq_status recorded without sleeping; then IRQ_ENABLE.ERROR set, which
 * raises the line at once (the firmware sleeps on it), and everything is
 * acknowledged. */
int misuse_with_error_irq_disabled(UINTPTR base, struct misuse_report* r);

/* Not a misuse: vertex {1, 2, 3, 1}, then VERTEX_W = 2 alone pushes
 * {1, 2, 3, 2}. error = ERROR at the end (no sleep). */
int vertex_w_alone_reuses_xyz(UINTPTR base, struct misuse_report* r);

#ifdef __cplusplus
}
#endif

#endif /* MISUSE_FIRMWARE_H */
