// SPDX-License-Identifier: Apache-2.0
// The mesh a config's scene draws: a built-in or an OBJ file.
#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "gfx/scene/mesh.h"

namespace gfx::scene {

bool is_builtin_model(const std::string& model) { return model == "cube" || model == "grid" || model == "sphere"; }

namespace {

Mesh load_model(const config::Config& c, const std::string& model, const std::string& key) {
  const config::Scene& s = c.scene;
  if (model == "none") return Mesh{};  // no 3D geometry
  if (model == "cube") return make_cube();
  if (model == "grid") return make_grid(s.model_params.grid_cells);
  if (model == "sphere") return make_sphere(s.model_params.sphere_triangles);
  const std::string path = c.resolve_path(model);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw c.error_at(key, std::filesystem::exists(path, ec)
                                        ? (std::filesystem::is_directory(path, ec)
                                               ? fmt::format("{} is a folder, not an OBJ file", path)
                                               : fmt::format("{} is not a regular file", path))
                                        : fmt::format("no OBJ file {} (the path is relative to the config's folder; "
                                                      "built-ins: cube, grid, sphere)",
                                                      path));
  return load_obj(path);
}

}  // namespace

Mesh load_scene_mesh(const config::Config& c) {
  if (!c.scene.object_list.empty()) return load_model(c, c.scene.object_list.front().model, "scene.objects[0].model");
  // No 3D geometry: `none`, or no scene.model in a scene of 2D lines.
  if (!c.origins.count("scene.model") && !c.scene.lines_2d.empty()) return Mesh{};
  return load_model(c, c.scene.model, "scene.model");
}

std::vector<Mesh> load_scene_meshes(const config::Config& c) {
  std::vector<Mesh> meshes;
  if (c.scene.object_list.empty()) {
    meshes.push_back(load_scene_mesh(c));  // moved in, where {load_scene_mesh(c)} copies it
    return meshes;
  }
  std::map<std::string, std::size_t> loaded;  // model -> first index
  for (std::size_t i = 0; i < c.scene.object_list.size(); ++i) {
    const std::string& model = c.scene.object_list[i].model;
    auto it = loaded.find(model);
    if (it != loaded.end()) {
      meshes.push_back(meshes[it->second]);
      continue;
    }
    loaded.emplace(model, i);
    meshes.push_back(load_model(c, model, "scene.objects[" + std::to_string(i) + "].model"));
  }
  return meshes;
}

}  // namespace gfx::scene
