// SPDX-License-Identifier: Apache-2.0
// The matrix transformation unit's arithmetic (thesis 3.1.1, 4.2, 5.1-5.2,
// Appendix A): a 4x4 matrix times a 4x1 vertex, then, in the units built with
// NORMALIZE = 1 (projection), the divide by w. One template over the number
// type T, using only NumberFormat<T> operations, so float18 results are
// reproducible bit for bit.
//
// Matrix layout: Mat4<T> is row-major, m[row][col], as the hardware receives
// it: one write per row, matrix_waddr selecting the row and matrix_wdata
// carrying its four elements m[r][0] & m[r][1] & m[r][2] & m[r][3] (bits
// 71..54, 53..36, 35..18, 17..0), lane for lane against the vertex word
// x & y & z & w of the input FIFO. Row r gives output component r (x, y, z, w).
//
// Operation order (fixed; the hardware's): the core has four multipliers and
// three adders (thesis Fig. 3.2: "three floating-point addition units"). Rows
// are read one by one, rows 0..3 in order; for each row the four lane
// products go to two adders in parallel and their sums to the third:
//
//   out[r] = (m[r][0]*x + m[r][1]*y) + (m[r][2]*z + m[r][3]*w)
//
// i.e. a pairwise tree, not a left-to-right chain. This is the adder tree of
// the public matrix_mult4x4.vhd (J. Warner, 2008) whose port list
// (vector_avail, vector_pop, matrix_waddr, matrix_ready, rslt_bp) the
// thesis's matrix_transformation instantiates. Each product and sum is one
// correctly rounded operation; float18 add and mul are commutative bit for
// bit, so only the grouping matters. 16 multiplications, 12 additions.
//
// Normalisation (VHDL generate NORMALIZE = 1): three dividers x/w, y/w, z/w
// fed from the multiplier's result, and w := 1.0 exactly ("00" & x"F000"),
// whatever w was (also for w = 0 or NaN; the dividers raise the flags).
#pragma once

#include <array>

#include "gfx/numeric/float_flags.h"
#include "gfx/numeric/number_format.h"
#include "gfx/numeric/vec4.h"

namespace gfx::matrix_transform {

using numeric::FloatFlags;
using numeric::NumberFormat;
using numeric::Vec4;

template <class T>
using Mat4 = std::array<std::array<T, 4>, 4>;  // m[row][col]

// One output component: (m[r][0]*x + m[r][1]*y) + (m[r][2]*z + m[r][3]*w).
template <class T>
T multiply_row(const std::array<T, 4>& row, const Vec4<T>& v, FloatFlags& f) {
  using N = NumberFormat<T>;
  const T px = N::mul(row[0], v.x, f);
  const T py = N::mul(row[1], v.y, f);
  const T pz = N::mul(row[2], v.z, f);
  const T pw = N::mul(row[3], v.w, f);
  const T sum_xy = N::add(px, py, f);  // adder 0_1
  const T sum_zw = N::add(pz, pw, f);  // adder 2_3
  return N::add(sum_xy, sum_zw, f);    // adder 0_1_2_3
}

// The matrix multiplier: rows 0..3 in order give x, y, z, w.
template <class T>
Vec4<T> multiply(const Mat4<T>& m, const Vec4<T>& v, FloatFlags& f) {
  Vec4<T> r;
  r.x = multiply_row(m[0], v, f);
  r.y = multiply_row(m[1], v, f);
  r.z = multiply_row(m[2], v, f);
  r.w = multiply_row(m[3], v, f);
  return r;
}

// The normalisation dividers: x/w, y/w, z/w, and w := 1.0 exactly.
template <class T>
Vec4<T> normalize(const Vec4<T>& v, FloatFlags& f) {
  using N = NumberFormat<T>;
  Vec4<T> r;
  r.x = N::div(v.x, v.w, f);
  r.y = N::div(v.y, v.w, f);
  r.z = N::div(v.z, v.w, f);
  r.w = N::one();
  return r;
}

// The whole unit: multiply, then divide by w when built with NORMALIZE = 1.
template <class T>
Vec4<T> transform(const Mat4<T>& m, const Vec4<T>& v, bool normalize, FloatFlags& f) {
  const Vec4<T> r = multiply(m, v, f);
  return normalize ? matrix_transform::normalize(r, f) : r;
}

// Host float32 matrix rows converted to T, as the 32-to-18-bit converters do.
template <class T>
Mat4<T> matrix_from_rows(const std::array<std::array<float, 4>, 4>& rows, FloatFlags& f) {
  Mat4<T> m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[r][c] = NumberFormat<T>::from_float(rows[r][c], f);
  return m;
}

// A host float32 vertex converted to T.
template <class T>
Vec4<T> vertex_from_float(float x, float y, float z, float w, FloatFlags& f) {
  using N = NumberFormat<T>;
  Vec4<T> v;
  v.x = N::from_float(x, f);
  v.y = N::from_float(y, f);
  v.z = N::from_float(z, f);
  v.w = N::from_float(w, f);
  return v;
}

}  // namespace gfx::matrix_transform
