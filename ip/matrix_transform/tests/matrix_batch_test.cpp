// SPDX-License-Identifier: Apache-2.0
// The batch matrix unit against the scalar path, bit for bit (NaN payloads
// included) and flag for flag per stage: every SIMD target this CPU runs,
// both SIMD paths, float18, float32 and double, chains of one to four units
// with and without the divide by w, on the platform's own matrices and on
// random ones with entries 0, -0, 1, -1, and vertices that overflow,
// underflow, are subnormal, zero, infinite or NaN, or divide by a zero w.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

#include "gfx/matrix_transform/matrix_batch.h"
#include "gfx/matrix_transform/testing/default_chain.h"

namespace {

namespace mt = gfx::matrix_transform;
using gfx::numeric::Float18;
using gfx::numeric::FloatFlags;
using gfx::numeric::NumberFormat;
using gfx::numeric::Vec4;

template <class T>
std::uint64_t bits_of(T v) {
  if constexpr (std::is_same_v<T, Float18>) {
    return v.bits();
  } else {
    std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t> b;
    std::memcpy(&b, &v, sizeof b);
    return b;
  }
}

// Values of one kind, as T.
template <class T>
struct Values {
  std::mt19937_64 rng;
  explicit Values(std::uint64_t seed) : rng(seed) {}

  T of(double v) {
    FloatFlags f;
    return NumberFormat<T>::from_double(v, f);
  }
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  bool chance(double p) { return uniform(0, 1) < p; }

