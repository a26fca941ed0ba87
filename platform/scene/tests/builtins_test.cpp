// SPDX-License-Identifier: Apache-2.0
// The built-in cube, grid and UV sphere: counts, topology, geometry.
#include <cmath>

#include <gtest/gtest.h>

#include "gfx/scene/mesh.h"
#include "mesh_checks.h"

namespace gfx::scene {
namespace {

using testing::euler;
using testing::expect_well_formed;

TEST(Cube, TwelveEdgesOfSideTwo) {
  const Mesh m = make_cube();
  expect_well_formed(m);
  EXPECT_EQ(m.positions.size(), 8u);
  EXPECT_EQ(m.edges.size(), 12u);
  EXPECT_EQ(m.faces, 6u);
  EXPECT_EQ(euler(m), 2);
  for (const glm::vec3& p : m.positions)
    for (int a = 0; a < 3; ++a) EXPECT_EQ(std::fabs(p[a]), 1.0f);
  for (const auto& e : m.edges) {  // each edge runs along one axis, length 2
    const glm::vec3 d = m.positions[e[1]] - m.positions[e[0]];
    EXPECT_EQ(std::fabs(d.x) + std::fabs(d.y) + std::fabs(d.z), 2.0f);
  }
}

TEST(Grid, CountsForSeveralSizes) {
  for (int n : {1, 2, 3, 10}) {
    const Mesh m = make_grid(n);
    SCOPED_TRACE(n);
    expect_well_formed(m);
    EXPECT_EQ(m.positions.size(), static_cast<std::size_t>((n + 1) * (n + 1)));
    EXPECT_EQ(m.edges.size(), static_cast<std::size_t>(2 * n * (n + 1)));
    EXPECT_EQ(m.faces, static_cast<std::size_t>(n * n));
    EXPECT_EQ(euler(m), 1) << "a disc";
    for (const glm::vec3& p : m.positions) {
      EXPECT_EQ(p.y, 0.0f);
      EXPECT_LE(std::fabs(p.x), 1.0f);
      EXPECT_LE(std::fabs(p.z), 1.0f);
    }
  }
  EXPECT_THROW(make_grid(0), std::invalid_argument);
}

TEST(Sphere, SeventyThousandTrianglesExactly) {
  const Mesh m = make_sphere(70000);
  expect_well_formed(m);
  EXPECT_EQ(m.faces, 70000u);
  const SphereShape s = sphere_shape(70000);
  EXPECT_EQ(s.slices, 280);
  EXPECT_EQ(s.stacks, 126);
  EXPECT_EQ(m.positions.size(), 35002u);
  EXPECT_EQ(m.edges.size(), 105000u);
  EXPECT_EQ(euler(m), 2);
  EXPECT_EQ(m.merged_vertices, 0u);
  EXPECT_EQ(m.degenerate_edges, 0u);
  for (const glm::vec3& p : m.positions) EXPECT_NEAR(std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z), 1.0, 1e-6);
}

TEST(Sphere, EvenRequestsAreExactAndClosed) {
  for (int n : {6, 8, 12, 100, 1994 /* 2 x prime 997 */, 2000, 12346, 123456}) {
    SCOPED_TRACE(n);
    const Mesh m = make_sphere(n);
    expect_well_formed(m);
    EXPECT_EQ(m.faces, static_cast<std::size_t>(n));
    EXPECT_EQ(euler(m), 2);
    EXPECT_EQ(2 * m.edges.size(), 3 * m.faces);
  }
}

TEST(Sphere, OtherRequestsRoundUp) {
  EXPECT_EQ(make_sphere(7).faces, 8u);
  EXPECT_EQ(make_sphere(69999).faces, 70000u);
  EXPECT_EQ(make_sphere(1).faces, 6u);
  EXPECT_EQ(sphere_shape(1).slices, 3);
  EXPECT_EQ(sphere_shape(1).stacks, 2);
}

TEST(Sphere, ShapeIsTheFactorisationClosestToSlicesTwiceStacks) {
  for (int n : {6, 100, 1994, 2000, 70000, 123456}) {
    const SphereShape got = sphere_shape(n);
    ASSERT_EQ(got.triangles(), n);
    const double got_score = std::fabs(std::log(got.slices / (2.0 * got.stacks)));
    for (int stacks = 2; stacks <= n / 6 + 1; ++stacks) {  // every (slices, stacks) with the count
      if ((n / 2) % (stacks - 1)) continue;
      const int slices = (n / 2) / (stacks - 1);
      if (slices < 3) continue;
      EXPECT_LE(got_score, std::fabs(std::log(slices / (2.0 * stacks))) + 1e-12)
          << n << ": " << slices << " x " << stacks << " is closer than " << got.slices << " x " << got.stacks;
    }
  }
}

}  // namespace
}  // namespace gfx::scene
