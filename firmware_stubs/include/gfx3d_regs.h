/* SPDX-License-Identifier: Apache-2.0 */
/* gfx3d_regs.h: THE register map of the gfx3d accelerator.
 *
 * The single source of offsets, bit fields, enums and reset values: the C
 * driver and the SystemC register bank (ip/register_bank) both include this
 * header, so the two cannot drift. Plain C99, usable from C++. The
 * registers themselves are one list, GFX3D_REGISTERS below: the offsets
 * GFX3D_REG_*, the bank's register members and its tests' reset table all
 * come from it.
 *
 * All registers are 32 bits wide, 4-byte aligned, accessed only as whole
 * words (anything else is a bus error, see GFX3D_ERR_BUS). Offsets are from
 * the bank's base address (XPAR_GFX3D_0_BASEADDR). Access types:
 *   RW    read/write          RO    read-only (a write sets GFX3D_ERR_RO_WRITE,
 *   W1C   write one to clear        is ignored and answered OK)
 *   WO    write-only command (a read returns 0 and sets GFX3D_ERR_WO_READ)
 * Floats are IEEE-754 float32 bit patterns (the host side of the thesis's
 * 32-bit to 18-bit converters).
 *
 * Misuse (docs/firmware_misuse.md has the table). Every access that breaks
 * a rule below is answered OK on the bus (but for GFX3D_ERR_BUS), sets its
 * bit in ERROR, sets IRQ_STATUS.ERROR (so the interrupt rises if
 * IRQ_ENABLE.ERROR is set), writes exactly one log line naming the register,
 * its address and the reason, and changes nothing else unless the rule says
 * so; the simulation goes on and later correct accesses work. Reserved bits:
 * a write to an RW register with a 1 in a bit that the register does not
 * define is refused whole (the register keeps its value) with
 * GFX3D_ERR_VALUE; so is a reserved value (CLIP_VOLUME = 3). W1C registers
 * ignore reserved bits (writing ~0 to clear everything is fine).
 *
 *  offset name              acc  reset       meaning
 *  0x000  ID                RO   0x47463344  'GF3D'
 *  0x004  VERSION           RO   0x00010000  major [31:16], minor [15:0]
 *  0x008  CONTROL           RW   0x00000040  enable, soft reset, mode, primitive, normalisation [7:0]
 *  0x00C  STATUS            RO   IDLE        busy, frame active, idle, FIFO level, error summary
 *  0x010  ERROR             W1C  0           sticky error bits (GFX3D_ERR_*)
 *  0x014  IRQ_ENABLE        RW   0           GFX3D_IRQ_* bits that drive the interrupt line
 *  0x018  IRQ_STATUS        W1C  0           raw GFX3D_IRQ_* bits (set whether enabled or not)
 *  0x020  MATRIX_SEL        RW   0           matrix [1:0] (matrix_sel), row [9:8] (matrix_waddr), rest reserved
 *  0x024  MATRIX_DATA0..3   RW   0           row words, columns 0..3 (0x024, 0x028, 0x02C, 0x030)
 *  0x040  COLOR             RW   0x3FFFF     RGB 6:6:6 of the following vertices
 *  0x044  BACKGROUND        RW   0           RGB 6:6:6 the frame is cleared to
 *  0x048  CLIP_VOLUME       RW   1           GFX3D_CLIP_* (perspective)
 *  0x04C  CLIP_ZMIN         RW   0x00000000  float32 z_min (see below)
 *  0x060  VERTEX_X..W       RW   0, W 1.0f   float32 x, y, z, w (0x060, 0x064, 0x068, 0x06C)
 *  0x080  FRAME_START       WO   -           begin a frame (clear to BACKGROUND)
 *  0x084  FRAME_END         WO   -           no more vertices for this frame
 *  0x088  STRIP_RESTART     WO   -           line strip: the next vertex starts a new strip
 *  0x100  CNT_*             RO   0           counters, see below (mod 2^32)
 *  0x200  ZBT_ADDR          RW   0           ZBT word address (mblaze_addr is [19:0]; all 32 bits kept)
 *  0x204  ZBT_DATA          RW   -           ZBT word bits [31:0]; each access is one ZBT access
 *  0x208  ZBT_WDATA_HI      RW   0           bits [35:32] of the next ZBT_DATA write
 *  0x20C  ZBT_RDATA_HI      RO   0           bits [35:32] of the last ZBT_DATA read
 *  0x210  ZBT_LANES         RW   0xF         write enables of the four 9-bit byte lanes
 *
 * Matrices: write MATRIX_SEL (matrix and row), then the row's four float32
 * words to MATRIX_DATA0..3. The write of MATRIX_DATA3 commits the row
 * (thesis: matrix_we with matrix_waddr = row, matrix_wdata = the four
 * words) and advances MATRIX_SEL's row by one (3 wraps to 0), so one
 * MATRIX_SEL write and 16 data writes load a whole matrix. Row r holds the
 * coefficients that produce output component r (x' = row 0 . v, ...), i.e.
 * row-major, the matrix multiplying a column vector.
 * Misuse:
 *  - A row commit (MATRIX_DATA3 write) inside a frame is accepted only while
 *    the pipeline is drained (STATUS.IDLE: no vertex in flight anywhere), so
 *    several objects can be drawn in one frame, each with its own world
 *    matrix: push an object's vertices, gfx3d_wait_idle(), load the next
 *    object's matrix. A row commit while vertices are in flight (a frame open
 *    and not drained, or after FRAME_END until FRAME_DONE) is refused: the
 *    row is not loaded, MATRIX_SEL does not advance, GFX3D_ERR_SEQUENCE. The
 *    thesis hardware applies matrix_we at once, so the vertices still in the
 *    transformation units would be transformed partly by the old and partly
 *    by the new matrix, a torn frame that depends on how far each vertex had
 *    got (on timing, not on the firmware). Refusing keeps every vertex
 *    transformed by the matrices the firmware meant, the same at every
 *    fidelity level; the drain is the price (the timing shows it).
 *    MATRIX_SEL and MATRIX_DATA0..2 are plain storage and may be written at
 *    any time.
 *  - MATRIX_SEL with a reserved bit set (matrix 4 and up, row 4 and up, or any
 *    bit outside [1:0] and [9:8]) is refused with GFX3D_ERR_VALUE and leaves
 *    no matrix selected: the following row commits load nothing (they are
 *    not logged again) until MATRIX_SEL is written with a valid value, so a
 *    bad select can never overwrite a matrix that was not meant.
 *
 * Vertices: write VERTEX_X, _Y, _Z, then VERTEX_W; the write of VERTEX_W
 * pushes the vertex {x, y, z, w, COLOR} into the input FIFO. If the FIFO is
 * full the bus access stalls until there is room (time passes, nothing is
 * dropped). In line-list mode vertices 2k and 2k+1 form a line; in
 * line-strip mode each vertex after the first closes a line. VERTEX_X..Z
 * hold their values: writing VERTEX_W alone pushes the last x, y, z again
 * (by design, not an error; after a soft reset they are 0).
 * Misuse (GFX3D_ERR_SEQUENCE, the vertex is refused, nothing reaches the
 * pipeline): VERTEX_W while CONTROL.ENABLE = 0 (checked first), outside a
 * frame (no FRAME_START), or after FRAME_END (the frame is drawing).
 *
 * Frames: FRAME_START (needs CONTROL.ENABLE) latches CONTROL's mode,
 * primitive and normalisation bits, CLIP_VOLUME, CLIP_ZMIN and BACKGROUND
 * for the frame (changes of CLIP_* and BACKGROUND take effect at the next
 * FRAME_START) and starts the clear of the frame buffer. A CONTROL write
 * inside a frame that changes the mode, primitive or normalisation bits is
 * accepted only while the pipeline is drained (STATUS.IDLE) and then applies
 * to the vertices that follow (e.g. 2D lines after 3D objects); while
 * vertices are in flight (or after FRAME_END until FRAME_DONE) it is refused
 * whole with GFX3D_ERR_SEQUENCE. Writes that change only ENABLE are always
 * accepted. COLOR may be written at any time: it is sampled into each vertex
 * at its VERTEX_W push (the thesis's FIFO word carries colour + x, y, z, w),
 * so a colour change never tears.
 *
 * Drain (STATUS.IDLE): 1 outside a frame, and inside an open frame once every
 * vertex pushed so far has been drawn or dropped (nothing in any FIFO or
 * unit). A STATUS read inside an open frame with vertices pushed since the
 * last drain starts a drain check (on the platform: an in-band fence after
 * the last vertex) and reads IDLE = 0; IDLE rises when the fence has left
 * the rasterizer and stays 1 until the next vertex. gfx3d_wait_idle() polls
 * it. After FRAME_END IDLE is 0 until FRAME_DONE.
 *
 * Line strips (CONTROL.LINE_STRIP): each vertex after the first of a strip
 * closes a line with the one before. A STRIP_RESTART write puts an in-band
 * restart into the vertex stream: the next vertex starts a new strip (it
 * closes no line). Misuse (GFX3D_ERR_SEQUENCE, ignored): STRIP_RESTART
 * outside an open frame or in line-list mode. Reading it returns 0 and sets
 * GFX3D_ERR_WO_READ. FRAME_END closes the vertex stream; when the
 * last pixel is in the frame buffer the accelerator sets
 * IRQ_STATUS.FRAME_DONE (thesis: eof) and STATUS.BUSY falls. CONTROL.ENABLE
 * gates what feeds the pipeline (FRAME_START, VERTEX_W); clearing it inside
 * a frame does not close the frame, and FRAME_END is accepted while disabled
 * (what is already inside is drawn).
 * Misuse (GFX3D_ERR_SEQUENCE, the command is ignored): FRAME_START while
 * CONTROL.ENABLE = 0, while a frame is open, or before the previous frame is
 * done (FRAME_END written, FRAME_DONE not yet raised); FRAME_END without an
 * open frame. FRAME_END in line-list mode after an odd number of vertices
 * ends the frame as usual but sets GFX3D_ERR_SEQUENCE: the last vertex has
 * no partner and is not drawn. Reading FRAME_START or FRAME_END returns 0,
 * starts or ends nothing and sets GFX3D_ERR_WO_READ.
 *
 * Interrupts: the line is a level, high while IRQ_STATUS & IRQ_ENABLE != 0;
 * it stays high until the firmware writes one to the pending bits. Misuse:
 * a frame done while IRQ_STATUS.FRAME_DONE is still pending from an earlier
 * frame, with IRQ_ENABLE.FRAME_DONE set (an interrupt never acknowledged),
 * sets GFX3D_ERR_IRQ_OVERRUN: FRAME_DONE stays set (one bit cannot count
 * two frames; CNT_FRAMES_DONE counts every one), the line stays high. With
 * IRQ_ENABLE.FRAME_DONE clear (a firmware that polls STATUS.BUSY) a pending
 * FRAME_DONE is just status and not an error.
 *
 * Clip volumes (Foley and van Dam's canonical view volumes):
 *   PARALLEL     -1 <= x, y <= 1, -1 <= z <= 0          (thesis Table 3.1)
 *   PERSPECTIVE  |x| <= -z, |y| <= -z, -1 <= z <= z_min (thesis Table 3.2)
 *   HOMOGENEOUS  -w <= x, y, z <= w                     (clip space)
 * CLIP_ZMIN is Foley's z_min, the front plane of the perspective volume
 * (-near/far for a frustum; 0 = no front plane). It is the largest z the
 * volume accepts, which is why the thesis's top level calls this input
 * `zmax` (Table 4.2); it is the one z bound the canonical volumes have.
 * Misuse (GFX3D_ERR_VALUE, the write is ignored): CLIP_VOLUME >= 3;
 * CLIP_ZMIN not a float in (-1, 0] (NaN, infinite, positive, or at or
 * behind the back plane z = -1), checked whatever the clip volume.
 *
 * ZBT window (the thesis's MicroBlaze port: mblaze_addr 20 bits,
 * mblaze_wdata/rdata 36 bits): set ZBT_ADDR, then each ZBT_DATA access
 * reads or writes one 36-bit ZBT word and advances ZBT_ADDR by one. A write
 * stores {ZBT_WDATA_HI[3:0], value} with the byte lanes enabled in
 * ZBT_LANES; a read returns bits [31:0] and latches bits [35:32] into
 * ZBT_RDATA_HI. Lane k is bits [9k+8 : 9k]; a pixel is two lanes
 * (GFX3D_ZBT_LANES_PIXEL0 = bits [17:0], _PIXEL1 = bits [35:18]). The
 * ZBT controller arbitrates these accesses with the rasterizer and the
 * display, so an access may stall.
 * Misuse: a ZBT_DATA access with ZBT_ADDR at or beyond the window (the ZBT's
 * size in words, at most 2^20, the 20-bit mblaze_addr) sets
 * GFX3D_ERR_ZBT_RANGE: a read returns 0 (and ZBT_RDATA_HI 0), a write is
 * dropped, ZBT_ADDR does not advance. ZBT_ADDR keeps all 32 bits as written
 * (writing it is never an error) so that a wrong address is refused at the
 * access instead of wrapping onto a valid word. Auto-increment stops at one
 * past the last word: the access after the last word is refused, it never
 * wraps to word 0.
 */
