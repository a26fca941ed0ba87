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
# The sanitizer build (clang) compiles the kernels' portable fallback as
# Highway's HWY_SCALAR, as GCC 12.2 does in the normal build (Highway marks
# its EMU128 broken there), instead of clang's EMU128: under ASan and UBSan
# (-O1 -g1) this one file took clang 246 s of CPU with EMU128, nearly all of
# it EMU128's, and takes 10.6 s with HWY_SCALAR. Both builds so compile the
# same targets (AVX3, AVX2, SSE4, SCALAR), and matrix_batch_test still runs
# each that the CPU has against the scalar path.
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang" AND (GFX_SANITIZE OR GFX_FUZZ))
  set_source_files_properties(src/matrix_batch_simd.cpp PROPERTIES COMPILE_DEFINITIONS HWY_BROKEN_EMU128=1)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()

# The unit's SystemC stage (world, view, projection, screen).
gfx_add_stage_module(gfx_matrix_unit_module gfx_matrix_transform)

# Google Benchmark of the core per number format (built when Google Benchmark is found).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
