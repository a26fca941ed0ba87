// SPDX-License-Identifier: Apache-2.0
// The register bank's view of the accelerator: the abstract interface that
// the platform implements to connect the bank to the pipeline, the ZBT
// controller and the counters. The bank calls it from the bus initiator's
// thread (inside b_transport), so every call may wait(): a full input FIFO
// or a busy ZBT port stalls the bus access; nothing is dropped. Calls that
// take `delay` may instead (loosely timed) add the time they cost to it.
// The platform reports back with RegisterBank::notify_frame_done() and
// notify_accelerator_error().
#pragma once

#include <array>
#include <cstdint>

#include <systemc>

#include "gfx3d_regs.h"

namespace gfx::register_bank {

// MATRIX_SEL[1:0]: which matrix unit a row goes to (thesis matrix_sel).
enum class MatrixSel : unsigned {
  world = GFX3D_MATRIX_WORLD,
  view = GFX3D_MATRIX_VIEW,
  projection = GFX3D_MATRIX_PROJECTION,
  screen = GFX3D_MATRIX_SCREEN,
};

// CLIP_VOLUME: Foley's canonical volumes and homogeneous clip space.
enum class ClipVolume : unsigned {
  parallel = GFX3D_CLIP_PARALLEL,
  perspective = GFX3D_CLIP_PERSPECTIVE,
  homogeneous = GFX3D_CLIP_HOMOGENEOUS,
};

// A vertex as the host wrote it (float32, before the 32-to-18-bit
// converters), with the COLOR register at the time of the push.
struct HostVertex {
  float x = 0.0f, y = 0.0f, z = 0.0f, w = 1.0f;
  std::uint32_t color = 0;  // RGB 6:6:6
};

// What FRAME_START latches for the frame (see gfx3d_regs.h).
struct FrameConfig {
  bool mode_2d = false;                             // CONTROL.MODE_2D
  bool line_strip = false;                          // CONTROL.LINE_STRIP (else line list)
  std::array<bool, 4> normalize{};                  // CONTROL.NORM_*, by MatrixSel
  ClipVolume clip_volume = ClipVolume::perspective; // CLIP_VOLUME
  float clip_zmin = 0.0f;                           // CLIP_ZMIN (Foley's z_min, thesis zmax)
  std::uint32_t background = 0;                     // BACKGROUND, RGB 6:6:6
  // The 36-bit ZBT word the frame is cleared to: the background twice.
  std::uint64_t background_word() const {
    return (std::uint64_t{background} << 18) | background;
  }
};

// STATUS fields the pipeline provides.
struct Status {
  bool busy = false;          // still drawing (vertices or pixels in flight)
  unsigned fifo_level = 0;    // input FIFO occupancy (vertices)
  bool fifo_full = false;     // a push_vertex now would stall
  bool idle = false;          // inside a frame: no vertex in flight anywhere (drained)
};

// The CNT_* registers (the bank shows the low 32 bits).
struct Counters {
  std::uint64_t vertices_in = 0;
  std::uint64_t lines_in = 0;
  std::uint64_t lines_drawn = 0;
  std::uint64_t lines_clipped = 0;
  std::uint64_t lines_rejected = 0;
  std::uint64_t pixels_written = 0;
  std::uint64_t float_overflow = 0;
  std::uint64_t float_underflow = 0;
  std::uint64_t float_invalid = 0;
  std::uint64_t float_div_by_zero = 0;
};

class AcceleratorPort {
 public:
  virtual ~AcceleratorPort() = default;

  // CONTROL.SOFT_RESET: empty the pipeline, reset counters (matrices may stay).
  virtual void soft_reset() = 0;
  // The write of MATRIX_DATA3: row `row` (0..3) of matrix `matrix`, in order
  // with the vertices pushed before and after it.
  virtual void load_matrix_row(MatrixSel matrix, unsigned row, const std::array<float, 4>& values) = 0;
  // FRAME_START (accepted only when enabled and no frame is open).
  virtual void frame_start(const FrameConfig& config) = 0;
  // The write of VERTEX_W inside a frame. Blocks (wait()) while the input
  // FIFO is full, or adds its cost to delay; never drops the vertex.
  virtual void push_vertex(const HostVertex& vertex, sc_core::sc_time& delay) = 0;
  // FRAME_END: no more vertices this frame. When the frame is completely in
  // the frame buffer the platform calls RegisterBank::notify_frame_done()
  // (possibly from inside this call).
  virtual void frame_end(sc_core::sc_time& delay) = 0;

  virtual Status status() const = 0;

  // A STATUS read inside an open frame: if vertices are in flight and no
  // drain check is under way, start one (status().idle rises once every
  // vertex pushed so far has been drawn or dropped). Default: nothing.
  virtual void check_idle(sc_core::sc_time& delay) { (void)delay; }
  // CONTROL's mode, primitive or normalisation bits written inside an open
  // frame while drained: the vertices that follow use `config`'s mode_2d,
  // line_strip and normalize (the rest is as latched at FRAME_START).
  virtual void set_frame_mode(const FrameConfig& config) { (void)config; }
  // STRIP_RESTART inside a line-strip frame: in band, in order with the
  // vertices; the next vertex starts a new strip.
  virtual void strip_restart(sc_core::sc_time& delay) { (void)delay; }
  virtual Counters counters() const = 0;

  // The CPU's window onto the ZBT (thesis MicroBlaze port). addr < zbt_words()
  // (the bank checks); data is 36 bits; lanes = 4 byte-lane write enables.
  virtual std::uint32_t zbt_words() const = 0;
  virtual std::uint64_t zbt_read(std::uint32_t addr, sc_core::sc_time& delay) = 0;
  virtual void zbt_write(std::uint32_t addr, std::uint64_t data, unsigned lanes,
                         sc_core::sc_time& delay) = 0;
};

}  // namespace gfx::register_bank
