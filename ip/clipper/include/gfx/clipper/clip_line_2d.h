// SPDX-License-Identifier: Apache-2.0
// 2D Cohen-Sutherland line clipping against a window (the accelerator's 2D
// mode; thesis sections 3.2 and 3.2.1), with the same loop, guarantees and
// edge intersection calculator as the 3D clipper (clip_line.h).
//
// 4-bit outcodes, numbered like the first four 3D bits:
//   bit 0 above  y > y_max     bit 2 right  x > x_max
//   bit 1 below  y < y_min     bit 3 left   x < x_min
// ("above" is larger y; in screen space with y growing downwards that is the
// lower edge of the picture). The thesis numbers the same four regions the
// other way round ("bit 1 for left, bit 2 for right, bit 3 for below and bit
// 4 for above"): its bit k is our bit 4 - k.
//
// Edge intersections, as in the thesis's bottom-edge example
// x = x0 + (x1 - x0)(y_min - y0)/(y1 - y0), i.e. A = x0, B = F = y_min,
// C = y0, D = x1, E = y1, in the operation order of edge_intersection.h:
//
//   plane         h(P) = t2    t3 = h(P) - h(Q)   interpolated   snapped
//   above  (0)    y_max - y    y' - y             x              y := y_max
//   below  (1)    y_min - y    y' - y             x              y := y_min
//   right  (2)    x_max - x    x' - x             y              x := x_max
//   left   (3)    x_min - x    x' - x             y              x := x_min
//
// with the base P the endpoint nearer the edge (|h| <=, ties to the clipped
// one). The final clamp puts x into [x_min, x_max] and y into [y_min, y_max].
// The window needs x_min <= x_max and y_min <= y_max.
#pragma once

#include <cstdint>

#include "gfx/clipper/clip_status.h"
#include "gfx/clipper/cohen_sutherland.h"
#include "gfx/clipper/edge_intersection.h"
#include "gfx/clipper/outcode.h"

namespace gfx::clipper {

template <class T>
struct Vec2 {
  T x{}, y{};
};

template <class T>
struct ClipWindow {
  T x_min, y_min, x_max, y_max;
};

template <class T>
using ClipResult2d = ClipResultOf<Vec2<T>>;

template <class T>
std::uint8_t outcode_2d(const Vec2<T>& p, const ClipWindow<T>& w, FloatFlags& f) {
  using N = NumberFormat<T>;
  const bool above = N::gt(p.y, w.y_max, f);
  const bool below = N::lt(p.y, w.y_min, f);
  const bool right = N::gt(p.x, w.x_max, f);
  const bool left = N::lt(p.x, w.x_min, f);
  return static_cast<std::uint8_t>((above ? kAbove : 0) | (below ? kBelow : 0) | (right ? kRight : 0) |
                                   (left ? kLeft : 0));
}

namespace detail {

template <class T>
struct WindowGeometry {
  using N = NumberFormat<T>;
  const ClipWindow<T>& w;

  std::uint8_t outcode(const Vec2<T>& p, FloatFlags& f) const { return outcode_2d(p, w, f); }
  bool outcodes_if_finite(const Vec2<T>& p0, const Vec2<T>& p1, std::uint8_t oc[2], FloatFlags& f) const {
    const auto finite = [](const Vec2<T>& p) { return N::is_finite(p.x) && N::is_finite(p.y); };
    if (!finite(p0) || !finite(p1)) return false;
    oc[0] = outcode(p0, f);
    oc[1] = outcode(p1, f);
    return true;
  }

  bool intersect(int plane, const Vec2<T>& clipped, const Vec2<T>& other, Vec2<T>& out, FloatFlags& f) const {
    const auto pl = static_cast<Plane>(plane);
    const bool y_edge = pl == Plane::above || pl == Plane::below;
    const T edge = pl == Plane::above ? w.y_max : pl == Plane::below ? w.y_min : pl == Plane::right ? w.x_max : w.x_min;
    T Vec2<T>::*bound = y_edge ? &Vec2<T>::y : &Vec2<T>::x;
    T Vec2<T>::*free = y_edge ? &Vec2<T>::x : &Vec2<T>::y;
    const T h_clipped = N::sub(edge, clipped.*bound, f);
    const T h_other = N::sub(edge, other.*bound, f);
    const bool from_clipped = N::le(magnitude(h_clipped, f), magnitude(h_other, f), f);
    const Vec2<T>& p = from_clipped ? clipped : other;
    const Vec2<T>& q = from_clipped ? other : clipped;
    const T t2 = from_clipped ? h_clipped : h_other;
    const T t3 = N::sub(q.*bound, p.*bound, f);
    if (!N::is_finite(t2) || !N::is_finite(t3)) return false;
    const EdgeRatio<T> t = edge_ratio(t2, t3, f);
    Vec2<T> r;
    r.*free = edge_lerp(p.*free, q.*free, t, f);
    if (!N::is_finite(r.*free)) return false;
    r.*bound = edge;
    out = r;
    return true;
  }

  void snap_inside(Vec2<T>& p, FloatFlags& f) const {
    if (N::lt(p.x, w.x_min, f)) p.x = w.x_min;
    else if (N::gt(p.x, w.x_max, f)) p.x = w.x_max;
    if (N::lt(p.y, w.y_min, f)) p.y = w.y_min;
    else if (N::gt(p.y, w.y_max, f)) p.y = w.y_max;
  }
};

}  // namespace detail

template <class T>
ClipResult2d<T> clip_line_2d(const Vec2<T>& p0, const Vec2<T>& p1, const ClipWindow<T>& window, FloatFlags& flags) {
  return detail::cohen_sutherland(detail::WindowGeometry<T>{window}, p0, p1, flags);
}

}  // namespace gfx::clipper
