// SPDX-License-Identifier: Apache-2.0
// Bresenham line drawer: the rasterizer's algorithm core (thesis 3.3.1),
// all eight octants, one pixel per step() so a timed module can charge one
// cycle per pixel.
//
// Decision variable, in the thesis's names. Along the major axis (the one
// with the larger |delta|; x when |dx| == |dy|) the drawer advances one pixel
// per step; with DM = |major delta| and DN = |minor delta| it keeps
//
//   E = 2 F(M),  F(X, Y) = DN.X - DM.Y + c,
//
// F of the midpoint M between the two candidate pixels of the current
// column, F = 0 on the ideal line. Start: E = -DM (the midpoint half a pixel
// beside the first endpoint), dE- = 2 DN, dE+ = 2 (DN - DM). Each column:
//
//   if E <= 0:  E += dE-          (stay on the minor coordinate)
//   else:       E += dE+, minor++ (step the minor coordinate)
//
// which is the thesis's loop; the first decision (E = -DM <= 0) always stays,
// so the first pixel is the first endpoint.
//
// Canonical order: the endpoints are swapped, if needed, so that the minor
// coordinate never decreases along the walk (for horizontal and vertical
// lines, so that the major coordinate increases). The major coordinate then
// moves by +1 or -1. So the pixel set does not depend on which endpoint comes
// first, and the thesis's test `E <= 0` gives one tie rule for every octant:
//
//   Tie rule: when the ideal line passes exactly midway between two pixels
//   (E == 0), the pixel with the SMALLER minor coordinate wins: for x-major
//   lines the upper pixel on screen (smaller y), for y-major lines the left
//   pixel (smaller x).
//
// Guarantees: exactly max(|dx|, |dy|) + 1 pixels, one per major coordinate;
// both endpoints drawn; 8-connected; every pixel within half a pixel of the
// ideal line along the minor axis (exactly half only at a tie, decided as
// above). Coordinates may be any ints with |delta| < 2^29 (E stays in int).
#pragma once

#include <cstdlib>
#include <utility>

namespace gfx::rasterizer {

struct Pixel {
  int x;
  int y;
  friend bool operator==(Pixel a, Pixel b) { return a.x == b.x && a.y == b.y; }
  friend bool operator!=(Pixel a, Pixel b) { return !(a == b); }
};

class LineDrawer {
 public:
  // Begins the line from (x0, y0) to (x1, y1); pixel() is then its first pixel.
  void start(int x0, int y0, int x1, int y1) {
    int dx = x1 - x0, dy = y1 - y0;
    x_major_ = std::abs(dx) >= std::abs(dy);
    int d_minor = x_major_ ? dy : dx;
    int d_major = x_major_ ? dx : dy;
    if (d_minor < 0 || (d_minor == 0 && d_major < 0)) {  // canonical order
      std::swap(x0, x1);
      std::swap(y0, y1);
      d_minor = -d_minor;
      d_major = -d_major;
    }
    const int dm = std::abs(d_major);
    major_step_ = d_major < 0 ? -1 : 1;
    major_ = x_major_ ? x0 : y0;
    minor_ = x_major_ ? y0 : x0;
    dE_minus_ = 2 * d_minor;
    dE_plus_ = 2 * (d_minor - dm);
    e_ = -dm + dE_minus_;  // first column decided: E = -DM <= 0, stay
    count_ = dm + 1;
    remaining_ = count_;
  }

  bool done() const { return remaining_ == 0; }

  // The current pixel (valid while !done()).
  Pixel pixel() const { return x_major_ ? Pixel{major_, minor_} : Pixel{minor_, major_}; }

  // Advances to the next pixel: one major step, a minor step when E > 0.
  void step() {
    if (--remaining_ <= 0) {
      remaining_ = 0;
      return;
    }
    major_ += major_step_;
    if (e_ <= 0) {
      e_ += dE_minus_;
    } else {
      e_ += dE_plus_;
      ++minor_;
    }
  }

  // Pixels of the line started last: max(|dx|, |dy|) + 1 (0 before any start).
  int pixel_count() const { return count_; }

  // E for the next column's decision (for traces and tests).
  int decision_variable() const { return e_; }

 private:
  bool x_major_ = true;
  int major_ = 0, minor_ = 0, major_step_ = 1;
  int e_ = 0, dE_minus_ = 0, dE_plus_ = 0;
  int count_ = 0, remaining_ = 0;
};

}  // namespace gfx::rasterizer
