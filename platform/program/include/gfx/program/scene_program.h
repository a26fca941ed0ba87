// The scene program: exactly what the host hands the accelerator, frame by
// frame — four float32 matrices (world, view, projection, screen) written row
// by row, the colours, the clip volume, and the edges whose two endpoints are
// streamed as float32 vertices (line-list mode). The reference pipeline and
// the firmware on the virtual platform both consume this one description, so
// every fidelity level starts from the same bits.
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

struct FrameSetup {
  FloatRows world{}, view{}, projection{}, screen{};
  std::uint32_t color = 0;       // RGB 6:6:6
  std::uint32_t background = 0;  // RGB 6:6:6
  std::uint32_t color_2d = 0;    // RGB 6:6:6 of the 2D lines
};

// A 2D line in screen space (pixels, origin top left, y down), as the host
// streams it in the accelerator's 2D mode: two vertices {x, y, 0, 1}.
struct Line2d {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

struct SceneProgram {
  std::vector<glm::vec3> positions;                  // model space, float32
  std::vector<std::array<std::uint32_t, 2>> edges;   // indices into positions
  std::vector<FrameSetup> frames;
  ClipKind clip = ClipKind::perspective;
  float z_min = -0.1f;             // perspective volume's near plane (z = z_min)
  bool normalize_projection = true;  // divide by w after the projection matrix
  int width = 320;
  int height = 240;
  // Drawn after the 3D edges of every frame, in 2D mode (CONTROL.MODE_2D):
  // input -> 2D window clip -> float to integer -> rasterizer.
  std::vector<Line2d> lines_2d;

  std::uint64_t vertices_per_frame() const { return 2 * edges.size() + 2 * lines_2d.size(); }  // line list
  bool has_3d() const { return !edges.empty(); }
  bool has_2d() const { return !lines_2d.empty(); }
};

// Builds the program of a configured scene: per frame k, world = model
// matrix with rotate_deg + k * rotate_deg_per_frame; view = Foley's N_per of
// the camera; projection = Foley's M (perspective to parallel volume, with the
// divide by w); screen = the viewport matrix.
SceneProgram build_program(const config::Config& config, const scene::Mesh& mesh);

}  // namespace gfx::program
