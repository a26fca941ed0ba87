// SPDX-License-Identifier: Apache-2.0
// The batch forms of the matrix unit: plans, the scalar path, the exact
// recompute of a lane the SIMD guard flagged, and dispatch to the kernels of
// matrix_batch_simd.cpp.
#include "gfx/matrix_transform/matrix_batch.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include "matrix_batch_kernels.h"

namespace gfx::matrix_transform {

using numeric::Float18;
using numeric::FloatFlags;
using numeric::NumberFormat;
using numeric::Vec4;

static_assert(sizeof(Float18) == sizeof(std::uint32_t) && std::is_standard_layout_v<Float18> &&
                  std::is_trivially_copyable_v<Float18>,
              "float18 columns are read as arrays of their 18-bit patterns");

const char* batch_path_name(BatchPath p) {
  switch (p) {
    case BatchPath::scalar: return "scalar";
    case BatchPath::simd: return "simd";
    case BatchPath::simd_skip: return "simd_skip";
  }
  return "?";
}

namespace {

using detail::EntryKind;

template <class T>
EntryKind kind_of(T v) {
  using N = NumberFormat<T>;
  if constexpr (std::is_same_v<T, Float18>) {
    if (v.is_zero()) return EntryKind::zero;  // exponent 0: +-0 and subnormal encodings, read as +-0
    if (v == N::one()) return EntryKind::one;
    if (v == N::neg(N::one())) return EntryKind::minus_one;
  } else {
    if (v == T(0)) return EntryKind::zero;
    if (v == T(1)) return EntryKind::one;
    if (v == T(-1)) return EntryKind::minus_one;
  }
  return EntryKind::general;
}

// The smallest |x| (IEEE formats) whose product with every non-zero entry of
// the column has a magnitude of at least the smallest normal; never below
// the smallest normal itself (so subnormal inputs are recomputed). Rounded
// up, so the bound is safe: |m x| >= |m| min_input >= min_normal in exact
// arithmetic, and rounding is monotone with min_normal representable.
template <class F>
F column_min_input(const Mat4<F>& m, int c) {
  const F min_normal = std::numeric_limits<F>::min();
  double least = 0;  // smallest non-zero finite |entry| other than 1
  for (int r = 0; r < 4; ++r) {
    const double a = std::fabs(static_cast<double>(m[r][c]));
    if (a == 0 || a == 1 || !std::isfinite(a)) continue;  // 0: exact zero; 1: |x|; inf/NaN: the result guard
    if (least == 0 || a < least) least = a;
  }
  if (least == 0 || least >= 1) return min_normal;
  double t = static_cast<double>(min_normal) / least;
  t = std::nextafter(std::nextafter(t, INFINITY), INFINITY);  // above the exact quotient
  F f = static_cast<F>(t);
  if (static_cast<double>(f) < t) f = std::nextafter(f, std::numeric_limits<F>::infinity());
  return std::max(f, min_normal);
}

}  // namespace

template <class T>
BatchUnit<T>::BatchUnit() : BatchUnit([] {
    Mat4<T> m{};
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m[r][c] = r == c ? NumberFormat<T>::one() : NumberFormat<T>::zero();
    return m;
  }(), false) {}

template <class T>
BatchUnit<T>::BatchUnit(const Mat4<T>& m, bool normalize) : m_(m), plan_{} {
  using N = NumberFormat<T>;
  plan_.normalize = normalize;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      plan_.m[r][c] = N::to_double(m[r][c]);
      plan_.mf[r][c] = static_cast<float>(plan_.m[r][c]);
      plan_.kind[r][c] = kind_of(m[r][c]);
    }
    auto zero = [&](int c) { return plan_.kind[r][c] == EntryKind::zero; };
    plan_.exact_sum[r][0] = zero(0) || zero(1);
    plan_.exact_sum[r][1] = zero(2) || zero(3);
    plan_.exact_sum[r][2] = (zero(0) && zero(1)) || (zero(2) && zero(3));
  }
  for (int c = 0; c < 4; ++c) {
    if constexpr (std::is_same_v<T, float>) {
      plan_.min_input_f[c] = column_min_input(m, c);
      plan_.min_input[c] = plan_.min_input_f[c];
    } else if constexpr (std::is_same_v<T, double>) {
      plan_.min_input[c] = column_min_input(m, c);
      plan_.min_input_f[c] = 0;  // unused
    } else {
      plan_.min_input[c] = 0;  // float18 products never underflow in double; the guard checks 2^-14
      plan_.min_input_f[c] = 0;
    }
  }
}

