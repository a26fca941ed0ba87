/* gfx3d_regs.h: THE register map of the gfx3d accelerator.
 *
 * The single source of offsets, bit fields, enums and reset values: the C
 * driver and the SystemC register bank (ip/register_bank) both include this
 * header, so the two cannot drift. Plain C99 macros, usable from C++.
 *
 * All registers are 32 bits wide, 4-byte aligned, accessed only as whole
 * words (anything else is a bus error, see GFX3D_ERR_BUS). Offsets are from
 * the bank's base address (XPAR_GFX3D_0_BASEADDR). Access types:
 *   RW    read/write          RO    read-only (a write sets GFX3D_ERR_RO_WRITE,
 *   W1C   write one to clear        is ignored and answered OK)
 *   WO    write-only command (reads return 0)
 * Floats are IEEE-754 float32 bit patterns (the host side of the thesis's
 * 32-bit to 18-bit converters).
 *
 *  offset name              acc  reset       meaning
 *  0x000  ID                RO   0x47463344  'GF3D'
 *  0x004  VERSION           RO   0x00010000  major [31:16], minor [15:0]
 *  0x008  CONTROL           RW   0x00000040  enable, soft reset, mode, primitive, normalisation
 *  0x00C  STATUS            RO   -           busy, frame active, FIFO level, error summary
 *  0x010  ERROR             W1C  0           sticky error bits (GFX3D_ERR_*)
 *  0x014  IRQ_ENABLE        RW   0           GFX3D_IRQ_* bits that drive the interrupt line
 *  0x018  IRQ_STATUS        W1C  0           raw GFX3D_IRQ_* bits (set whether enabled or not)
 *  0x020  MATRIX_SEL        RW   0           matrix [1:0] (matrix_sel), row [9:8] (matrix_waddr)
 *  0x024  MATRIX_DATA0..3   RW   0           row words, columns 0..3 (0x024, 0x028, 0x02C, 0x030)
 *  0x040  COLOR             RW   0x3FFFF     RGB 6:6:6 of the following vertices
 *  0x044  BACKGROUND        RW   0           RGB 6:6:6 the frame is cleared to
 *  0x048  CLIP_VOLUME       RW   1           GFX3D_CLIP_* (perspective)
 *  0x04C  CLIP_ZMIN         RW   0x00000000  float32 z_min (see below)
 *  0x060  VERTEX_X..W       RW   0           float32 x, y, z, w (0x060, 0x064, 0x068, 0x06C)
 *  0x080  FRAME_START       WO   -           begin a frame (clear to BACKGROUND)
 *  0x084  FRAME_END         WO   -           no more vertices for this frame
 *  0x100  CNT_*             RO   0           counters, see below (mod 2^32)
 *  0x200  ZBT_ADDR          RW   0           ZBT word address [19:0] (mblaze_addr)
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
 * row-major, the matrix multiplying a column vector. Matrix loads go to the
 * pipeline in order with the vertices around them.
 *
 * Vertices: write VERTEX_X, _Y, _Z, then VERTEX_W; the write of VERTEX_W
 * pushes the vertex {x, y, z, w, COLOR} into the input FIFO. If the FIFO is
 * full the bus access stalls until there is room (time passes, nothing is
 * dropped). A vertex pushed outside a frame (no FRAME_START) is refused and
 * sets GFX3D_ERR_SEQUENCE. In line-list mode vertices 2k and 2k+1 form a
 * line; in line-strip mode each vertex after the first closes a line.
 *
 * Frames: FRAME_START (needs CONTROL.ENABLE) latches CONTROL's mode,
 * primitive and normalisation bits, CLIP_VOLUME, CLIP_ZMIN and BACKGROUND
 * for the frame (changes take effect at the next FRAME_START) and starts the
 * clear of the frame buffer. FRAME_END closes the vertex stream; when the
 * last pixel is in the frame buffer the accelerator sets
 * IRQ_STATUS.FRAME_DONE (thesis: eof) and STATUS.BUSY falls.
 *
 * Clip volumes (Foley and van Dam's canonical view volumes):
 *   PARALLEL     -1 <= x, y <= 1, -1 <= z <= 0          (thesis Table 3.1)
 *   PERSPECTIVE  |x| <= -z, |y| <= -z, -1 <= z <= z_min (thesis Table 3.2)
 *   HOMOGENEOUS  -w <= x, y, z <= w                     (clip space)
 * CLIP_ZMIN is Foley's z_min, the front plane of the perspective volume
 * (-near/far for a frustum; 0 = no front plane). It is the largest z the
 * volume accepts, which is why the thesis's top level calls this input
 * `zmax` (Table 4.2); it is the one z bound the canonical volumes have.
 *
 * ZBT window (the thesis's MicroBlaze port: mblaze_addr 20 bits,
 * mblaze_wdata/rdata 36 bits): set ZBT_ADDR, then each ZBT_DATA access
 * reads or writes one 36-bit ZBT word and advances ZBT_ADDR by one. A write
 * stores {ZBT_WDATA_HI[3:0], value} with the byte lanes enabled in
 * ZBT_LANES; a read returns bits [31:0] and latches bits [35:32] into
 * ZBT_RDATA_HI. Lane k is bits [9k+8 : 9k]; a pixel is two lanes
 * (GFX3D_ZBT_LANES_PIXEL0 = bits [17:0], _PIXEL1 = bits [35:18]). An address
 * beyond the ZBT sets GFX3D_ERR_ZBT_RANGE (reads return 0, writes are
 * dropped). The ZBT controller arbitrates these accesses with the
 * rasterizer and the display, so an access may stall.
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

/* ---- register offsets --------------------------------------------------- */
#define GFX3D_REG_ID 0x000U
#define GFX3D_REG_VERSION 0x004U
#define GFX3D_REG_CONTROL 0x008U
#define GFX3D_REG_STATUS 0x00CU
#define GFX3D_REG_ERROR 0x010U
#define GFX3D_REG_IRQ_ENABLE 0x014U
#define GFX3D_REG_IRQ_STATUS 0x018U

