# SPDX-License-Identifier: Apache-2.0
# Rasterizer: Bresenham line drawing for all eight octants, one pixel per
# step (the thesis's line rasterizer, section 3.3.1). Header only.
add_library(gfx_rasterizer INTERFACE)
target_include_directories(gfx_rasterizer INTERFACE include)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()

# The rasterizer's SystemC stage (writes the ZBT frame buffer).
gfx_add_stage_module(gfx_rasterizer_module gfx_rasterizer gfx_zbt)

# Google Benchmark of the core per number format (built when Google Benchmark is found).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