#ifndef GFX3D_REGS_H
#define GFX3D_REGS_H

/* ---- identification ---------------------------------------------------- */
#define GFX3D_ID_VALUE 0x47463344U /* "GF3D" */
#define GFX3D_VERSION_MAJOR 1U
#define GFX3D_VERSION_MINOR 0U
#define GFX3D_VERSION_VALUE ((GFX3D_VERSION_MAJOR << 16) | GFX3D_VERSION_MINOR)

/* ---- the bank ----------------------------------------------------------- */
#define GFX3D_REG_SPAN 0x1000U /* bytes decoded by the bank */

/* ---- the registers -------------------------------------------------------
 * The one list of the register map. Each entry is
 *   X(NAME, member, offset, access, reset, write_mask)
 * NAME: GFX3D_REG_<NAME> is the offset (below) and the name in log lines;
 * member: the SystemC register bank's member of that register; access: rw,
 * ro, wo or w1c (see the top of this file); reset: the value a read returns
 * after reset (STATUS: computed, IDLE outside a frame; counters read the
 * pipeline's, 0 after reset); write_mask: the bits a write stores.
 * Expand it with your own X to make a table, as the register bank and its
 * tests do; keep the list in offset order. */
#define GFX3D_REGISTERS(X)                                                                      \
  X(ID, id, 0x000U, ro, GFX3D_ID_VALUE, 0xFFFFFFFFU)                                            \
  X(VERSION, version, 0x004U, ro, GFX3D_VERSION_VALUE, 0xFFFFFFFFU)                             \
  X(CONTROL, control, 0x008U, rw, GFX3D_CONTROL_RESET, GFX3D_CONTROL_WRITE_MASK)                \
  X(STATUS, status, 0x00CU, ro, GFX3D_STATUS_IDLE, 0xFFFFFFFFU)                                 \
  X(ERROR, error, 0x010U, w1c, 0U, GFX3D_ERR_MASK)                                              \
  X(IRQ_ENABLE, irq_enable, 0x014U, rw, 0U, GFX3D_IRQ_MASK)                                     \
  X(IRQ_STATUS, irq_status, 0x018U, w1c, 0U, GFX3D_IRQ_MASK)                                    \
  X(MATRIX_SEL, matrix_sel, 0x020U, rw, 0U, GFX3D_MATRIX_SEL_WRITE_MASK)                        \
  X(MATRIX_DATA0, matrix_data0, 0x024U, rw, 0U, 0xFFFFFFFFU)                                    \
  X(MATRIX_DATA1, matrix_data1, 0x028U, rw, 0U, 0xFFFFFFFFU)                                    \
  X(MATRIX_DATA2, matrix_data2, 0x02CU, rw, 0U, 0xFFFFFFFFU)                                    \
  X(MATRIX_DATA3, matrix_data3, 0x030U, rw, 0U, 0xFFFFFFFFU) /* write commits the row */        \
  X(COLOR, color, 0x040U, rw, GFX3D_COLOR_RESET, GFX3D_RGB666_MASK)                             \
  X(BACKGROUND, background, 0x044U, rw, GFX3D_BACKGROUND_RESET, GFX3D_RGB666_MASK)              \
  X(CLIP_VOLUME, clip_volume, 0x048U, rw, GFX3D_CLIP_VOLUME_RESET, 0xFFFFFFFFU)                 \
  X(CLIP_ZMIN, clip_zmin, 0x04CU, rw, GFX3D_CLIP_ZMIN_RESET, 0xFFFFFFFFU)                       \
  X(VERTEX_X, vertex_x, 0x060U, rw, 0U, 0xFFFFFFFFU)                                            \
  X(VERTEX_Y, vertex_y, 0x064U, rw, 0U, 0xFFFFFFFFU)                                            \
  X(VERTEX_Z, vertex_z, 0x068U, rw, 0U, 0xFFFFFFFFU)                                            \
  X(VERTEX_W, vertex_w, 0x06CU, rw, 0x3F800000U, 0xFFFFFFFFU) /* 1.0f; write pushes the vertex */ \
  X(FRAME_START, frame_start, 0x080U, wo, 0U, 0xFFFFFFFFU)                                      \
  X(FRAME_END, frame_end, 0x084U, wo, 0U, 0xFFFFFFFFU)                                          \
  X(STRIP_RESTART, strip_restart, 0x088U, wo, 0U, 0xFFFFFFFFU) /* the next vertex starts a strip */ \
  X(CNT_VERTICES_IN, cnt_vertices_in, 0x100U, ro, 0U, 0xFFFFFFFFU)                              \
  X(CNT_LINES_IN, cnt_lines_in, 0x104U, ro, 0U, 0xFFFFFFFFU)                                    \
  X(CNT_LINES_DRAWN, cnt_lines_drawn, 0x108U, ro, 0U, 0xFFFFFFFFU)                              \
  X(CNT_LINES_CLIPPED, cnt_lines_clipped, 0x10CU, ro, 0U, 0xFFFFFFFFU) /* drawn after clipping */ \
  X(CNT_LINES_REJECTED, cnt_lines_rejected, 0x110U, ro, 0U, 0xFFFFFFFFU) /* not drawn at all */ \
  X(CNT_PIXELS_WRITTEN, cnt_pixels_written, 0x114U, ro, 0U, 0xFFFFFFFFU)                        \
  X(CNT_FLOAT_OVERFLOW, cnt_float_overflow, 0x118U, ro, 0U, 0xFFFFFFFFU)                        \
  X(CNT_FLOAT_UNDERFLOW, cnt_float_underflow, 0x11CU, ro, 0U, 0xFFFFFFFFU)                      \
  X(CNT_FLOAT_INVALID, cnt_float_invalid, 0x120U, ro, 0U, 0xFFFFFFFFU)                          \
  X(CNT_FLOAT_DIV_BY_ZERO, cnt_float_div_by_zero, 0x124U, ro, 0U, 0xFFFFFFFFU)                  \
  X(CNT_FRAMES_DONE, cnt_frames_done, 0x128U, ro, 0U, 0xFFFFFFFFU)                              \
  X(ZBT_ADDR, zbt_addr, 0x200U, rw, 0U, 0xFFFFFFFFU) /* all 32 bits, range-checked at ZBT_DATA */ \
  X(ZBT_DATA, zbt_data, 0x204U, rw, 0U, 0xFFFFFFFFU)                                            \
  X(ZBT_WDATA_HI, zbt_wdata_hi, 0x208U, rw, 0U, GFX3D_ZBT_HI_MASK)                              \
  X(ZBT_RDATA_HI, zbt_rdata_hi, 0x20CU, ro, 0U, 0xFFFFFFFFU)                                    \
  X(ZBT_LANES, zbt_lanes, 0x210U, rw, GFX3D_ZBT_LANES_RESET, GFX3D_ZBT_LANES_MASK)

