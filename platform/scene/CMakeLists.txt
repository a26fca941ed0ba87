# SPDX-License-Identifier: Apache-2.0
# Meshes for the pipeline: OBJ files through tinyobjloader and the built-in
# cube, grid and UV sphere, all as unique edges; and the scene's mesh from a
# config.
add_library(gfx_scene src/builtins.cpp src/mesh.cpp src/obj.cpp src/scene_mesh.cpp)
target_include_directories(gfx_scene PUBLIC include)
target_link_libraries(gfx_scene
  PUBLIC gfx_config glm::glm
  PRIVATE tinyobjloader::tinyobjloader fmt::fmt)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()
