// The mesh a config's scene draws: a built-in or an OBJ file.
#include <filesystem>

#include <fmt/format.h>

#include "gfx/scene/mesh.h"

namespace gfx::scene {

bool is_builtin_model(const std::string& model) { return model == "cube" || model == "grid" || model == "sphere"; }

Mesh load_scene_mesh(const config::Config& c) {
  const config::Scene& s = c.scene;
  // No 3D geometry: `none`, or no scene.model in a scene of 2D lines.
  if (s.model == "none" || (!c.origins.count("scene.model") && !s.lines_2d.empty())) return Mesh{};
  if (s.model == "cube") return make_cube();
  if (s.model == "grid") return make_grid(s.model_params.grid_cells);
  if (s.model == "sphere") return make_sphere(s.model_params.sphere_triangles);
  const std::string path = c.resolve_path(s.model);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw c.error_at("scene.model", std::filesystem::exists(path, ec)
                                        ? (std::filesystem::is_directory(path, ec)
                                               ? fmt::format("{} is a folder, not an OBJ file", path)
                                               : fmt::format("{} is not a regular file", path))
                                        : fmt::format("no OBJ file {} (the path is relative to the config's folder; "
                                                      "built-ins: cube, grid, sphere)",
                                                      path));
  return load_obj(path);
}

}  // namespace gfx::scene