/* ---- register offsets: GFX3D_REG_<NAME>, from the list ---------------------
 * C: enumeration constants; C++: unsigned int constants (the type the
 * offsets have always had there). */
#ifdef __cplusplus
#define GFX3D_REG_OFFSET_(NAME, member, offset, access, reset, write_mask) \
  constexpr unsigned int GFX3D_REG_##NAME = (offset);
GFX3D_REGISTERS(GFX3D_REG_OFFSET_)
#else
#define GFX3D_REG_OFFSET_(NAME, member, offset, access, reset, write_mask) GFX3D_REG_##NAME = (offset),
enum gfx3d_reg_offset { GFX3D_REGISTERS(GFX3D_REG_OFFSET_) };
#endif
#undef GFX3D_REG_OFFSET_
#define GFX3D_REG_MATRIX_DATA(c) (GFX3D_REG_MATRIX_DATA0 + 4U * (c))

/* ---- CONTROL ------------------------------------------------------------ */
#define GFX3D_CONTROL_ENABLE (1U << 0)     /* sys_en */
#define GFX3D_CONTROL_SOFT_RESET (1U << 1) /* write 1: reset bank and pipeline; reads 0 */
#define GFX3D_CONTROL_MODE_2D (1U << 2)    /* 0: 3D pipeline, 1: 2D (window clip only) */
#define GFX3D_CONTROL_LINE_STRIP (1U << 3) /* 0: line list, 1: line strip */
#define GFX3D_CONTROL_NORM_WORLD (1U << 4) /* divide by w after this unit */
#define GFX3D_CONTROL_NORM_VIEW (1U << 5)
#define GFX3D_CONTROL_NORM_PROJECTION (1U << 6) /* the thesis's NORMALIZE=1 unit */
#define GFX3D_CONTROL_NORM_SCREEN (1U << 7)
#define GFX3D_CONTROL_NORM_MASK (0xFU << 4)
#define GFX3D_CONTROL_NORM(matrix) (1U << (4U + (matrix))) /* by GFX3D_MATRIX_* */
#define GFX3D_CONTROL_WRITE_MASK 0x000000FDU /* stored bits */
#define GFX3D_CONTROL_DEFINED_MASK 0x000000FFU /* the rest are reserved (GFX3D_ERR_VALUE) */
#define GFX3D_CONTROL_RESET GFX3D_CONTROL_NORM_PROJECTION

