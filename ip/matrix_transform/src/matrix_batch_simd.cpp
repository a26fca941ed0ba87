// SPDX-License-Identifier: Apache-2.0
// The SIMD kernels of the batch matrix unit (matrix_batch.h says what they
// guarantee), written once with Highway and compiled for every target it
// offers here (foreach_target: EMU128, SSE4, AVX2, AVX-512 on x86), chosen
// at run time. Lanes are vertices: x, y, z, w are four vectors, and a whole
// chain of units runs in registers before the results are stored.
//
// float18 lanes are doubles holding float18 values (exact products and sums,
// see float18.cpp). Rounding to 13 significant bits, to nearest even, on the
// bit pattern u of a double: u + (2^39 - 1) + bit 40 of u, then clear the low
// 40 bits; a carry out of the fraction runs into the exponent, as it should.
// The exponent stays unbounded (double's), so the range checks of float18
// (overflow above 65528, underflow below 2^-14) become a guard: after
// rounding only the high 32 bits of the double can be non-zero, and per lane
// the kernel keeps the maximum of their magnitude and the minimum of their
// magnitude minus one (0 wraps to the top, so zeros do not count) in u32
// lanes; at the end a lane is clean when max <= hi(65528) and the minimum
// non-zero >= hi(2^-14). A flagged lane is recomputed exactly by the scalar
// path (Recompute).
//
// float32 lanes: the same guard on the float's own bits (above the largest
// finite: infinity or NaN; non-zero below the smallest normal: subnormal),
// plus: an input of a unit smaller than its column's min_input (a product
// could underflow, even to zero, which the result guard cannot see) and a
// zero quotient of a non-zero dividend. double lanes: the same checks with
// double comparisons.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "matrix_batch_kernels.h"

// Targets with sizeless vectors (SVE, RVV) cannot hold the kernel's vector
// locals in arrays; SSSE3 is covered by EMU128 and saves a compile.
#ifndef HWY_DISABLED_TARGETS
#define HWY_DISABLED_TARGETS (HWY_SSSE3 | HWY_SVE | HWY_SVE2 | HWY_SVE_256 | HWY_SVE2_128 | HWY_RVV)
#endif

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "matrix_batch_simd.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace gfx::matrix_transform::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

constexpr std::size_t kMaxLanes = 16;  // 64-byte vectors of 32-bit lanes

// float18 values in double lanes.
struct Float18Lanes {
  using D = hn::ScalableTag<double>;
  using DU = hn::RebindToUnsigned<D>;
  using DH = hn::Rebind<std::uint32_t, D>;      // one u32 a lane: the 18-bit patterns
#if HWY_TARGET == HWY_SCALAR
  using DG = DU;  // one lane: the guard's high word in a u64
#else
  using DG = hn::Repartition<std::uint32_t, D>;  // two u32 a lane: the guard on the high one
#endif
  using E = std::uint32_t;
  using V = hn::Vec<D>;
  using G = hn::Vec<DG>;
  using M = hn::Mask<D>;
  static HWY_INLINE G MinInit(DG dg) { return hn::Set(dg, hn::TFromD<DG>(~hn::TFromD<DG>(0))); }
  static constexpr std::uint32_t kHiMax = ((1023u + 15u) << 20) | (0xFFFu << 8);  // hi word of 65528
  static constexpr std::uint32_t kHiMin = (1023u - 14u) << 20;                    // hi word of 2^-14

