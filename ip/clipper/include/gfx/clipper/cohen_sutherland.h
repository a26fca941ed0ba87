// SPDX-License-Identifier: Apache-2.0
// The Cohen-Sutherland loop shared by the 3D and 2D clippers, over a
// geometry (outcodes, plane intersections, final snap) and a point type.
// Steps 1 and 2 are the geometry's outcodes_if_finite (float18 in 3D does
// both endpoints at once).
//
//   1. Non-finite coordinate: rejected_non_finite (no arithmetic done).
//   2. Outcodes oc0, oc1. Both 0: accepted, inputs returned bit for bit.
//      oc0 & oc1 != 0: rejected_outside.
//   3. Loop: e_i = outcode(q_i) & ~mask_i. If e0 | e1 == 0, stop. If
//      e0 & e1 != 0, rejected_clipped_away. Otherwise take q0 if e0 != 0,
//      else q1, and the lowest set bit of its e; move it onto that plane
//      (edge intersection + snap); add the plane to its mask; recompute its
//      outcode.
//   4. Bits that appear at the moved endpoint but were not in its original
//      outcode and are not set in the other endpoint's e are rounding
//      residues (in exact arithmetic a point between two points inside a
//      plane is inside it): they go into the mask too. Bits that the other
//      endpoint shares are real (the line passes beside an edge or corner)
//      and reject in step 3.
//   5. When the loop stops, bits left in an endpoint's outcode are residues
//      of planes in its mask (the endpoint was clipped onto the plane, a later
//      intersection's rounding moved it marginally off): the geometry's
//      snap_inside clamps those coordinates onto their planes. The outcodes
//      are checked again in T: an accepted segment never has a non-zero
//      outcode.
//
// Bound: an endpoint is only ever moved onto planes of its own original
// outcode (fresh bits are masked or reject), each at most once (mask), and
// oc0 & oc1 == 0, so there are at most popcount(oc0 | oc1) <= kPlanes
// intersections (6 in 3D, 4 in 2D) and as many loop iterations plus one.
//
// Rejected results return the input points; planes_clipped counts the
// intersections computed (also for rejections after clipping).
#pragma once

#include <cstdint>

#include "gfx/clipper/clip_status.h"
#include "gfx/numeric/float_flags.h"

namespace gfx::clipper {

// What a clip gives, in 3D (ClipResult, clip_line.h) and 2D (ClipResult2d,
// clip_line_2d.h).
template <class Point>
struct ClipResultOf {
  ClipStatus status;
  Point p0, p1;                     // the clipped segment (the inputs when rejected)
  std::uint8_t outcode0, outcode1;  // initial outcodes (0 for non-finite input)
  int planes_clipped;               // endpoint-plane intersections computed, <= 6 (3D) or 4 (2D)
};

}  // namespace gfx::clipper

namespace gfx::clipper::detail {

inline int lowest_bit(std::uint8_t bits) {
  int i = 0;
  while (((bits >> i) & 1u) == 0) ++i;
  return i;
}

template <class Point, class Geometry>
ClipResultOf<Point> cohen_sutherland(const Geometry& g, const Point& p0, const Point& p1,
                                     numeric::FloatFlags& f) {
  ClipResultOf<Point> r{ClipStatus::accepted, p0, p1, 0, 0, 0};
  std::uint8_t oc[2];
  if (!g.outcodes_if_finite(p0, p1, oc, f)) {  // steps 1 and 2
    r.status = ClipStatus::rejected_non_finite;
    return r;
  }
  r.outcode0 = oc[0];
  r.outcode1 = oc[1];
  if ((oc[0] | oc[1]) == 0) return r;
  if ((oc[0] & oc[1]) != 0) {
    r.status = ClipStatus::rejected_outside;
    return r;
  }

  Point q[2] = {p0, p1};
  std::uint8_t code[2] = {oc[0], oc[1]};
  std::uint8_t mask[2] = {0, 0};
  for (;;) {
    const std::uint8_t e0 = code[0] & static_cast<std::uint8_t>(~mask[0]);
    const std::uint8_t e1 = code[1] & static_cast<std::uint8_t>(~mask[1]);
    if ((e0 | e1) == 0) break;
    if ((e0 & e1) != 0) {
      r.status = ClipStatus::rejected_clipped_away;
      return r;
    }
    const int i = e0 != 0 ? 0 : 1;
    const int plane = lowest_bit(i == 0 ? e0 : e1);
    const auto bit = static_cast<std::uint8_t>(1u << plane);
    Point moved;
    ++r.planes_clipped;
    if (!g.intersect(plane, q[i], q[1 - i], moved, f)) {
      r.status = ClipStatus::rejected_overflow;
      return r;
    }
    q[i] = moved;
    mask[i] |= bit;
    code[i] = g.outcode(q[i], f);
    const auto fresh = static_cast<std::uint8_t>(code[i] & ~oc[i] & ~mask[i]);
    const auto other_e = static_cast<std::uint8_t>(code[1 - i] & ~mask[1 - i]);
    mask[i] |= static_cast<std::uint8_t>(fresh & ~other_e);
  }

  for (int i = 0; i < 2; ++i) {
    if (code[i] == 0) continue;
    g.snap_inside(q[i], f);
    code[i] = g.outcode(q[i], f);
  }
  if ((code[0] | code[1]) != 0) {
    // Unreachable by snap_inside's construction; kept so that the guarantee
    // "drawn segments have outcode 0" does not rest on that argument alone.
    r.status = ClipStatus::rejected_clipped_away;
    return r;
  }
  r.status = ClipStatus::clipped;
  r.p0 = q[0];
  r.p1 = q[1];
  return r;
}

}  // namespace gfx::clipper::detail