/* ---- STATUS (read-only, computed) -------------------------------------- */
#define GFX3D_STATUS_BUSY (1U << 0)         /* a frame is open or still drawing */
#define GFX3D_STATUS_FRAME_ACTIVE (1U << 1) /* between FRAME_START and FRAME_END */
#define GFX3D_STATUS_FIFO_FULL (1U << 2)    /* a VERTEX_W write would stall */
#define GFX3D_STATUS_ERROR (1U << 3)        /* ERROR != 0 */
#define GFX3D_STATUS_IDLE (1U << 4)         /* no vertex in flight anywhere (drained; see "Drain") */
#define GFX3D_STATUS_FIFO_LEVEL_SHIFT 8U    /* input FIFO occupancy, saturating at 255 */
#define GFX3D_STATUS_FIFO_LEVEL_MASK (0xFFU << GFX3D_STATUS_FIFO_LEVEL_SHIFT)
#define GFX3D_STATUS_ERRORS_SHIFT 16U /* copy of ERROR[7:0] */
#define GFX3D_STATUS_ERRORS_MASK (0xFFU << GFX3D_STATUS_ERRORS_SHIFT)

/* ---- ERROR (sticky, write one to clear) -------------------------------- */
#define GFX3D_ERR_BUS (1U << 0)       /* unmapped, misaligned or not-4-byte access (TLM error response) */
#define GFX3D_ERR_RO_WRITE (1U << 1)  /* write to a read-only register (ignored) */
#define GFX3D_ERR_SEQUENCE (1U << 2)  /* command out of order: vertex outside a frame or while disabled, FRAME_START in a frame / before FRAME_DONE / while disabled, FRAME_END without a frame or after an odd line list, matrix row or CONTROL mode change in a frame while vertices are in flight, STRIP_RESTART outside a strip frame */
#define GFX3D_ERR_VALUE (1U << 3)     /* reserved bit or value written (e.g. CLIP_VOLUME = 3, MATRIX_SEL matrix 4); ignored */
#define GFX3D_ERR_ZBT_RANGE (1U << 4) /* ZBT_DATA access with ZBT_ADDR beyond the ZBT window */
#define GFX3D_ERR_ACCEL (1U << 5)     /* error reported by the pipeline */
#define GFX3D_ERR_WO_READ (1U << 6)   /* read of a write-only register (FRAME_START, FRAME_END): reads 0 */
#define GFX3D_ERR_IRQ_OVERRUN (1U << 7) /* frame done while FRAME_DONE was still pending and enabled */
#define GFX3D_ERR_MASK 0xFFU