#define GFX3D_REG_MATRIX_SEL 0x020U
#define GFX3D_REG_MATRIX_DATA0 0x024U
#define GFX3D_REG_MATRIX_DATA1 0x028U
#define GFX3D_REG_MATRIX_DATA2 0x02CU
#define GFX3D_REG_MATRIX_DATA3 0x030U /* write commits the row */
#define GFX3D_REG_MATRIX_DATA(c) (GFX3D_REG_MATRIX_DATA0 + 4U * (c))

#define GFX3D_REG_COLOR 0x040U
#define GFX3D_REG_BACKGROUND 0x044U
#define GFX3D_REG_CLIP_VOLUME 0x048U
#define GFX3D_REG_CLIP_ZMIN 0x04CU

#define GFX3D_REG_VERTEX_X 0x060U
#define GFX3D_REG_VERTEX_Y 0x064U
#define GFX3D_REG_VERTEX_Z 0x068U
#define GFX3D_REG_VERTEX_W 0x06CU /* write pushes the vertex */

#define GFX3D_REG_FRAME_START 0x080U
#define GFX3D_REG_FRAME_END 0x084U

#define GFX3D_REG_CNT_VERTICES_IN 0x100U
#define GFX3D_REG_CNT_LINES_IN 0x104U
#define GFX3D_REG_CNT_LINES_DRAWN 0x108U
#define GFX3D_REG_CNT_LINES_CLIPPED 0x10CU  /* drawn after clipping */
#define GFX3D_REG_CNT_LINES_REJECTED 0x110U /* not drawn at all */
#define GFX3D_REG_CNT_PIXELS_WRITTEN 0x114U
#define GFX3D_REG_CNT_FLOAT_OVERFLOW 0x118U
#define GFX3D_REG_CNT_FLOAT_UNDERFLOW 0x11CU
#define GFX3D_REG_CNT_FLOAT_INVALID 0x120U
#define GFX3D_REG_CNT_FLOAT_DIV_BY_ZERO 0x124U
#define GFX3D_REG_CNT_FRAMES_DONE 0x128U