namespace {

// Elements as the kernels see them.
template <class T>
using Element = std::conditional_t<std::is_same_v<T, Float18>, std::uint32_t, T>;

template <class T>
T from_element(Element<T> e) {
  if constexpr (std::is_same_v<T, Float18>) return Float18::from_bits(e);
  else return e;
}
template <class T>
Element<T> to_element(T v) {
  if constexpr (std::is_same_v<T, Float18>) return v.bits();
  else return v;
}

template <class T>
struct Chain {
  const BatchStage<T>* stages;
  int count;
  std::vector<FlaggedVertex>* flagged;
};

// transform() unit after unit on vertex `index`.
template <class T>
Vec4<T> scalar_chain(const Chain<T>& c, std::size_t index, Vec4<T> v) {
  if (!c.flagged) {
    for (int k = 0; k < c.count; ++k) {
      const BatchUnit<T>& u = *c.stages[k].unit;
      v = transform(u.matrix(), v, u.normalize(), *c.stages[k].flags);
    }
    return v;
  }
  FlaggedVertex fv{index, {}};
  bool any = false;
  for (int k = 0; k < c.count; ++k) {
    const BatchUnit<T>& u = *c.stages[k].unit;
    v = transform(u.matrix(), v, u.normalize(), fv.stage[k]);
    *c.stages[k].flags += fv.stage[k];
    any = any || fv.stage[k].any();
  }
  if (any) c.flagged->push_back(fv);
  return v;
}

template <class T>
void recompute_lane(const void* ctx, std::size_t index, const Element<T>* in, Element<T>* out) {
  const auto& c = *static_cast<const Chain<T>*>(ctx);
  const Vec4<T> r = scalar_chain(c, index, Vec4<T>{from_element<T>(in[0]), from_element<T>(in[1]),
                                                   from_element<T>(in[2]), from_element<T>(in[3])});
  out[0] = to_element(r.x);
  out[1] = to_element(r.y);
  out[2] = to_element(r.z);
  out[3] = to_element(r.w);
}

template <class T>
const Element<T>* elements(const T* p) {
  return reinterpret_cast<const Element<T>*>(p);
}
template <class T>
Element<T>* elements(T* p) {
  return reinterpret_cast<Element<T>*>(p);
}

}  // namespace

template <class T>
void transform_batch(const BatchStage<T>* stages, int count, ConstVertexColumns<T> in, VertexColumns<T> out,
                     std::size_t n, BatchPath path, std::vector<FlaggedVertex>* flagged) {
  if (count < 1 || count > 4) throw std::invalid_argument("transform_batch: 1 to 4 stages");
  const Chain<T> chain{stages, count, flagged};
  if (path == BatchPath::scalar) {
    for (std::size_t i = 0; i < n; ++i) {
      const Vec4<T> r = scalar_chain(chain, i, Vec4<T>{in.x[i], in.y[i], in.z[i], in.w[i]});
      out.x[i] = r.x;
      out.y[i] = r.y;
      out.z[i] = r.z;
      out.w[i] = r.w;
    }
    return;
  }
  detail::KernelArgs<Element<T>> a{};
  for (int k = 0; k < count; ++k) a.plans[k] = &stages[k].unit->plan();
  a.count = count;
  a.skip = path == BatchPath::simd_skip;
  a.in[0] = elements(in.x);
  a.in[1] = elements(in.y);
  a.in[2] = elements(in.z);
  a.in[3] = elements(in.w);
  a.out[0] = elements(out.x);
  a.out[1] = elements(out.y);
  a.out[2] = elements(out.z);
  a.out[3] = elements(out.w);
  a.n = n;
  a.recompute = {&recompute_lane<T>, &chain};
  if constexpr (std::is_same_v<T, Float18>) detail::simd_float18(a);
  else if constexpr (std::is_same_v<T, float>) detail::simd_float32(a);
  else detail::simd_float64(a);
}

template <class T>
void transform_batch(const BatchStage<T>* stages, int count, const Vec4<T>* in, Vec4<T>* out, std::size_t n,
                     BatchPath path) {
  constexpr std::size_t kChunk = 256;
  T cols[4][kChunk];
  for (std::size_t i = 0; i < n; i += kChunk) {
    const std::size_t m = std::min(kChunk, n - i);
    for (std::size_t j = 0; j < m; ++j) {
      cols[0][j] = in[i + j].x;
      cols[1][j] = in[i + j].y;
      cols[2][j] = in[i + j].z;
      cols[3][j] = in[i + j].w;
    }
    const VertexColumns<T> c{cols[0], cols[1], cols[2], cols[3]};
    transform_batch(stages, count, ConstVertexColumns<T>(c), c, m, path, nullptr);
    for (std::size_t j = 0; j < m; ++j) out[i + j] = Vec4<T>{cols[0][j], cols[1][j], cols[2][j], cols[3][j]};
  }
}

std::vector<SimdTarget> simd_targets() { return detail::compiled_supported_targets(); }
void pin_simd_target(std::int64_t id) { detail::pin_target(id); }
std::string simd_target_name() { return detail::current_target_name(); }

#define GFX_BATCH_INSTANCE(T)                                                                                   \
  template class BatchUnit<T>;                                                                                  \
  template void transform_batch<T>(const BatchStage<T>*, int, ConstVertexColumns<T>, VertexColumns<T>,         \
                                   std::size_t, BatchPath, std::vector<FlaggedVertex>*);                        \
  template void transform_batch<T>(const BatchStage<T>*, int, const Vec4<T>*, Vec4<T>*, std::size_t, BatchPath);
GFX_BATCH_INSTANCE(Float18)
GFX_BATCH_INSTANCE(float)
GFX_BATCH_INSTANCE(double)
#undef GFX_BATCH_INSTANCE

}  // namespace gfx::matrix_transform
