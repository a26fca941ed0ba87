// SPDX-License-Identifier: Apache-2.0
// Polygons -> unique edges: merge equal positions, collect face sides, drop
// degenerate ones, sort, deduplicate, keep only the vertices edges use.
//
// Linear time where it can be (a 70,000-triangle sphere is 210,000 face
// sides): equal positions meet in an open-addressing hash table of indices,
// and the edges are sorted by a counting sort on their first vertex, each
// first vertex's few second vertices then sorted and deduplicated in place.
// The result is the sorted unique list a comparison sort gives.
#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "gfx/scene/mesh.h"

namespace gfx::scene {

namespace {

// Bit patterns of a position, with -0 read as +0 so that equal floats
// (x == y) have equal keys.
struct PositionKey {
  std::uint32_t x, y, z;
  bool operator==(const PositionKey& o) const { return x == o.x && y == o.y && z == o.z; }
};

std::uint32_t bits_of(float f) {
  if (f == 0.0f) f = 0.0f;
  std::uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return b;
}

struct PositionHash {
  std::size_t operator()(const PositionKey& k) const {
    std::uint64_t h = k.x;
    h = h * 0x9E3779B97F4A7C15ull ^ k.y;
    h = h * 0x9E3779B97F4A7C15ull ^ k.z;
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

}  // namespace

Mesh mesh_from_polygons(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& face_sizes,
                        const std::vector<std::uint32_t>& face_indices,
                        const std::vector<std::array<std::uint32_t, 2>>& segments, std::string source) {
  Mesh m;
  m.source = std::move(source);
  m.faces = face_sizes.size();

  // 1. Merge exactly equal positions: merged[i] is the first equal vertex
  // (a table of indices, at most half full, probed linearly). Measured
  // against std::unordered_map<PositionKey, std::uint32_t, PositionHash>
  // reserved to the positions' count (callgrind, mesh_from_polygons alone):
  // sphere70k's 35,002 shared positions 30.9 M instructions here, 46.7 M with
  // the map; the same triangles with a position per corner (210,000, as an
  // OBJ without shared vertices gives them) 47.4 M and 66.8 M. The 15.8 M
  // saved on the sphere are about 14 % of the whole vp run at reference
  // (111 M), whose goal is at most twice the simulated frame, so the table
  // stays.
  std::vector<std::uint32_t> merged(positions.size());
  {
    std::size_t size = 16;
    while (size < 2 * positions.size()) size *= 2;
    std::vector<std::uint32_t> table(size, UINT32_MAX);
    std::vector<PositionKey> keys(positions.size());
    const PositionHash hash;
    for (std::uint32_t i = 0; i < positions.size(); ++i) {
      const glm::vec3& p = positions[i];
      keys[i] = PositionKey{bits_of(p.x), bits_of(p.y), bits_of(p.z)};
      std::size_t h = hash(keys[i]) & (size - 1);
      while (table[h] != UINT32_MAX && !(keys[table[h]] == keys[i])) h = (h + 1) & (size - 1);
      if (table[h] == UINT32_MAX) {
        table[h] = i;
        merged[i] = i;
      } else {
        merged[i] = table[h];
        ++m.merged_vertices;
      }
    }
  }

  // 2. Every face side and segment as an edge of merged vertices.
  std::vector<std::array<std::uint32_t, 2>> edges;
  edges.reserve(face_indices.size() + segments.size());
  auto add = [&](std::uint32_t a, std::uint32_t b) {
    if (a >= positions.size() || b >= positions.size())
      throw std::out_of_range("mesh_from_polygons: vertex index out of range");
    a = merged[a];
    b = merged[b];
    if (a == b) {
      ++m.degenerate_edges;
      return;
    }
    edges.push_back({std::min(a, b), std::max(a, b)});
  };
  std::size_t at = 0;
  for (std::uint32_t n : face_sizes) {
    if (at + n > face_indices.size()) throw std::out_of_range("mesh_from_polygons: face sizes exceed the indices");
    for (std::uint32_t k = 0; k < n; ++k) add(face_indices[at + k], face_indices[at + (k + 1) % n]);
    at += n;
  }
  for (const auto& s : segments) add(s[0], s[1]);

  // 3. Keep the vertices edges use, renumbered in their original order
  // (a monotone renumbering, so a < b still holds).
  std::vector<std::uint32_t> renumber(positions.size(), UINT32_MAX);
  for (const auto& e : edges) renumber[e[0]] = renumber[e[1]] = 0;
  for (std::uint32_t i = 0; i < positions.size(); ++i)
    if (renumber[i] == 0) {
      renumber[i] = static_cast<std::uint32_t>(m.positions.size());
      m.positions.push_back(positions[i]);
    }
  for (auto& e : edges) e = {renumber[e[0]], renumber[e[1]]};

  // 4. Sorted, unique: counting sort on the first vertex, then each first
  // vertex's second vertices sorted and deduplicated.
  const std::size_t nv = m.positions.size();
  std::vector<std::uint32_t> start(nv + 1, 0);
  for (const auto& e : edges) ++start[e[0] + 1];
  for (std::size_t a = 0; a < nv; ++a) start[a + 1] += start[a];
  std::vector<std::uint32_t> second(edges.size());
  {
    std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
    for (const auto& e : edges) second[next[e[0]]++] = e[1];
  }
  m.edges.reserve(edges.size());
  for (std::size_t a = 0; a < nv; ++a) {
    const auto b = second.begin() + start[a], e = second.begin() + start[a + 1];
    std::sort(b, e);
    for (auto it = b; it != e; ++it)
      if (it == b || *it != *(it - 1)) m.edges.push_back({static_cast<std::uint32_t>(a), *it});
  }
  return m;
}

}  // namespace gfx::scene
