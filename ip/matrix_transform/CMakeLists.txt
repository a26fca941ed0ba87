# SPDX-License-Identifier: Apache-2.0
# Matrix transformation unit (world, view, projection, screen): the 4x4 by
# 4x1 multiplier with optional divide by w (header-only template core), and
# the host-side matrix builders on GLM.
# The batch forms (matrix_batch.h): SIMD kernels through Highway's headers,
# one copy per target, chosen at run time by the kernels' own dispatch (not
# libhwy.so, whose static initializer calibrates a timer at every start).
add_library(gfx_matrix_transform src/matrices.cpp src/matrix_batch.cpp src/matrix_batch_simd.cpp)
target_include_directories(gfx_matrix_transform PUBLIC include PRIVATE src)
target_include_directories(gfx_matrix_transform SYSTEM PRIVATE $<TARGET_PROPERTY:hwy::hwy,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(gfx_matrix_transform PUBLIC gfx_numeric glm::glm)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()

# The unit's SystemC stage (world, view, projection, screen).
gfx_add_stage_module(gfx_matrix_unit_module gfx_matrix_transform)

# Google Benchmark of the core per number format (built when Google Benchmark is found).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