  static HWY_INLINE V Load(D d, const E* p) {
    const DU du;
    const DH dh;
    const auto b = hn::PromoteTo(du, hn::LoadU(dh, p));
    const auto sign = hn::ShiftLeft<46>(hn::And(b, hn::Set(du, 0x20000u)));  // bit 17 -> 63
    const auto normal = hn::ShiftLeft<40>(hn::Add(hn::And(b, hn::Set(du, 0x1FFFFu)), hn::Set(du, (1023u - 15u) << 12)));
    const auto exponent_zero = hn::Eq(hn::And(b, hn::Set(du, 0x1F000u)), hn::Zero(du));
    // Exponent 31 (infinity, NaN) decodes to 2^16 or more: the guard flags it.
    return hn::BitCast(d, hn::Or(sign, hn::IfThenZeroElse(exponent_zero, normal)));
  }
  static HWY_INLINE void Store(D d, V v, E* p) {
    const DU du;
    const DH dh;
    const auto u = hn::BitCast(du, v);
    const auto sign = hn::ShiftLeft<17>(hn::ShiftRight<63>(u));
    const auto mag = hn::And(u, hn::Set(du, 0x7FFFFFFFFFFFFFFFull));
    const auto field = hn::Sub(hn::ShiftRight<40>(mag), hn::Set(du, std::uint64_t{1023u - 15u} << 12));
    const auto bits = hn::Or(sign, hn::IfThenZeroElse(hn::Eq(mag, hn::Zero(du)), field));
    (void)d;
    hn::StoreU(hn::TruncateTo(dh, bits), dh, p);
  }
  static HWY_INLINE V Entry(D d, const UnitPlan& u, int r, int c) { return hn::Set(d, u.m[r][c]); }
  static HWY_INLINE void Guard(D, V r, G& mx, G& mn) {
    const DG dg;
#if HWY_TARGET == HWY_SCALAR
    const G h = hn::ShiftRight<32>(hn::And(hn::BitCast(dg, r), hn::Set(dg, 0x7FFFFFFFFFFFFFFFull)));
#else
    const G h = hn::And(hn::BitCast(dg, r), hn::Set(dg, 0x7FFFFFFFu));  // the low words are 0 or do not matter
#endif
    mx = hn::Max(mx, h);
    mn = hn::Min(mn, hn::Sub(h, hn::Set(dg, 1u)));
  }
  static HWY_INLINE V Round(D d, V r) {
    const DU du;
    auto u = hn::BitCast(du, r);
    const auto lsb = hn::And(hn::ShiftRight<40>(u), hn::Set(du, 1u));
    u = hn::Add(u, hn::Add(lsb, hn::Set(du, (std::uint64_t{1} << 39) - 1)));
    return hn::BitCast(d, hn::And(u, hn::Set(du, ~((std::uint64_t{1} << 40) - 1))));
  }
  static HWY_INLINE V Rounded(D d, V r, G& mx, G& mn, M&) {
    r = Round(d, r);
    Guard(d, r, mx, mn);
    return r;
  }
  static HWY_INLINE void GuardChainInput(D d, V v, G& mx, G& mn, M&) { Guard(d, v, mx, mn); }
  static HWY_INLINE void GuardUnitInput(D, const UnitPlan&, int, V, M&) {}
  // A quotient of two clean lanes' values is finite, or infinite (x / 0), or
  // the default NaN (0 / 0); rounding keeps each of them what it is, so the
  // guard on the rounded quotient sees them.
  static HWY_INLINE void GuardQuotient(D, V, V, G&, G&, M&) {}
  static HWY_INLINE M Bad(D d, G mx, G mn, M) {
    const DG dg;
    const DU du;
    const G b = hn::Or(hn::VecFromMask(dg, hn::Gt(mx, hn::Set(dg, kHiMax))),
                       hn::VecFromMask(dg, hn::Lt(mn, hn::Set(dg, kHiMin - 1))));
    return hn::RebindMask(d, hn::Ne(hn::BitCast(du, b), hn::Zero(du)));  // either word of the lane
  }
};

// float32 in float lanes.
struct Float32Lanes {
  using D = hn::ScalableTag<float>;
  using DG = hn::RebindToUnsigned<D>;
  using E = float;
  using V = hn::Vec<D>;
  using G = hn::Vec<DG>;
  using M = hn::Mask<D>;
  static HWY_INLINE G MinInit(DG dg) { return hn::Set(dg, 0xFFFFFFFFu); }
  static constexpr std::uint32_t kMaxBits = 0x7F7FFFFFu;  // largest finite
  static constexpr std::uint32_t kMinBits = 0x00800000u;  // smallest normal

