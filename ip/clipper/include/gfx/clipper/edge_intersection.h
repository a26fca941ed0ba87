// SPDX-License-Identifier: Apache-2.0
// The edge intersection calculator of the clipping unit (thesis Fig. 3.9)
// and the mapping of every clip plane (Tables 3.3 and 3.4, plus homogeneous
// clip space) onto it.
//
// The calculator computes r = A + (D - A)(F - C)/(E - C): the coordinate A of
// the line's point P (the "base"), moved towards the coordinate D of the
// other point Q by the fraction t = (F - C)/(E - C) at which the line meets
// the plane. B (= F in the thesis's example) is the plane's value of the
// clipped coordinate, which the clipper writes directly (the "snap").
// Fixed operation order, so float18 results are reproducible bit for bit:
//
//   t2 = F - C                 numerator   h(P)         (per plane, below)
//   t3 = E - C                 denominator h(P) - h(Q)  (per plane, below)
//   t4 = t2 / t3               t
//   t4 := 0 if t4 is NaN or t4 < 0;  t4 := 1 if t4 > 1
//   t1 = D - A
//   t5 = t1 * t4               (normally)
//   t5 = (t1 / t3) * t2        (only if t4 flushed to zero although t2/t3 > 0;
//                               t5 := 0 if that is not finite)
//   r  = A + t5
//
// Division first (the thesis's expression could be read either way): with t
// in [0, 1] no intermediate exceeds the size of the coordinates, whereas
// (D - A)(F - C) overflows float18 (largest 65528) as soon as coordinates pass
// about 256, and underflows (below 2^-14, flushed to zero) for differences
// under about 2^-7. The one exception: float18 flushes a t below 2^-14 to
// zero, which happens when the far point is more than 16384 times farther
// from the plane than the base (a vertex far behind the camera); t1 * 0 would
// then drop the whole offset (up to 2^-14 |D - A|). That case uses the slope
// (D - A)/(E - C) instead, as the thesis's 2D form x = (y_min - y1)/m + x1
// does: multiplying first would overflow there (|t1 * t2| > 65528 once the
// far point passes about 40000), and the slope can only overflow when
// |D - A| > 2^30 |F - C|; if it does, or underflows, t5 falls back to 0 or
// to less than 2^-14 |F - C|. In float32 and double t would have to fall
// below 1e-38 or 1e-308 for this branch to run.
//
// The clamp is a no-op whenever F lies between C and E (rounding is monotone
// and 0 and 1 are exact); it keeps the point on the segment when rounding or
// a cancelling denominator would throw it past an end, or when t3 = 0
// (t = +-inf or NaN).
//
// Per plane: h(P) is the plane's numerator "F - C" at the base P; the
// denominator "E - C" is h(P) - h(Q), computed from coordinate differences as
// in the tables. P's coordinates are plain, Q's primed. "Interpolated" are the
// coordinates computed with r = A + t5 (A from P, D from Q); the remaining
// coordinate is then snapped exactly onto the plane from the new point.
//
//   volume       plane  (bit)        h(P) = t2       t3 = h(P) - h(Q)          interpolated  snapped
//   parallel     above  y = 1   (0)  1 - y           y' - y                    x, z          y := 1
//   (Table 3.3)  below  y = -1  (1)  (-1) - y        y' - y                    x, z          y := -1
//                right  x = 1   (2)  1 - x           x' - x                    y, z          x := 1
//                left   x = -1  (3)  (-1) - x        x' - x                    y, z          x := -1
//                behind z = -1  (4)  (-1) - z        z' - z                    x, y          z := -1
//                front  z = 0   (5)  -z              z' - z                    x, y          z := 0
//   perspective  above  y = -z  (0)  (-z) - y        (y' - y) + (z' - z)       x, z          y := -z
//   (Table 3.4)  below  y = z   (1)  z - y           (y' - y) - (z' - z)       x, z          y := z
//                right  x = -z  (2)  (-z) - x        (x' - x) + (z' - z)       y, z          x := -z
//                left   x = z   (3)  z - x           (x' - x) - (z' - z)       y, z          x := z
//                behind z = -1  (4)  (-1) - z        z' - z                    x, y          z := -1
//                front  z=z_min (5)  z_min - z       z' - z                    x, y          z := z_min
//   homogeneous  above  y = w   (0)  w - y           (y' - y) - (w' - w)       x, z, w       y := w
//                below  y = -w  (1)  (-w) - y        (y' - y) + (w' - w)       x, z, w       y := -w
//                right  x = w   (2)  w - x           (x' - x) - (w' - w)       y, z, w       x := w
//                left   x = -w  (3)  (-w) - x        (x' - x) + (w' - w)       y, z, w       x := -w
//                behind z = w   (4)  w - z           (z' - z) - (w' - w)       x, y, w       z := w
//                front  z = -w  (5)  (-w) - z        (z' - z) + (w' - w)       x, y, w       z := -w
//
// (-a) is the exact sign flip neg(a); "-z" in the parallel front row is neg
// too, as the table writes it. Parenthesised differences are computed first.
// Snapped values use the new point's coordinates (y := -z is neg of the new
// z). Table 3.3 prints its fifth row as z = 1, which contradicts Table 3.1's
// volume (-1 <= z <= 0); the plane used here is z = -1.
//
// For the parallel and perspective volumes w is not part of the geometry
// (the thesis's units ignore it): the clipped endpoint keeps its own w.
//
// Which endpoint is the base P: the one nearer the plane, |h| <= (ties go to
// the endpoint being clipped). The rounding error of r grows with the
// distance from the base to the intersection, so a far-away endpoint (a
// vertex behind the camera, a huge coordinate) does not smear its rounding
// over the result. Either way, r is written to the endpoint being clipped.
#pragma once

