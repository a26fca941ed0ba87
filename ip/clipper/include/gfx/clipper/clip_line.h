// SPDX-License-Identifier: Apache-2.0
// Cohen-Sutherland 3D line clipping (thesis section 3.2.2) against the
// parallel, perspective or homogeneous clip volume (outcode.h), with the
// edge intersection calculator (edge_intersection.h). The loop and its
// termination bound (at most 6 intersections) are in cohen_sutherland.h.
//
// Guarantees, in every number format T:
// - NaN or infinite x, y, z or w: rejected_non_finite, nothing computed.
// - Both outcodes 0: accepted, the inputs returned bit for bit.
// - Drawn (accepted or clipped) segments have outcode 0 at both ends, checked
//   in T; an endpoint that was inside is returned bit for bit.
// - Each clipped endpoint is snapped exactly onto the plane it was clipped
//   against. When a later intersection's rounding leaves it marginally
//   outside a plane it was already clipped onto (or, in the perspective
//   volume, a residual z change tips x or y over a side plane), the final
//   step clamps those coordinates onto their planes, in this order:
//     parallel     x, y into [-1, 1], z into [-1, 0]
//     perspective  z into [-1, z_min] first, then x and y into [z, -z]
//     homogeneous  w := +0 if w < 0 (a point at the eye, rounded), then
//                  x, y, z into [-w, w]
//   These moves are of rounding size (see cohen_sutherland.h).
// - w: interpolated in the homogeneous volume; in the parallel and
//   perspective volumes it passes through (a clipped endpoint keeps its w),
//   as the thesis's units ignore it.
#pragma once

#include <cstdint>

#include "gfx/clipper/clip_status.h"
#include "gfx/clipper/cohen_sutherland.h"
#include "gfx/clipper/edge_intersection.h"
#include "gfx/clipper/outcode.h"

namespace gfx::clipper {

template <class T>
using ClipResult = ClipResultOf<Vec4<T>>;

namespace detail {

template <class T>
struct VolumeGeometry {
  using N = NumberFormat<T>;
  const ClipVolume<T>& v;

  bool outcodes_if_finite(const Vec4<T>& p0, const Vec4<T>& p1, std::uint8_t oc[2], FloatFlags& f) const {
    return clipper::outcodes_if_finite(p0, p1, v, oc, f);
  }
  std::uint8_t outcode(const Vec4<T>& p, FloatFlags& f) const { return clipper::outcode(p, v, f); }
  bool intersect(int plane, const Vec4<T>& clipped, const Vec4<T>& other, Vec4<T>& out, FloatFlags& f) const {
    return intersect_plane(static_cast<Plane>(plane), clipped, other, v, out, f);
  }

  // Clamp c into [lo, hi] (lo <= hi).
  static void clamp(T& c, T lo, T hi, FloatFlags& f) {
    if (N::lt(c, lo, f)) c = lo;
    else if (N::gt(c, hi, f)) c = hi;
  }

  void snap_inside(Vec4<T>& p, FloatFlags& f) const {
    const T one = N::one();
    const T minus_one = N::neg(one);
    switch (v.kind) {
      case Volume::parallel:
        clamp(p.x, minus_one, one, f);
        clamp(p.y, minus_one, one, f);
        clamp(p.z, minus_one, N::zero(), f);
        break;
      case Volume::perspective:
        clamp(p.z, minus_one, v.z_min, f);
        clamp(p.x, p.z, N::neg(p.z), f);
        clamp(p.y, p.z, N::neg(p.z), f);
        break;
      case Volume::homogeneous:
        if (N::lt(p.w, N::zero(), f)) p.w = N::zero();
        clamp(p.x, N::neg(p.w), p.w, f);
        clamp(p.y, N::neg(p.w), p.w, f);
        clamp(p.z, N::neg(p.w), p.w, f);
        break;
    }
  }
};

}  // namespace detail

template <class T>
ClipResult<T> clip_line(const Vec4<T>& p0, const Vec4<T>& p1, const ClipVolume<T>& vol, FloatFlags& flags) {
  return detail::cohen_sutherland(detail::VolumeGeometry<T>{vol}, p0, p1, flags);
}

}  // namespace gfx::clipper