  static HWY_INLINE V Load(D d, const E* p) { return hn::LoadU(d, p); }
  static HWY_INLINE void Store(D d, V v, E* p) { hn::StoreU(v, d, p); }
  static HWY_INLINE V Entry(D d, const UnitPlan& u, int r, int c) { return hn::Set(d, u.mf[r][c]); }
  static HWY_INLINE void Guard(D, V r, G& mx, G& mn) {
    const DG dg;
    const G h = hn::And(hn::BitCast(dg, r), hn::Set(dg, 0x7FFFFFFFu));
    mx = hn::Max(mx, h);
    mn = hn::Min(mn, hn::Sub(h, hn::Set(dg, 1u)));
  }
  static HWY_INLINE V Rounded(D d, V r, G& mx, G& mn, M&) {
    Guard(d, r, mx, mn);
    return r;
  }
  static HWY_INLINE void GuardChainInput(D d, V v, G& mx, G& mn, M&) { Guard(d, v, mx, mn); }
  static HWY_INLINE void GuardUnitInput(D d, const UnitPlan& u, int c, V v, M& bad) {
    const V a = hn::Abs(v);
    bad = hn::Or(bad, hn::And(hn::Lt(a, hn::Set(d, u.min_input_f[c])), hn::Ne(a, hn::Zero(d))));
  }
  static HWY_INLINE void GuardQuotient(D d, V a, V q, G&, G&, M& bad) {
    bad = hn::Or(bad, hn::And(hn::Eq(q, hn::Zero(d)), hn::Ne(a, hn::Zero(d))));
  }
  static HWY_INLINE M Bad(D d, G mx, G mn, M bad) {
    const DG dg;
    const auto b = hn::Or(hn::Gt(mx, hn::Set(dg, kMaxBits)), hn::Lt(mn, hn::Set(dg, kMinBits - 1)));
    return hn::Or(bad, hn::RebindMask(d, b));
  }
};

// double in double lanes (not a speed goal: comparisons in double).
struct Float64Lanes {
  using D = hn::ScalableTag<double>;
  using DG = D;
  using E = double;
  using V = hn::Vec<D>;
  using G = V;  // unused
  using M = hn::Mask<D>;
  static HWY_INLINE G MinInit(DG dg) { return hn::Zero(dg); }

  static HWY_INLINE V Load(D d, const E* p) { return hn::LoadU(d, p); }
  static HWY_INLINE void Store(D d, V v, E* p) { hn::StoreU(v, d, p); }
  static HWY_INLINE V Entry(D d, const UnitPlan& u, int r, int c) { return hn::Set(d, u.m[r][c]); }
  static HWY_INLINE void Check(D d, V r, M& bad) {
    const V a = hn::Abs(r);
    const auto finite = hn::Le(a, hn::Set(d, 1.7976931348623157e308));  // false for NaN
    const auto subnormal = hn::And(hn::Lt(a, hn::Set(d, 2.2250738585072014e-308)), hn::Ne(a, hn::Zero(d)));
    bad = hn::Or(bad, hn::Or(hn::Not(finite), subnormal));
  }
  static HWY_INLINE V Rounded(D d, V r, G&, G&, M& bad) {
    Check(d, r, bad);
    return r;
  }
  static HWY_INLINE void GuardChainInput(D d, V v, G&, G&, M& bad) { Check(d, v, bad); }
  static HWY_INLINE void GuardUnitInput(D d, const UnitPlan& u, int c, V v, M& bad) {
    const V a = hn::Abs(v);
    bad = hn::Or(bad, hn::And(hn::Lt(a, hn::Set(d, u.min_input[c])), hn::Ne(a, hn::Zero(d))));
  }
  static HWY_INLINE void GuardQuotient(D d, V a, V q, G&, G&, M& bad) {
    bad = hn::Or(bad, hn::And(hn::Eq(q, hn::Zero(d)), hn::Ne(a, hn::Zero(d))));
  }
  static HWY_INLINE M Bad(D, G, G, M bad) { return bad; }
};

