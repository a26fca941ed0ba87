// SPDX-License-Identifier: Apache-2.0
// Helpers for the clipper tests: the three number formats as typed-test
// types, exact bit comparison, a portable seeded generator, and a
// long-double reference for "does the segment meet the volume".
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "gfx/numeric/number_format.h"
#include "gfx/numeric/vec4.h"

namespace gfx::clipper::test {

using numeric::Float18;
using numeric::FloatFlags;
using numeric::NumberFormat;
using numeric::Vec4;

using Formats = ::testing::Types<Float18, float, double>;

struct FormatNames {
  template <class T>
  static std::string GetName(int) {
    return std::string(NumberFormat<T>::name);
  }
};

template <class T>
T v(double d) {
  FloatFlags f;
  return NumberFormat<T>::from_double(d, f);
}
template <class T>
double d(T x) {
  return NumberFormat<T>::to_double(x);
}
template <class T>
Vec4<T> vec(double x, double y, double z, double w = 1.0) {
  return {v<T>(x), v<T>(y), v<T>(z), v<T>(w)};
}

inline std::uint64_t bits_of(Float18 x) { return x.bits(); }
inline std::uint64_t bits_of(float x) {
  std::uint32_t u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}
inline std::uint64_t bits_of(double x) {
  std::uint64_t u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}
template <class T>
bool same_bits(const Vec4<T>& a, const Vec4<T>& b) {
  return bits_of(a.x) == bits_of(b.x) && bits_of(a.y) == bits_of(b.y) && bits_of(a.z) == bits_of(b.z) &&
         bits_of(a.w) == bits_of(b.w);
}

// Unit roundoff and the smallest normal of each format: the scale of the
// rounding error of one operation (relative, and absolute near zero, where
// float18 flushes to zero).
template <class T>
struct Precision;
template <>
struct Precision<Float18> {
  static constexpr double eps = 1.0 / 8192.0;  // 2^-13
  static constexpr double tiny = Float18::kMinNormal;
  static constexpr double max = Float18::kMaxFinite;
};
template <>
struct Precision<float> {
  static constexpr double eps = 1.0 / 16777216.0;  // 2^-24
  static constexpr double tiny = std::numeric_limits<float>::min();
  static constexpr double max = std::numeric_limits<float>::max();
};
template <>
struct Precision<double> {
  static constexpr double eps = 1.0 / 9007199254740992.0;  // 2^-53
  static constexpr double tiny = std::numeric_limits<double>::min();
  static constexpr double max = std::numeric_limits<double>::max();
};

// Seeded and portable (std::uniform_real_distribution is not specified bit
// for bit across standard libraries).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : g_(seed) {}
  double uniform() { return static_cast<double>(g_() >> 11) * (1.0 / 9007199254740992.0); }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int index(int n) { return static_cast<int>(g_() % static_cast<std::uint64_t>(n)); }
  bool coin() { return (g_() & 1u) != 0; }
  double sign() { return coin() ? 1.0 : -1.0; }

 private:
  std::mt19937_64 g_;
};

// How deep the segment a..b reaches into the convex region {g_k >= 0}, where
// g_k(t) = a_k + t (b_k - a_k) are the constraints' values along it:
// max over t in [0, 1] of min_k g_k(t). >= 0 iff the segment meets the
// region. The maximum of a minimum of lines lies at t = 0, t = 1 or where
// two lines cross.
inline long double depth(const std::vector<long double>& a, const std::vector<long double>& b) {
  const std::size_t n = a.size();
  auto at = [&](long double t) {
    long double m = std::numeric_limits<long double>::infinity();
    for (std::size_t k = 0; k < n; ++k) m = std::min(m, a[k] + t * (b[k] - a[k]));
    return m;
  };
  long double best = std::max(at(0), at(1));
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const long double den = (b[i] - a[i]) - (b[j] - a[j]);
      if (den == 0) continue;
      const long double t = (a[j] - a[i]) / den;
      if (t > 0 && t < 1) best = std::max(best, at(t));
    }
  }
  return best;
}

// Distance from x to the line through a and b (n coordinates), or to a when
// a == b. Measured from whichever end is nearer x, so that a far-away end
// (1e30) does not swamp the long-double arithmetic.
inline long double line_distance(const long double* x, const long double* a, const long double* b, int n) {
  long double da = 0, db = 0;
  for (int i = 0; i < n; ++i) {
    da = std::max(da, std::fabs(x[i] - a[i]));
    db = std::max(db, std::fabs(x[i] - b[i]));
  }
  if (db < da) std::swap(a, b);
  long double dd = 0, xd = 0;
  for (int i = 0; i < n; ++i) {
    dd += (b[i] - a[i]) * (b[i] - a[i]);
    xd += (x[i] - a[i]) * (b[i] - a[i]);
  }
  const long double s = dd > 0 ? xd / dd : 0;
  long double r = 0;
  for (int i = 0; i < n; ++i) {
    const long double e = (x[i] - a[i]) - s * (b[i] - a[i]);
    r += e * e;
  }
  return std::sqrt(r);
}

// Distance from x to the box spanned by a and b (0 when inside).
inline long double box_distance(const long double* x, const long double* a, const long double* b, int n) {
  long double r = 0;
  for (int i = 0; i < n; ++i) {
    const long double lo = std::min(a[i], b[i]), hi = std::max(a[i], b[i]);
    const long double e = x[i] < lo ? lo - x[i] : x[i] > hi ? x[i] - hi : 0;
    r = std::max(r, e);
  }
  return r;
}

inline int popcount(unsigned v) {
  int n = 0;
  for (; v != 0; v &= v - 1) ++n;
  return n;
}

}  // namespace gfx::clipper::test
