# SPDX-License-Identifier: Apache-2.0
# Clipper: outcodes, edge intersection calculator and Cohen-Sutherland line
# clipping in 3D (parallel, perspective, homogeneous volumes) and 2D.
# Header-only templates over the number type.
add_library(gfx_clipper INTERFACE)
target_include_directories(gfx_clipper INTERFACE include)
target_link_libraries(gfx_clipper INTERFACE gfx_numeric)

add_subdirectory(tests)

# The clipper's SystemC stage.
gfx_add_stage_module(gfx_clipper_module gfx_clipper)

# Google Benchmark of the core per number format (built when Google Benchmark is found).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