/* ---- IRQ_ENABLE / IRQ_STATUS ------------------------------------------- */
#define GFX3D_IRQ_FRAME_DONE (1U << 0) /* a frame is completely drawn (eof) */
#define GFX3D_IRQ_ERROR (1U << 1)      /* an error was recorded in ERROR */
#define GFX3D_IRQ_MASK 0x3U /* the rest of IRQ_ENABLE is reserved */

/* ---- MATRIX_SEL ---------------------------------------------------------- */
#define GFX3D_MATRIX_WORLD 0U
#define GFX3D_MATRIX_VIEW 1U
#define GFX3D_MATRIX_PROJECTION 2U
#define GFX3D_MATRIX_SCREEN 3U
#define GFX3D_MATRIX_SEL_MATRIX_SHIFT 0U
#define GFX3D_MATRIX_SEL_MATRIX_MASK 0x3U
#define GFX3D_MATRIX_SEL_ROW_SHIFT 8U
#define GFX3D_MATRIX_SEL_ROW_MASK (0x3U << GFX3D_MATRIX_SEL_ROW_SHIFT)
#define GFX3D_MATRIX_SEL_WRITE_MASK (GFX3D_MATRIX_SEL_MATRIX_MASK | GFX3D_MATRIX_SEL_ROW_MASK)
/* Not masked: a matrix or row beyond 3 lands in reserved bits, which the
 * bank refuses (GFX3D_ERR_VALUE) instead of aliasing it onto matrix/row 0. */