// One product m[r][c] * v: exact for entries 0, 1, -1 on the skip path.
template <class P, class D, class V = hn::Vec<D>>
HWY_INLINE V Product(D d, const UnitPlan& u, bool skip, int r, int c, V v, typename P::G& mx, typename P::G& mn,
                     typename P::M& bad) {
  const EntryKind k = skip ? u.kind[r][c] : EntryKind::general;
  if (k == EntryKind::one) return v;
  if (k == EntryKind::minus_one) return hn::Neg(v);
  const V p = hn::Mul(P::Entry(d, u, r, c), v);
  if (k == EntryKind::zero) return p;  // a signed zero: v is finite in a lane that stays clean
  return P::Rounded(d, p, mx, mn, bad);
}

template <class P, class D, class V = hn::Vec<D>>
HWY_INLINE V Sum(D d, bool exact, V a, V b, typename P::G& mx, typename P::G& mn, typename P::M& bad) {
  const V s = hn::Add(a, b);
  return exact ? s : P::Rounded(d, s, mx, mn, bad);
}

// out[r] = (m[r][0]*x + m[r][1]*y) + (m[r][2]*z + m[r][3]*w)
template <class P, class D, class V = hn::Vec<D>>
HWY_INLINE V Row(D d, const UnitPlan& u, bool skip, int r, V x, V y, V z, V w, typename P::G& mx,
                 typename P::G& mn, typename P::M& bad) {
  const V px = Product<P>(d, u, skip, r, 0, x, mx, mn, bad);
  const V py = Product<P>(d, u, skip, r, 1, y, mx, mn, bad);
  const V pz = Product<P>(d, u, skip, r, 2, z, mx, mn, bad);
  const V pw = Product<P>(d, u, skip, r, 3, w, mx, mn, bad);
  const V sxy = Sum<P>(d, skip && u.exact_sum[r][0], px, py, mx, mn, bad);
  const V szw = Sum<P>(d, skip && u.exact_sum[r][1], pz, pw, mx, mn, bad);
  return Sum<P>(d, skip && u.exact_sum[r][2], sxy, szw, mx, mn, bad);
}

template <class P, class D, class V = hn::Vec<D>>
HWY_INLINE V Quotient(D d, V a, V w, typename P::G& mx, typename P::G& mn, typename P::M& bad) {
  const V q = hn::Div(a, w);
  P::GuardQuotient(d, a, q, mx, mn, bad);
  return P::Rounded(d, q, mx, mn, bad);
}

template <class P, class D, class V = hn::Vec<D>>
HWY_INLINE void Unit(D d, const UnitPlan& u, bool skip, V& x, V& y, V& z, V& w, typename P::G& mx,
                     typename P::G& mn, typename P::M& bad) {
  P::GuardUnitInput(d, u, 0, x, bad);
  P::GuardUnitInput(d, u, 1, y, bad);
  P::GuardUnitInput(d, u, 2, z, bad);
  P::GuardUnitInput(d, u, 3, w, bad);
  const V rx = Row<P>(d, u, skip, 0, x, y, z, w, mx, mn, bad);
  const V ry = Row<P>(d, u, skip, 1, x, y, z, w, mx, mn, bad);
  const V rz = Row<P>(d, u, skip, 2, x, y, z, w, mx, mn, bad);
  const V rw = Row<P>(d, u, skip, 3, x, y, z, w, mx, mn, bad);
  if (u.normalize) {
    x = Quotient<P>(d, rx, rw, mx, mn, bad);
    y = Quotient<P>(d, ry, rw, mx, mn, bad);
    z = Quotient<P>(d, rz, rw, mx, mn, bad);
    w = hn::Set(d, 1.0);  // w := 1.0 exactly
  } else {
    x = rx;
    y = ry;
    z = rz;
    w = rw;
  }
}

