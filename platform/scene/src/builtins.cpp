// SPDX-License-Identifier: Apache-2.0
// The built-in models: cube, grid, UV sphere, as polygons through the same
// edge rules as OBJ files.
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "gfx/scene/mesh.h"

namespace gfx::scene {

Mesh make_cube() {
  std::vector<glm::vec3> p;
  for (int i = 0; i < 8; ++i)  // bit 2: x, bit 1: y, bit 0: z
    p.emplace_back((i & 4) ? 1.0f : -1.0f, (i & 2) ? 1.0f : -1.0f, (i & 1) ? 1.0f : -1.0f);
  const std::vector<std::uint32_t> quads = {0, 1, 3, 2,  4, 6, 7, 5,   // x = -1, x = +1
                                            0, 4, 5, 1,  2, 3, 7, 6,   // y = -1, y = +1
                                            0, 2, 6, 4,  1, 5, 7, 3};  // z = -1, z = +1
  return mesh_from_polygons(p, std::vector<std::uint32_t>(6, 4), quads, {}, "cube");
}

Mesh make_grid(int cells) {
  if (cells < 1) throw std::invalid_argument("make_grid: cells must be >= 1");
  const std::uint32_t n = static_cast<std::uint32_t>(cells), row = n + 1;
  std::vector<glm::vec3> p;
  p.reserve(row * row);
  for (std::uint32_t k = 0; k <= n; ++k)
    for (std::uint32_t i = 0; i <= n; ++i)
      p.emplace_back(static_cast<float>(-1.0 + 2.0 * i / n), 0.0f, static_cast<float>(-1.0 + 2.0 * k / n));
  std::vector<std::uint32_t> quads;
  quads.reserve(4 * n * n);
  for (std::uint32_t k = 0; k < n; ++k)
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t a = k * row + i;
      quads.insert(quads.end(), {a, a + 1, a + row + 1, a + row});
    }
  return mesh_from_polygons(p, std::vector<std::uint32_t>(n * n, 4), quads, {}, fmt::format("grid(cells={})", cells));
}

SphereShape sphere_shape(int triangles) {
  // 2 slices (stacks - 1) = N with slices >= 3, stacks >= 2: N must be even
  // and >= 6; then slices = N/2, stacks = 2 always works.
  long long n = std::max(triangles, 6);
  if (n % 2) ++n;
  const long long half = n / 2;  // slices * (stacks - 1)
  SphereShape best;
  double best_score = INFINITY;
  for (long long m = 1; m * m <= half; ++m) {  // m and half / m: the two factors
    if (half % m) continue;
    for (long long bands : {m, half / m}) {  // bands = stacks - 1
      const long long slices = half / bands;
      if (slices < 3) continue;
      const double score = std::fabs(std::log(static_cast<double>(slices) / (2.0 * static_cast<double>(bands + 1))));
      if (score < best_score) {
        best_score = score;
        best = SphereShape{static_cast<int>(slices), static_cast<int>(bands + 1)};
      }
    }
  }
  return best;
}

Mesh make_sphere(int triangles) {
  const SphereShape shape = sphere_shape(triangles);
  const std::uint32_t s = static_cast<std::uint32_t>(shape.slices), t = static_cast<std::uint32_t>(shape.stacks);
  const double pi = std::acos(-1.0);
  // Vertex 0 the north pole (0, 1, 0); rings 1 .. t-1 of s vertices from
  // north to south; the south pole last.
  std::vector<glm::vec3> p;
  p.reserve(s * (t - 1) + 2);
  // (The sines and cosines of a ring's theta and of the slices' phi are
  // computed once, not per vertex.)
  std::vector<double> cos_phi(s), sin_phi(s);
  for (std::uint32_t j = 0; j < s; ++j) {
    const double phi = 2.0 * pi * j / s;
    cos_phi[j] = std::cos(phi);
    sin_phi[j] = std::sin(phi);
  }
  p.emplace_back(0.0f, 1.0f, 0.0f);
  for (std::uint32_t i = 1; i < t; ++i) {
    const double theta = pi * i / t;
    const double sin_theta = std::sin(theta), cos_theta = std::cos(theta);
    for (std::uint32_t j = 0; j < s; ++j)
      p.emplace_back(static_cast<float>(sin_theta * cos_phi[j]), static_cast<float>(cos_theta),
                     static_cast<float>(-sin_theta * sin_phi[j]));
  }
  const std::uint32_t south = static_cast<std::uint32_t>(p.size());
  p.emplace_back(0.0f, -1.0f, 0.0f);
  auto ring = [&](std::uint32_t i, std::uint32_t j) { return 1 + (i - 1) * s + j % s; };

  std::vector<std::uint32_t> tris;
  tris.reserve(3 * static_cast<std::size_t>(shape.triangles()));
  for (std::uint32_t j = 0; j < s; ++j) tris.insert(tris.end(), {0, ring(1, j), ring(1, j + 1)});
  for (std::uint32_t i = 1; i + 1 < t; ++i)
    for (std::uint32_t j = 0; j < s; ++j) {
      const std::uint32_t a = ring(i, j), b = ring(i + 1, j), c = ring(i + 1, j + 1), d = ring(i, j + 1);
      tris.insert(tris.end(), {a, b, c, a, c, d});
    }
  for (std::uint32_t j = 0; j < s; ++j) tris.insert(tris.end(), {south, ring(t - 1, j + 1), ring(t - 1, j)});
  return mesh_from_polygons(p, std::vector<std::uint32_t>(tris.size() / 3, 3), tris, {},
                            fmt::format("sphere(triangles={}: {} slices x {} stacks)", shape.triangles(), s, t));
}

}  // namespace gfx::scene
