// Polygons -> unique edges: merge equal positions, collect face sides, drop
// degenerate ones, sort, deduplicate, keep only the vertices edges use.
#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <unordered_map>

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

  // 1. Merge exactly equal positions: merged[i] is the first equal vertex.
  std::vector<std::uint32_t> merged(positions.size());
  {
    std::unordered_map<PositionKey, std::uint32_t, PositionHash> first;
    first.reserve(positions.size());
    for (std::uint32_t i = 0; i < positions.size(); ++i) {
      const glm::vec3& p = positions[i];
      auto [it, fresh] = first.emplace(PositionKey{bits_of(p.x), bits_of(p.y), bits_of(p.z)}, i);
      merged[i] = it->second;
      if (!fresh) ++m.merged_vertices;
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

  // 4. Sorted, unique.
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  m.edges = std::move(edges);
  return m;
}

}  // namespace gfx::scene