// One vector of vertices, first .. first + valid (the lanes beyond are padding).
template <class P>
HWY_INLINE void Block(const KernelArgs<typename P::E>& a, std::size_t first, const typename P::E* const in[4],
                      typename P::E* const out[4], std::size_t valid) {
  using E = typename P::E;
  const typename P::D d;
  const typename P::DG dg;
  using V = hn::Vec<typename P::D>;
  V x = P::Load(d, in[0]), y = P::Load(d, in[1]), z = P::Load(d, in[2]), w = P::Load(d, in[3]);
  typename P::G mx = hn::Zero(dg), mn = P::MinInit(dg);
  typename P::M bad = hn::FirstN(d, 0);
  P::GuardChainInput(d, x, mx, mn, bad);
  P::GuardChainInput(d, y, mx, mn, bad);
  P::GuardChainInput(d, z, mx, mn, bad);
  P::GuardChainInput(d, w, mx, mn, bad);
  for (int k = 0; k < a.count; ++k) Unit<P>(d, *a.plans[k], a.skip, x, y, z, w, mx, mn, bad);
  const auto lane_bad = P::Bad(d, mx, mn, bad);
  if (HWY_LIKELY(hn::AllFalse(d, lane_bad))) {
    P::Store(d, x, out[0]);
    P::Store(d, y, out[1]);
    P::Store(d, z, out[2]);
    P::Store(d, w, out[3]);
    return;
  }
  // Some lane may have raised a flag: the scalar path for those lanes. The
  // inputs are read before this block's outputs are written (in place).
  const std::size_t lanes = hn::Lanes(d);
  E res[4][kMaxLanes];
  P::Store(d, x, res[0]);
  P::Store(d, y, res[1]);
  P::Store(d, z, res[2]);
  P::Store(d, w, res[3]);
  std::uint8_t bits[(kMaxLanes + 7) / 8] = {};
  hn::StoreMaskBits(d, lane_bad, bits);
  for (std::size_t j = 0; j < valid; ++j) {
    if (!((bits[j / 8] >> (j % 8)) & 1u)) continue;
    const E vin[4] = {in[0][j], in[1][j], in[2][j], in[3][j]};
    E vout[4];
    a.recompute.fn(a.recompute.ctx, first + j, vin, vout);
    for (int c = 0; c < 4; ++c) res[c][j] = vout[c];
  }
  for (int c = 0; c < 4; ++c) std::memcpy(out[c], res[c], lanes * sizeof(E));
}

template <class P>
HWY_NOINLINE void Run(const KernelArgs<typename P::E>& a) {
  using E = typename P::E;
  const typename P::D d;
  const std::size_t lanes = hn::Lanes(d);
  std::size_t i = 0;
  for (; i + lanes <= a.n; i += lanes) {
    const E* in[4] = {a.in[0] + i, a.in[1] + i, a.in[2] + i, a.in[3] + i};
    E* out[4] = {a.out[0] + i, a.out[1] + i, a.out[2] + i, a.out[3] + i};
    Block<P>(a, i, in, out, lanes);
  }
  if (i == a.n) return;
  const std::size_t rest = a.n - i;  // padded with zeros (clean in every unit)
  E tin[4][kMaxLanes] = {}, tout[4][kMaxLanes];
  for (int c = 0; c < 4; ++c) std::memcpy(tin[c], a.in[c] + i, rest * sizeof(E));
  const E* in[4] = {tin[0], tin[1], tin[2], tin[3]};
  E* out[4] = {tout[0], tout[1], tout[2], tout[3]};
  Block<P>(a, i, in, out, rest);
  for (int c = 0; c < 4; ++c) std::memcpy(a.out[c] + i, tout[c], rest * sizeof(E));
}