  // Magnitudes near the format's limits: products and sums overflow or
  // underflow, quotients too.
  T extreme() {
    const int pick = static_cast<int>(rng() % 10);
    const double s = chance(0.5) ? -1.0 : 1.0;
    if constexpr (std::is_same_v<T, Float18>) {
      switch (pick) {
        case 0: return Float18::from_bits(Float18::kInfinity | (chance(0.5) ? Float18::kSignBit : 0));
        case 1: return Float18::from_bits(Float18::kCanonicalNaN | static_cast<std::uint32_t>(rng() % 0x7FF));
        case 2: return Float18::from_bits(static_cast<std::uint32_t>(rng() % 0xFFF) + 1);  // subnormal encoding
        case 3: return of(s * 65528.0);
        case 4: return of(s * 1.0 / 16384.0);
        default: return of(s * std::ldexp(uniform(1, 2), static_cast<int>(rng() % 30) - 14));
      }
    } else {
      using L = std::numeric_limits<T>;
      switch (pick) {
        case 0: return static_cast<T>(s) * L::infinity();
        case 1: return L::quiet_NaN();
        case 2: return static_cast<T>(s) * L::denorm_min() * static_cast<T>(1 + rng() % 1000);
        case 3: return static_cast<T>(s) * L::max() / static_cast<T>(1 + rng() % 4);
        case 4: return static_cast<T>(s) * L::min() * static_cast<T>(uniform(0.5, 4));
        default: {
          const int e = static_cast<int>(rng() % static_cast<unsigned>(L::max_exponent - L::min_exponent)) +
                        L::min_exponent;
          return static_cast<T>(s * std::ldexp(uniform(1, 2), e / 2));  // squares and quotients leave the range
        }
      }
    }
  }
  T entry(double p_extreme) {
    const double u = uniform(0, 1);
    if (u < 0.12) return of(0.0);
    if (u < 0.18) return of(-0.0);
    if (u < 0.30) return of(1.0);
    if (u < 0.36) return of(-1.0);
    if (chance(p_extreme)) return extreme();
    return of(uniform(-3, 3));
  }
  T coordinate(double p_extreme) {
    if (chance(0.05)) return of(chance(0.5) ? 0.0 : -0.0);
    if (chance(p_extreme)) return extreme();
    return of(uniform(-2, 2));
  }
};

template <class T>
struct Case {
  std::vector<mt::BatchUnit<T>> units;
  std::vector<Vec4<T>> vertices;
};

template <class T>
std::vector<T> column(const std::vector<Vec4<T>>& v, T Vec4<T>::*c) {
  std::vector<T> out;
  for (const auto& p : v) out.push_back(p.*c);
  return out;
}

// The vertices through `path`; flags per stage.
template <class T>
std::vector<Vec4<T>> run(const Case<T>& c, mt::BatchPath path, std::vector<FloatFlags>& flags, bool in_place,
                         std::vector<mt::FlaggedVertex>* flagged = nullptr) {
  flags.assign(c.units.size(), FloatFlags{});
  std::vector<mt::BatchStage<T>> stages;
  for (std::size_t k = 0; k < c.units.size(); ++k) stages.push_back({&c.units[k], &flags[k]});
  std::vector<T> x = column(c.vertices, &Vec4<T>::x), y = column(c.vertices, &Vec4<T>::y),
                 z = column(c.vertices, &Vec4<T>::z), w = column(c.vertices, &Vec4<T>::w);
  const std::size_t n = c.vertices.size();
  std::vector<T> ox(n), oy(n), oz(n), ow(n);
  const mt::VertexColumns<T> in{x.data(), y.data(), z.data(), w.data()};
  const mt::VertexColumns<T> out = in_place ? in : mt::VertexColumns<T>{ox.data(), oy.data(), oz.data(), ow.data()};
  mt::transform_batch(stages.data(), static_cast<int>(stages.size()), mt::ConstVertexColumns<T>(in), out, n, path,
                      flagged);
  std::vector<Vec4<T>> r(n);
  for (std::size_t i = 0; i < n; ++i) r[i] = {out.x[i], out.y[i], out.z[i], out.w[i]};
  return r;
}

template <class T>
void expect_same_as_scalar(const Case<T>& c, const char* what) {
  std::vector<FloatFlags> want_flags;
  std::vector<mt::FlaggedVertex> want_flagged;
  const auto want = run(c, mt::BatchPath::scalar, want_flags, false, &want_flagged);
  // The scalar path is transform() unit after unit, vertex by vertex.
  {
    std::vector<FloatFlags> f(c.units.size());
    for (std::size_t i = 0; i < c.vertices.size(); ++i) {
      Vec4<T> v = c.vertices[i];
      for (std::size_t k = 0; k < c.units.size(); ++k)
        v = mt::transform(c.units[k].matrix(), v, c.units[k].normalize(), f[k]);
      ASSERT_EQ(bits_of(v.x), bits_of(want[i].x));
      ASSERT_EQ(bits_of(v.w), bits_of(want[i].w));
    }
    for (std::size_t k = 0; k < c.units.size(); ++k) ASSERT_EQ(f[k], want_flags[k]);
  }
  for (const auto& target : mt::simd_targets()) {
    mt::pin_simd_target(target.id);
    for (mt::BatchPath path : {mt::BatchPath::simd, mt::BatchPath::simd_skip})
      for (bool in_place : {false, true}) {
        SCOPED_TRACE(::testing::Message() << what << ", target " << target.name << ", path "
                                          << mt::batch_path_name(path) << (in_place ? ", in place" : ""));
        std::vector<FloatFlags> flags;
        std::vector<mt::FlaggedVertex> flagged;
        const auto got = run(c, path, flags, in_place, in_place ? nullptr : &flagged);
        for (std::size_t i = 0; i < want.size(); ++i) {
          ASSERT_EQ(bits_of(got[i].x), bits_of(want[i].x)) << "vertex " << i << " x";
          ASSERT_EQ(bits_of(got[i].y), bits_of(want[i].y)) << "vertex " << i << " y";
          ASSERT_EQ(bits_of(got[i].z), bits_of(want[i].z)) << "vertex " << i << " z";
          ASSERT_EQ(bits_of(got[i].w), bits_of(want[i].w)) << "vertex " << i << " w";
        }
        if (!in_place) {  // the vertices that raised flags, each with its own
          ASSERT_EQ(flagged.size(), want_flagged.size());
          for (std::size_t i = 0; i < flagged.size(); ++i) {
            ASSERT_EQ(flagged[i].index, want_flagged[i].index);
            for (std::size_t k = 0; k < flags.size(); ++k) ASSERT_EQ(flagged[i].stage[k], want_flagged[i].stage[k]);
          }
        }
        for (std::size_t k = 0; k < flags.size(); ++k) {
          EXPECT_EQ(flags[k].overflow, want_flags[k].overflow) << "stage " << k;
          EXPECT_EQ(flags[k].underflow, want_flags[k].underflow) << "stage " << k;
          EXPECT_EQ(flags[k].invalid, want_flags[k].invalid) << "stage " << k;
          EXPECT_EQ(flags[k].div_by_zero, want_flags[k].div_by_zero) << "stage " << k;
        }
      }
  }
  mt::pin_simd_target(0);
}

template <class T>
mt::Mat4<T> converted(const glm::dmat4& m) {
  FloatFlags f;
  return mt::testing::in_format<T>(m, f);
}

template <class T>
class MatrixBatch : public ::testing::Test {};
using Formats = ::testing::Types<Float18, float, double>;
TYPED_TEST_SUITE(MatrixBatch, Formats);

TEST(MatrixBatchTargets, AtLeastOneSimdTarget) {
  const auto t = mt::simd_targets();
  ASSERT_FALSE(t.empty());
  EXPECT_EQ(mt::simd_target_name(), t.front().name);  // the best one by default
}

// The platform's four units on vertices of the unit cube and beyond, so some
// lines reach behind the eye (w near 0) and past the viewport.
TYPED_TEST(MatrixBatch, PlatformChainMatchesScalar) {
  using T = TypeParam;
  const mt::testing::Chain m = mt::testing::default_chain(mt::testing::turned_model());
  Case<T> c;
  c.units.emplace_back(converted<T>(m.world), false);
  c.units.emplace_back(converted<T>(m.view), false);
  c.units.emplace_back(converted<T>(m.projection), true);
  c.units.emplace_back(converted<T>(m.screen), false);
  Values<T> v(7);
  for (int i = 0; i < 1003; ++i) c.vertices.push_back({v.of(v.uniform(-6, 6)), v.of(v.uniform(-6, 6)),
                                                       v.of(v.uniform(-6, 6)), v.of(1.0)});
  c.vertices.push_back({v.of(0.0), v.of(0.0), v.of(4.0), v.of(1.0)});  // the eye: w = 0
  c.vertices.push_back({v.of(1.0), v.of(0.0), v.of(4.0), v.of(1.0)});
  expect_same_as_scalar(c, "platform chain");
  for (int k = 0; k < 4; ++k) {  // each unit alone
    Case<T> one;
    one.units = {c.units[k]};
    one.vertices = c.vertices;
    expect_same_as_scalar(one, "one platform unit");
  }
}

// Random units and vertices; mostly clean lanes with some that raise flags.
TYPED_TEST(MatrixBatch, RandomChainsMatchScalar) {
  using T = TypeParam;
  for (int trial = 0; trial < 60; ++trial) {
    Values<T> v(1000 + trial);
    const double p_entry = trial % 3 == 0 ? 0.0 : 0.03;
    const double p_coord = trial % 4 == 0 ? 0.0 : 0.02;
    Case<T> c;
    const int units = 1 + trial % 4;
    for (int k = 0; k < units; ++k) {
      mt::Mat4<T> m;
      for (auto& row : m)
        for (T& e : row) e = v.entry(p_entry);
      c.units.emplace_back(m, v.chance(0.35));
    }
    const std::size_t n = static_cast<std::size_t>(1 + (trial * 37) % 300);
    for (std::size_t i = 0; i < n; ++i)
      c.vertices.push_back({v.coordinate(p_coord), v.coordinate(p_coord), v.coordinate(p_coord),
                            v.chance(0.7) ? v.of(1.0) : v.coordinate(p_coord)});
    expect_same_as_scalar(c, "random chain");
  }
}

// Every vertex special: the guard must send each lane that raises a flag
// to the scalar path, and only the flags of real lanes count (the padding of
// a short last vector does not).
TYPED_TEST(MatrixBatch, SpecialValuesMatchScalar) {
  using T = TypeParam;
  Values<T> v(99);
  for (int trial = 0; trial < 20; ++trial) {
    Case<T> c;
    mt::Mat4<T> m;
    for (auto& row : m)
      for (T& e : row) e = trial % 2 ? v.entry(0.3) : v.extreme();
    c.units.emplace_back(m, trial % 3 != 0);
    c.units.emplace_back(mt::BatchUnit<T>());
    for (int i = 0; i < 5 + trial; ++i) c.vertices.push_back({v.extreme(), v.coordinate(0.5), v.extreme(), v.extreme()});
    expect_same_as_scalar(c, "special values");
  }
}

// Results that underflow all the way to zero, which a guard on the results
// alone cannot tell from an exact zero: a quotient of a tiny x by a huge w,
// and a product of a tiny coordinate by a small entry, among clean lanes.
TYPED_TEST(MatrixBatch, UnderflowToZeroIsFlagged) {
  using T = TypeParam;
  using L = std::numeric_limits<double>;
  Values<T> v(3);
  const double tiny = std::is_same_v<T, Float18> ? 1.0 / 16384 : std::is_same_v<T, float> ? 1e-30 : 1e-300;
  const double huge = std::is_same_v<T, Float18> ? 60000.0 : std::is_same_v<T, float> ? 1e20 : 1e300;
  const double small_entry = std::is_same_v<T, Float18> ? 1.0 / 8192 : std::is_same_v<T, float> ? 1e-20 : 1e-200;
  static_assert(L::is_iec559);
  mt::Mat4<T> m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[r][c] = v.of(r == c ? 1.0 : 0.0);
  m[1][1] = v.of(small_entry);
  Case<T> c;
  c.units.emplace_back(m, true);
  for (int i = 0; i < 40; ++i) c.vertices.push_back({v.of(1.0), v.of(1.0), v.of(2.0), v.of(1.0)});
  c.vertices[5] = {v.of(tiny), v.of(0.0), v.of(tiny), v.of(huge)};    // x/w and z/w underflow
  c.vertices[17] = {v.of(1.0), v.of(tiny), v.of(0.0), v.of(1.0)};     // m[1][1] * y underflows
  c.vertices[30] = {v.of(0.0), v.of(0.0), v.of(-0.0), v.of(huge)};    // exact zeros: no flag
  std::vector<FloatFlags> flags;
  std::vector<mt::FlaggedVertex> flagged;
  run(c, mt::BatchPath::scalar, flags, false, &flagged);
  EXPECT_GE(flags[0].underflow, 3u);
  ASSERT_EQ(flagged.size(), 2u);  // the two vertices that underflow, each with its own flags
  EXPECT_EQ(flagged[0].index, 5u);
  EXPECT_EQ(flagged[0].stage[0].underflow, 2u);
  EXPECT_EQ(flagged[1].index, 17u);
  EXPECT_EQ(flagged[0].stage[0].underflow + flagged[1].stage[0].underflow, flags[0].underflow);
  expect_same_as_scalar(c, "underflow to zero");
}

TYPED_TEST(MatrixBatch, ArrayOfVerticesMatchesColumns) {
  using T = TypeParam;
  Values<T> v(5);
  mt::Mat4<T> m;
  for (auto& row : m)
    for (T& e : row) e = v.entry(0.02);
  const mt::BatchUnit<T> unit(m, true);
  std::vector<Vec4<T>> a;
  for (int i = 0; i < 600; ++i) a.push_back({v.coordinate(0.02), v.coordinate(0.02), v.coordinate(0.02), v.of(1.0)});
  FloatFlags fs, fb;
  std::vector<Vec4<T>> want(a.size()), got = a;
  for (std::size_t i = 0; i < a.size(); ++i) want[i] = mt::transform(m, a[i], true, fs);
  const mt::BatchStage<T> stage{&unit, &fb};
  mt::transform_batch(&stage, 1, got.data(), got.data(), got.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(bits_of(got[i].x), bits_of(want[i].x));
    ASSERT_EQ(bits_of(got[i].y), bits_of(want[i].y));
    ASSERT_EQ(bits_of(got[i].z), bits_of(want[i].z));
    ASSERT_EQ(bits_of(got[i].w), bits_of(want[i].w));
  }
  EXPECT_EQ(fb, fs);
}

}  // namespace