#define GFX3D_REG_ZBT_ADDR 0x200U
#define GFX3D_REG_ZBT_DATA 0x204U
#define GFX3D_REG_ZBT_WDATA_HI 0x208U
#define GFX3D_REG_ZBT_RDATA_HI 0x20CU
#define GFX3D_REG_ZBT_LANES 0x210U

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
#define GFX3D_CONTROL_RESET GFX3D_CONTROL_NORM_PROJECTION

/* ---- STATUS (read-only, computed) -------------------------------------- */
#define GFX3D_STATUS_BUSY (1U << 0)         /* a frame is open or still drawing */
#define GFX3D_STATUS_FRAME_ACTIVE (1U << 1) /* between FRAME_START and FRAME_END */
#define GFX3D_STATUS_FIFO_FULL (1U << 2)    /* a VERTEX_W write would stall */
#define GFX3D_STATUS_ERROR (1U << 3)        /* ERROR != 0 */
#define GFX3D_STATUS_FIFO_LEVEL_SHIFT 8U    /* input FIFO occupancy, saturating at 255 */
#define GFX3D_STATUS_FIFO_LEVEL_MASK (0xFFU << GFX3D_STATUS_FIFO_LEVEL_SHIFT)
#define GFX3D_STATUS_ERRORS_SHIFT 16U /* copy of ERROR[7:0] */
#define GFX3D_STATUS_ERRORS_MASK (0xFFU << GFX3D_STATUS_ERRORS_SHIFT)

/* ---- ERROR (sticky, write one to clear) -------------------------------- */
#define GFX3D_ERR_BUS (1U << 0)       /* unmapped, misaligned or not-4-byte access */
#define GFX3D_ERR_RO_WRITE (1U << 1)  /* write to a read-only register (ignored) */
#define GFX3D_ERR_SEQUENCE (1U << 2)  /* vertex outside a frame, FRAME_START in a frame or while disabled, FRAME_END without a frame */
#define GFX3D_ERR_VALUE (1U << 3)     /* reserved value written (e.g. CLIP_VOLUME = 3); ignored */
#define GFX3D_ERR_ZBT_RANGE (1U << 4) /* ZBT window address beyond the ZBT */
#define GFX3D_ERR_ACCEL (1U << 5)     /* error reported by the pipeline */
#define GFX3D_ERR_MASK 0x3FU

/* ---- IRQ_ENABLE / IRQ_STATUS ------------------------------------------- */
#define GFX3D_IRQ_FRAME_DONE (1U << 0) /* a frame is completely drawn (eof) */
#define GFX3D_IRQ_ERROR (1U << 1)      /* an error was recorded in ERROR */
#define GFX3D_IRQ_MASK 0x3U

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
#define GFX3D_MATRIX_SEL_VALUE(matrix, row) \
  ((((matrix) & 0x3U) << GFX3D_MATRIX_SEL_MATRIX_SHIFT) | (((row) & 0x3U) << GFX3D_MATRIX_SEL_ROW_SHIFT))

/* ---- COLOR / BACKGROUND: RGB 6:6:6 ---------------------------------------- */
#define GFX3D_RGB666_MASK 0x3FFFFU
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
#define GFX3D_ZBT_ADDR_MASK 0xFFFFFU /* 20 bits, as mblaze_addr */
#define GFX3D_ZBT_HI_MASK 0xFU       /* bits [35:32] */
#define GFX3D_ZBT_LANES_MASK 0xFU
#define GFX3D_ZBT_LANES_RESET 0xFU
#define GFX3D_ZBT_LANES_PIXEL0 0x3U /* bits [17:0] */
#define GFX3D_ZBT_LANES_PIXEL1 0xCU /* bits [35:18] */

#endif /* GFX3D_REGS_H */
