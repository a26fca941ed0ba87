// SPDX-License-Identifier: Apache-2.0
// Meshes for the wireframe pipeline: vertex positions and the UNIQUE edges
// between them (an edge two faces share is drawn once). Loaded from OBJ files
// through tinyobjloader, or built in (cube, grid, UV sphere), and picked by
// a config's scene.model / scene.model_params.
//
// Edge rules, the same for every source:
//   - positions that are exactly equal (as float32; -0 equals +0) are merged
//     first, so seams in the model do not double edges;
//   - each side of each face (and each segment of an OBJ `l` polyline) gives
//     an edge {a, b} with a < b; the list is sorted and has no duplicates;
//   - a side whose two ends are the same merged vertex is dropped and
//     counted in degenerate_edges;
//   - positions keeps only the vertices some edge uses, in the order they
//     first appear in the source.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "gfx/config/config.h"
#include "gfx/config/input_error.h"

namespace gfx::scene {

using config::InputError;

struct Mesh {
  std::vector<glm::vec3> positions;                    // float32, as the host sends them
  std::vector<std::array<std::uint32_t, 2>> edges;     // unique, edges[i][0] < edges[i][1], sorted
  std::size_t faces = 0;                               // faces (polygons) of the source
  std::string source;                                  // OBJ path, or "cube", "grid(cells=10)", ...
  std::size_t merged_vertices = 0;                     // duplicate positions merged into an earlier one
  std::size_t degenerate_edges = 0;                    // face sides dropped: both ends one vertex
};

// A mesh from polygons given as vertex counts and indices into `positions`
// (faces), plus line segments (pairs of indices), by the rules above.
// Throws std::out_of_range for an index outside `positions`.
Mesh mesh_from_polygons(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& face_sizes,
                        const std::vector<std::uint32_t>& face_indices,
                        const std::vector<std::array<std::uint32_t, 2>>& segments, std::string source);

// A Wavefront OBJ file (`v`, `f`, `l`; texture coordinates, normals,
// groups and materials are ignored). Throws InputError naming the file and,
// where there is one, the line: a missing file, binary data, a malformed
// `v` / `f` / `l` line, a face that refers to a vertex that does not exist,
// a file cut off in the middle of a line, a mesh with no edges.
Mesh load_obj(const std::string& path);
// The same from OBJ text; `name` stands for the file in errors.
Mesh parse_obj(const std::string& text, const std::string& name);

// Built-ins.
// The cube of side 2 centred at the origin (corners at +-1): 8 vertices,
// 12 edges, 6 square faces (no diagonals).
Mesh make_cube();
// A flat grid in the xz plane (y = 0) spanning [-1, 1] x [-1, 1], `cells`
// squares a side: (cells + 1)^2 vertices, 2 cells (cells + 1) edges,
// cells^2 faces. cells >= 1 (std::invalid_argument otherwise).
Mesh make_grid(int cells);
// A UV sphere of radius 1 about the y axis: `slices` around, `stacks`
// bands from pole to pole; 2 slices (stacks - 1) triangles, slices (stacks
// - 1) + 2 vertices. For an even request >= 6 the count is exact, with the
// factorisation closest to slices = 2 stacks; otherwise it is the nearest
// count above the request. Mesh::faces holds the count made.
Mesh make_sphere(int triangles);

struct SphereShape {
  int slices = 0;
  int stacks = 0;
  long long triangles() const { return 2LL * slices * (stacks - 1); }
};
// The shape make_sphere(triangles) builds.
SphereShape sphere_shape(int triangles);

// True for the built-in model names: cube, grid, sphere.
bool is_builtin_model(const std::string& model);

// The mesh of a config's scene: a built-in with its scene.model_params, or
// the OBJ file scene.model names, relative to the config's folder. A missing
// OBJ file is reported at the scene.model key of the config.
Mesh load_scene_mesh(const config::Config& c);
// One mesh per object of the scene (config::Scene::objects()): the short
// form's scene.model, or each scene.objects[i].model (errors name that key).
// Objects with the same model share one load.
std::vector<Mesh> load_scene_meshes(const config::Config& c);

}  // namespace gfx::scene