#define GFX3D_MATRIX_SEL_VALUE(matrix, row) \
  ((((unsigned)(matrix)) << GFX3D_MATRIX_SEL_MATRIX_SHIFT) | (((unsigned)(row)) << GFX3D_MATRIX_SEL_ROW_SHIFT))

/* ---- COLOR / BACKGROUND: RGB 6:6:6 ---------------------------------------- */
#define GFX3D_RGB666_MASK 0x3FFFFU /* bits above are reserved (an RGB 8:8:8 value is refused) */
#define GFX3D_RGB666(r, g, b) \
  (((((unsigned)(r)) & 0x3FU) << 12) | ((((unsigned)(g)) & 0x3FU) << 6) | (((unsigned)(b)) & 0x3FU))
#define GFX3D_RGB666_R(c) ((((unsigned)(c)) >> 12) & 0x3FU)
#define GFX3D_RGB666_G(c) ((((unsigned)(c)) >> 6) & 0x3FU)
#define GFX3D_RGB666_B(c) (((unsigned)(c)) & 0x3FU)
#define GFX3D_COLOR_RESET GFX3D_RGB666_MASK /* white */
#define GFX3D_BACKGROUND_RESET 0U           /* black */

/* ---- CLIP_VOLUME ---------------------------------------------------------- */
#define GFX3D_CLIP_PARALLEL 0U
#define GFX3D_CLIP_PERSPECTIVE 1U
#define GFX3D_CLIP_HOMOGENEOUS 2U
#define GFX3D_CLIP_VOLUME_COUNT 3U
#define GFX3D_CLIP_VOLUME_RESET GFX3D_CLIP_PERSPECTIVE
#define GFX3D_CLIP_ZMIN_RESET 0x00000000U /* 0.0f */

/* ---- ZBT window ------------------------------------------------------------ */
#define GFX3D_ZBT_ADDR_MASK 0xFFFFFU /* 20 bits, as mblaze_addr: the window is at most 2^20 words */
#define GFX3D_ZBT_HI_MASK 0xFU       /* bits [35:32] */
#define GFX3D_ZBT_LANES_MASK 0xFU
#define GFX3D_ZBT_LANES_RESET 0xFU
#define GFX3D_ZBT_LANES_PIXEL0 0x3U /* bits [17:0] */
#define GFX3D_ZBT_LANES_PIXEL1 0xCU /* bits [35:18] */

#endif /* GFX3D_REGS_H */
