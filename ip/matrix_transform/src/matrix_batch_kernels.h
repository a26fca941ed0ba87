// SPDX-License-Identifier: Apache-2.0
// Between matrix_batch.cpp (plans, the scalar path, the exact recompute of a
// guarded lane) and matrix_batch_simd.cpp (the Highway kernels, one copy per
// SIMD target). Elements: float18 as its 18-bit pattern in a uint32_t,
// float32 as float, double as double.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "gfx/matrix_transform/matrix_batch.h"

namespace gfx::matrix_transform::detail {

// The scalar path for vertex `index`, whose lane the guard flagged: in[0..3]
// -> out[0..3] through every unit of the chain, adding each stage's flags.
template <class E>
struct Recompute {
  void (*fn)(const void* ctx, std::size_t index, const E* in, E* out);
  const void* ctx;
};

template <class E>
struct KernelArgs {
  const UnitPlan* plans[4];
  int count;
  bool skip;  // BatchPath::simd_skip
  const E* in[4];
  E* out[4];
  std::size_t n;
  Recompute<E> recompute;
};

void simd_float18(const KernelArgs<std::uint32_t>& a);
void simd_float32(const KernelArgs<float>& a);
void simd_float64(const KernelArgs<double>& a);

std::vector<SimdTarget> compiled_supported_targets();
std::string current_target_name();
void pin_target(std::int64_t id);

}  // namespace gfx::matrix_transform::detail
