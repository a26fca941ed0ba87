// SPDX-License-Identifier: Apache-2.0
// The stage kernels' batch form (transform_vertices) against the per-item
// kernel (transform_vertex): the same vertices, colours and flags per stage,
// in every format, through world + view and projection + screen of random
// matrices (some entries 0 or 1), on every path, in place and not.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "gfx/pipeline/kernels.h"

namespace {

namespace mt = gfx::matrix_transform;
using gfx::numeric::Float18;
using gfx::numeric::FloatFlags;
using gfx::numeric::NumberFormat;
using gfx::pipeline::Vertex;

template <class T>
class TransformVertices : public ::testing::Test {};
using Formats = ::testing::Types<Float18, float, double>;
TYPED_TEST_SUITE(TransformVertices, Formats);

TYPED_TEST(TransformVertices, MatchesThePerItemKernel) {
  using T = TypeParam;
  using N = NumberFormat<T>;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-2, 2);
  FloatFlags ignored;
  auto entry = [&] {
    const int k = static_cast<int>(rng() % 4);
    return k == 0 ? N::zero() : k == 1 ? N::one() : N::from_double(u(rng), ignored);
  };
  mt::Mat4<T> m[2];
  for (auto& mat : m)
    for (auto& row : mat)
      for (T& e : row) e = entry();
  const mt::BatchUnit<T> a(m[0], false), b(m[1], true);
  std::vector<Vertex<T>> in;
  for (int i = 0; i < 517; ++i)  // more than one chunk, not a multiple of it
    in.push_back({{N::from_double(u(rng), ignored), N::from_double(u(rng), ignored), N::from_double(u(rng), ignored),
                   N::one()},
                  static_cast<std::uint32_t>(rng() & 0x3FFFF)});
  FloatFlags want[2];
  std::vector<Vertex<T>> expected;
  for (const auto& v : in)
    expected.push_back(gfx::pipeline::transform_vertex(m[1], true, gfx::pipeline::transform_vertex(m[0], false, v, want[0]),
                                                       want[1]));
  for (mt::BatchPath path : {mt::BatchPath::scalar, mt::BatchPath::simd, mt::BatchPath::simd_skip})
    for (bool in_place : {false, true}) {
      FloatFlags got[2];
      const mt::BatchStage<T> stages[] = {{&a, &got[0]}, {&b, &got[1]}};
      std::vector<Vertex<T>> out = in_place ? in : std::vector<Vertex<T>>(in.size());
      gfx::pipeline::transform_vertices(stages, 2, in_place ? out.data() : in.data(), out.data(), in.size(), path);
      for (std::size_t i = 0; i < in.size(); ++i) {
        ASSERT_TRUE(out[i].v == expected[i].v) << mt::batch_path_name(path) << " vertex " << i;
        ASSERT_EQ(out[i].color, expected[i].color);
      }
      EXPECT_EQ(got[0], want[0]);
      EXPECT_EQ(got[1], want[1]);
    }
}

}  // namespace