void RunFloat18(const KernelArgs<std::uint32_t>& a) { Run<Float18Lanes>(a); }
void RunFloat32(const KernelArgs<float>& a) { Run<Float32Lanes>(a); }
void RunFloat64(const KernelArgs<double>& a) { Run<Float64Lanes>(a); }

}  // namespace HWY_NAMESPACE
}  // namespace gfx::matrix_transform::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
// Dispatch without libhwy: its shared library runs a timer calibration
// (rdtscp) in a static initializer at every process start, which also stops
// valgrind. The targets compiled above, best first, each with the CPU
// features Highway compiles it for; the fallback (HWY_SCALAR or HWY_EMU128)
// runs anywhere.
namespace gfx::matrix_transform::detail {

namespace {

struct Entry {
  std::int64_t id;
  const char* name;
  bool (*supported)();
  void (*f18)(const KernelArgs<std::uint32_t>&);
  void (*f32)(const KernelArgs<float>&);
  void (*f64)(const KernelArgs<double>&);
};

#define GFX_ENTRY(TARGET, NS, NAME, SUPPORTED) \
  Entry{TARGET, NAME, SUPPORTED, &NS::RunFloat18, &NS::RunFloat32, &NS::RunFloat64}

bool always() { return true; }
#if HWY_ARCH_X86
// What the kernels' instructions need (the compilers' CPU checks include the
// operating system's support for the wider registers). Highway's AVX2 target
// also enables F16C and LZCNT, which the kernels do not use and every CPU
// with AVX2, FMA and BMI2 has.
bool has_sse4() {
  return __builtin_cpu_supports("ssse3") && __builtin_cpu_supports("sse4.2") && __builtin_cpu_supports("pclmul") &&
         __builtin_cpu_supports("aes");
}
bool has_avx2() {
  return has_sse4() && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("bmi") &&
         __builtin_cpu_supports("bmi2") && __builtin_cpu_supports("fma");
}
bool has_avx3() {
  return has_avx2() && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
         __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw");
}
#endif

const std::vector<Entry>& entries() {
  static const std::vector<Entry> e = [] {
    std::vector<Entry> v;
#if HWY_ARCH_X86 && (HWY_TARGETS & HWY_AVX3)
    v.push_back(GFX_ENTRY(HWY_AVX3, N_AVX3, "AVX3", has_avx3));
#endif
#if HWY_ARCH_X86 && (HWY_TARGETS & HWY_AVX2)
    v.push_back(GFX_ENTRY(HWY_AVX2, N_AVX2, "AVX2", has_avx2));
#endif
#if HWY_ARCH_X86 && (HWY_TARGETS & HWY_SSE4)
    v.push_back(GFX_ENTRY(HWY_SSE4, N_SSE4, "SSE4", has_sse4));
#endif
#if HWY_TARGETS & HWY_EMU128
    v.push_back(GFX_ENTRY(HWY_EMU128, N_EMU128, "EMU128", always));
#elif HWY_TARGETS & HWY_SCALAR
    v.push_back(GFX_ENTRY(HWY_SCALAR, N_SCALAR, "SCALAR", always));
#else
    v.push_back(Entry{HWY_STATIC_TARGET, "static", always, &HWY_STATIC_DISPATCH(RunFloat18),
                      &HWY_STATIC_DISPATCH(RunFloat32), &HWY_STATIC_DISPATCH(RunFloat64)});
#endif
    std::vector<Entry> supported;
    for (const Entry& x : v)
      if (x.supported()) supported.push_back(x);
    return supported;
  }();
  return e;
}
#undef GFX_ENTRY

std::atomic<const Entry*> pinned{nullptr};

const Entry& current() {
  const Entry* p = pinned.load(std::memory_order_relaxed);
  return p ? *p : entries().front();
}

}  // namespace

void simd_float18(const KernelArgs<std::uint32_t>& a) { current().f18(a); }
void simd_float32(const KernelArgs<float>& a) { current().f32(a); }
void simd_float64(const KernelArgs<double>& a) { current().f64(a); }

std::vector<SimdTarget> compiled_supported_targets() {
  std::vector<SimdTarget> t;
  for (const Entry& e : entries()) t.push_back({e.id, e.name});
  return t;
}

std::string current_target_name() { return current().name; }

void pin_target(std::int64_t id) {
  const Entry* p = nullptr;
  for (const Entry& e : entries())
    if (e.id == id) p = &e;
  pinned.store(p, std::memory_order_relaxed);
}

}  // namespace gfx::matrix_transform::detail
#endif  // HWY_ONCE
