// SPDX-License-Identifier: Apache-2.0
// The scene program: exactly what the host hands the accelerator, frame by
// frame — four float32 matrices (world, view, projection, screen) written row
// by row, the colours, the clip volume, and each object's edges whose
// endpoints are streamed as float32 vertices (line list: two vertices an
// edge; line strip: the object's strips, a STRIP_RESTART between them). A
// frame draws its objects in order; before each object after the first the
// host waits for the pipeline to drain (STATUS.IDLE) and loads that object's
// world matrix and colour. The reference pipeline and the firmware on the
// virtual platform both consume this one description, so every fidelity
// level starts from the same bits.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace gfx::config {
struct Config;
}
namespace gfx::scene {
struct Mesh;
}

namespace gfx::program {

using FloatRows = std::array<std::array<float, 4>, 4>;  // row-major, row r = matrix row r

enum class ClipKind { parallel, perspective, homogeneous };
enum class Primitive { line_list, line_strip };

// One object's geometry (model space, float32).
struct SceneObject {
  std::vector<glm::vec3> positions;
  std::vector<std::array<std::uint32_t, 2>> edges;  // indices into positions
  // Line strips through the edges (strips_from_edges): every edge is
  // drawn by exactly one pair of consecutive indices of one strip.
  std::vector<std::vector<std::uint32_t>> strips;

  std::uint64_t strip_vertices() const;
};

// What an object gets in a frame.
struct ObjectSetup {
  FloatRows world{};
  std::uint32_t color = 0;  // RGB 6:6:6
};

struct FrameSetup {
  FloatRows view{}, projection{}, screen{};
  std::uint32_t background = 0;      // RGB 6:6:6
  std::uint32_t color_2d = 0;        // RGB 6:6:6 of the 2D lines
  std::vector<ObjectSetup> objects;  // one per SceneProgram::objects
};

// A 2D line in screen space (pixels, origin top left, y down), as the host
// streams it in the accelerator's 2D mode: two vertices {x, y, 0, 1}.
struct Line2d {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

struct SceneProgram {
  std::vector<SceneObject> objects;
  std::vector<FrameSetup> frames;
  Primitive primitive = Primitive::line_list;
  ClipKind clip = ClipKind::perspective;
  float z_min = -0.1f;             // perspective volume's near plane (z = z_min)
  bool normalize_projection = true;  // divide by w after the projection matrix
  int width = 320;
  int height = 240;
  // Drawn after the 3D edges of every frame, in 2D mode (CONTROL.MODE_2D):
  // input -> 2D window clip -> float to integer -> rasterizer.
  std::vector<Line2d> lines_2d;

  std::uint64_t edges() const;               // all objects
  std::uint64_t vertices_per_frame() const;  // what the host streams a frame (3D and 2D)
  bool has_3d() const { return edges() > 0; }
  bool has_2d() const { return !lines_2d.empty(); }
};

// Line strips that cover every edge exactly once: a greedy path cover of the
// edge graph. Each edge {a, b} is walked from a to b, as the line list sends
// it, so every line enters the clipper and the rasterizer with the same
// endpoints in the same order and the frames are bit-identical (Bresenham
// and the clip intersections depend on the direction). A strip starts at
// the lowest vertex with more unused edges out than in (else any with one
// out) and follows the lowest unused edge out until none is left.
// Deterministic.
std::vector<std::vector<std::uint32_t>> strips_from_edges(std::size_t vertex_count,
                                                          const std::vector<std::array<std::uint32_t, 2>>& edges);

// Builds the program of a configured scene, one mesh per config object
// (Scene::objects()): per frame k and object o, world = model matrix with
// translate + k * translate_per_frame and rotate_deg + k *
// rotate_deg_per_frame; view = Foley's N_per of the camera (on its path at
// frame k, if it has one); projection = Foley's M (perspective to parallel
// volume, with the divide by w); screen = the viewport matrix.
SceneProgram build_program(const config::Config& config, const std::vector<scene::Mesh>& meshes);
// The same, taking the meshes' positions and edges rather than copying them.
SceneProgram build_program(const config::Config& config, std::vector<scene::Mesh>&& meshes);
// A one-object scene.
SceneProgram build_program(const config::Config& config, const scene::Mesh& mesh);
// Loads the scene's meshes (scene::load_scene_meshes) and builds it.
SceneProgram build_scene_program(const config::Config& config);

}  // namespace gfx::program