#include "gfx/clipper/outcode.h"

namespace gfx::clipper {

// t = (F - C)/(E - C) from its numerator t2 and denominator t3, clamped to
// [0, 1], and whether float18 flushed a positive t to zero (see above).
template <class T>
struct EdgeRatio {
  T t2, t3, t4;
  bool flushed;
};

template <class T>
EdgeRatio<T> edge_ratio(T t2, T t3, FloatFlags& f) {
  using N = NumberFormat<T>;
  const T zero = N::zero();
  EdgeRatio<T> k{t2, t3, N::div(t2, t3, f), false};
  if (N::is_nan(k.t4) || N::lt(k.t4, zero, f)) {
    k.t4 = zero;
  } else if (N::gt(k.t4, N::one(), f)) {
    k.t4 = N::one();
  } else if (!N::gt(k.t4, zero, f)) {  // t4 is +-0: exact, or flushed?
    const bool t2_neg = N::lt(t2, zero, f), t2_pos = N::gt(t2, zero, f);
    const bool t3_neg = N::lt(t3, zero, f), t3_pos = N::gt(t3, zero, f);
    k.flushed = N::is_finite(t3) && ((t2_pos && t3_pos) || (t2_neg && t3_neg));
    k.t4 = zero;
  }
  return k;
}

// t5 = (D - A) * t (or ((D - A)/(E - C)) (F - C) when t was flushed);
// r = A + t5.
template <class T>
T edge_lerp(T a, T d, const EdgeRatio<T>& k, FloatFlags& f) {
  using N = NumberFormat<T>;
  const T t1 = N::sub(d, a, f);
  T t5;
  if (!k.flushed) {
    t5 = N::mul(t1, k.t4, f);
  } else {
    t5 = N::mul(N::div(t1, k.t3, f), k.t2, f);
    if (!N::is_finite(t5)) t5 = N::zero();
  }
  return N::add(a, t5, f);
}

// The calculator with its five inputs, as in the thesis's bottom-edge
// example (A = x0, B = F = y_min, C = y0, D = x1, E = y1).
template <class T>
T edge_intersection(T a, T c, T d, T e, T f_value, FloatFlags& f) {
  using N = NumberFormat<T>;
  const T t2 = N::sub(f_value, c, f);
  const T t3 = N::sub(e, c, f);
  return edge_lerp(a, d, edge_ratio(t2, t3, f), f);
}

// h(P): the numerator "F - C" of `plane` with P as the base (table above).
template <class T>
T plane_numerator(Plane plane, const Vec4<T>& p, const ClipVolume<T>& v, FloatFlags& f) {
  using N = NumberFormat<T>;
  const T one = N::one();
  const T minus_one = N::neg(one);
  switch (v.kind) {
    case Volume::parallel:
      switch (plane) {
        case Plane::above: return N::sub(one, p.y, f);
        case Plane::below: return N::sub(minus_one, p.y, f);
        case Plane::right: return N::sub(one, p.x, f);
        case Plane::left: return N::sub(minus_one, p.x, f);
        case Plane::behind: return N::sub(minus_one, p.z, f);
        case Plane::front: return N::neg(p.z);
      }
      break;
    case Volume::perspective:
      switch (plane) {
        case Plane::above: return N::sub(N::neg(p.z), p.y, f);
        case Plane::below: return N::sub(p.z, p.y, f);
        case Plane::right: return N::sub(N::neg(p.z), p.x, f);
        case Plane::left: return N::sub(p.z, p.x, f);
        case Plane::behind: return N::sub(minus_one, p.z, f);
        case Plane::front: return N::sub(v.z_min, p.z, f);
      }
      break;
    case Volume::homogeneous:
      switch (plane) {
        case Plane::above: return N::sub(p.w, p.y, f);
        case Plane::below: return N::sub(N::neg(p.w), p.y, f);
        case Plane::right: return N::sub(p.w, p.x, f);
        case Plane::left: return N::sub(N::neg(p.w), p.x, f);
        case Plane::behind: return N::sub(p.w, p.z, f);
        case Plane::front: return N::sub(N::neg(p.w), p.z, f);
      }
      break;
  }
  return N::zero();
}

// h(P) - h(Q): the denominator "E - C" of `plane` for base P, other point Q.
template <class T>
T plane_denominator(Plane plane, const Vec4<T>& p, const Vec4<T>& q, const ClipVolume<T>& v, FloatFlags& f) {
  using N = NumberFormat<T>;
  const bool y_plane = plane == Plane::above || plane == Plane::below;
  const bool x_plane = plane == Plane::right || plane == Plane::left;
  // The coordinate the plane bounds, and its difference Q - P.
  const T d_own = y_plane ? N::sub(q.y, p.y, f) : x_plane ? N::sub(q.x, p.x, f) : N::sub(q.z, p.z, f);
  switch (v.kind) {
    case Volume::parallel: return d_own;
    case Volume::perspective: {
      if (!y_plane && !x_plane) return d_own;  // z = -1, z = z_min
      const T dz = N::sub(q.z, p.z, f);
      return (plane == Plane::above || plane == Plane::right) ? N::add(d_own, dz, f) : N::sub(d_own, dz, f);
    }
    case Volume::homogeneous: {
      const T dw = N::sub(q.w, p.w, f);
      const bool plus_w = plane == Plane::above || plane == Plane::right || plane == Plane::behind;
      return plus_w ? N::sub(d_own, dw, f) : N::add(d_own, dw, f);
    }
  }
  return d_own;
}

namespace detail {

template <class T>
T magnitude(T a, FloatFlags& f) {
  using N = NumberFormat<T>;
  return N::lt(a, N::zero(), f) ? N::neg(a) : a;
}

}  // namespace detail

// The point where the segment from `clipped` to `other` meets `plane`,
// written to `out` (the new `clipped`): interpolated and snapped coordinates
// as in the table above. Returns false (and leaves `out` unspecified) when an
// intermediate value is not finite, i.e. the coordinates' differences
// overflow the number format.
template <class T>
bool intersect_plane(Plane plane, const Vec4<T>& clipped, const Vec4<T>& other, const ClipVolume<T>& v, Vec4<T>& out,
                     FloatFlags& f) {
  using N = NumberFormat<T>;
  const T h_clipped = plane_numerator(plane, clipped, v, f);
  const T h_other = plane_numerator(plane, other, v, f);
  const bool from_clipped = N::le(detail::magnitude(h_clipped, f), detail::magnitude(h_other, f), f);
  const Vec4<T>& p = from_clipped ? clipped : other;  // base: A, C
  const Vec4<T>& q = from_clipped ? other : clipped;  // D, E
  const T t2 = from_clipped ? h_clipped : h_other;
  const T t3 = plane_denominator(plane, p, q, v, f);
  if (!N::is_finite(t2) || !N::is_finite(t3)) return false;
  const EdgeRatio<T> t = edge_ratio(t2, t3, f);
  auto lerp = [&](T Vec4<T>::*c) { return edge_lerp(p.*c, q.*c, t, f); };

  Vec4<T> r = clipped;  // w passes through unless interpolated below
  const bool homogeneous = v.kind == Volume::homogeneous;
  if (homogeneous) r.w = lerp(&Vec4<T>::w);
  switch (plane) {
    case Plane::above:
    case Plane::below:
      r.x = lerp(&Vec4<T>::x);
      r.z = lerp(&Vec4<T>::z);
      break;
    case Plane::right:
    case Plane::left:
      r.y = lerp(&Vec4<T>::y);
      r.z = lerp(&Vec4<T>::z);
      break;
    case Plane::behind:
    case Plane::front:
      r.x = lerp(&Vec4<T>::x);
      r.y = lerp(&Vec4<T>::y);
      break;
  }
  if (!N::is_finite(r.x) || !N::is_finite(r.y) || !N::is_finite(r.z) || !N::is_finite(r.w)) return false;

  // Snap the bounded coordinate onto the plane.
  const T one = N::one();
  T value{};
  switch (v.kind) {
    case Volume::parallel:
      switch (plane) {
        case Plane::above:
        case Plane::right: value = one; break;
        case Plane::below:
        case Plane::left:
        case Plane::behind: value = N::neg(one); break;
        case Plane::front: value = N::zero(); break;
      }
      break;
    case Volume::perspective:
      switch (plane) {
        case Plane::above:
        case Plane::right: value = N::neg(r.z); break;
        case Plane::below:
        case Plane::left: value = r.z; break;
        case Plane::behind: value = N::neg(one); break;
        case Plane::front: value = v.z_min; break;
      }
      break;
    case Volume::homogeneous:
      switch (plane) {
        case Plane::above:
        case Plane::right:
        case Plane::behind: value = r.w; break;
        case Plane::below:
        case Plane::left:
        case Plane::front: value = N::neg(r.w); break;
      }
      break;
  }
  switch (plane) {
    case Plane::above:
    case Plane::below: r.y = value; break;
    case Plane::right:
    case Plane::left: r.x = value; break;
    case Plane::behind:
    case Plane::front: r.z = value; break;
  }
  out = r;
  return true;
}

}  // namespace gfx::clipper
