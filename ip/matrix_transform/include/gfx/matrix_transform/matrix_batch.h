// SPDX-License-Identifier: Apache-2.0
// Batch forms of the matrix transformation unit (matrix_unit.h): n vertices
// through one unit, or through a chain of up to four units one after the
// other (world then view; projection then screen), in structure-of-arrays
// columns x[i], y[i], z[i], w[i].
//
// Contract: every output vertex and every stage's FloatFlags are bit for bit
// what calling transform(unit.matrix(), v, unit.normalize(), *stage.flags)
// vertex by vertex, unit after unit, gives, in every number format and on
// every path below. The operation order of matrix_unit.h (rows 0..3, the
// pairwise adder tree, then the three dividers) is kept.
//
//   BatchUnit<T> u(matrix, normalize);         // once per matrix load
//   BatchStage<T> chain[] = {{&world, &world_flags}, {&view, &view_flags}};
//   transform_batch(chain, 2, in, out, n);     // out may be in (in place)
//
// Paths (BatchPath):
//   scalar     transform() vertex by vertex: the reference the others match.
//   simd       SIMD lanes are vertices (Highway, the best target this CPU
//              runs, chosen at run time; every build also has a fallback
//              target in plain C++ that runs anywhere): every product, sum
//              and quotient is computed and rounded as the scalar path does.
//   simd_skip  (the default) as simd, but operations that entries exactly
//              0, -0, 1 or -1 make exact skip rounding and guarding: 1*x = x,
//              -1*x = -x, 0*x = a signed zero, and a sum with such a zero
//              product is exact (the other operand, or a zero by IEEE's
//              sign rules). The view, projection and screen matrices are
//              mostly such entries.
//
// How the SIMD paths stay exact (src/matrix_batch_simd.cpp):
// - float18 lanes hold the double of the float18 value: a product or sum of
//   two float18 values is exact in double, a quotient is rounded once to 53
//   bits and then to 13, as the scalar float18 division does. Each result is
//   rounded to 13 significant bits on its bit pattern (round to nearest
//   even) with an unbounded exponent.
// - A guard per lane keeps the largest magnitude and the smallest non-zero
//   magnitude of every rounded result (and of the inputs). A lane whose guard
//   shows a value that could have raised a flag (float18: above 65528 or
//   below 2^-14; float32/double: infinite, NaN or subnormal; any non-finite
//   input; a zero quotient of a non-zero dividend; a product of an input
//   so small that it could underflow) is recomputed with the scalar path,
//   which gives its results and flags exactly. A lane that passes raised no
//   flag in the scalar path, and its results are the scalar results.
// - No fused multiply-add (the library is built with -ffp-contract=off).
//
// Cost per path, format and target: bench/matrix_batch_bench.cpp (ns a
// vertex through the four units; the figures are in docs/bench.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "gfx/matrix_transform/matrix_unit.h"
#include "gfx/numeric/float_flags.h"
#include "gfx/numeric/vec4.h"

namespace gfx::matrix_transform {

enum class BatchPath : std::uint8_t { scalar, simd, simd_skip };
const char* batch_path_name(BatchPath p);  // "scalar", "simd", "simd_skip"

// n values in each column.
template <class T>
struct VertexColumns {
  T* x;
  T* y;
  T* z;
  T* w;
};
template <class T>
struct ConstVertexColumns {
  const T* x;
  const T* y;
  const T* z;
  const T* w;
  ConstVertexColumns(const T* x_, const T* y_, const T* z_, const T* w_) : x(x_), y(y_), z(z_), w(w_) {}
  ConstVertexColumns(const VertexColumns<T>& c) : x(c.x), y(c.y), z(c.z), w(c.w) {}  // NOLINT: implicit
};

namespace detail {

// What the SIMD kernels need of one unit (built by BatchUnit).
enum class EntryKind : std::uint8_t { general, zero, one, minus_one };
struct UnitPlan {
  double m[4][4];            // the entries' values (float18 and double lanes)
  float mf[4][4];            // the same, float32 lanes
  EntryKind kind[4][4];      // 0, -0 -> zero; 1 -> one; -1 -> minus_one
  bool exact_sum[4][3];      // row r's adders 0_1, 2_3, 0_1_2_3: an operand is a zero product
  bool normalize;
  // IEEE formats: per input column, the smallest non-zero |x| whose product
  // with every non-zero entry of the column is at least the smallest normal.
  double min_input[4];
  float min_input_f[4];
};

}  // namespace detail

// One matrix unit prepared for batches (cheap to build; rebuild it when the
// matrix or the normalisation changes).
template <class T>
class BatchUnit {
 public:
  BatchUnit();  // the identity, no divide
  BatchUnit(const Mat4<T>& m, bool normalize);
  const Mat4<T>& matrix() const { return m_; }
  bool normalize() const { return plan_.normalize; }
  const detail::UnitPlan& plan() const { return plan_; }

 private:
  Mat4<T> m_;
  detail::UnitPlan plan_;
};

// A unit and the flags of its stage.
template <class T>
struct BatchStage {
  const BatchUnit<T>* unit;
  numeric::FloatFlags* flags;
};

// A vertex that raised a flag in some stage, with its flags per stage.
struct FlaggedVertex {
  std::size_t index;
  numeric::FloatFlags stage[4];
};

// n vertices from `in` through stages[0 .. count) in order into `out`
// (1 <= count <= 4; out may be in, column for column). T is
// numeric::Float18, float or double. With `flagged`, every vertex that
// raised a flag is also appended to it, in index order, with its own flags
// (for callers that count a vertex more than once).
template <class T>
void transform_batch(const BatchStage<T>* stages, int count, ConstVertexColumns<T> in, VertexColumns<T> out,
                     std::size_t n, BatchPath path = BatchPath::simd_skip, std::vector<FlaggedVertex>* flagged = nullptr);

// The same on an array of vertices (out may be in).
template <class T>
void transform_batch(const BatchStage<T>* stages, int count, const numeric::Vec4<T>* in, numeric::Vec4<T>* out,
                     std::size_t n, BatchPath path = BatchPath::simd_skip);

// The SIMD targets this build has and this CPU runs, best first (Highway's
// names: "AVX3" (AVX-512), "AVX2", "SSE4", and the fallback that runs
// anywhere, "SCALAR" or "EMU128"), and pinning one for tests and benchmarks
// (id 0: back to the best); the pin holds for the whole process.
struct SimdTarget {
  std::int64_t id;
  std::string name;
};
std::vector<SimdTarget> simd_targets();
void pin_simd_target(std::int64_t id);
std::string simd_target_name();  // the target the SIMD paths use now

}  // namespace gfx::matrix_transform
