# SPDX-License-Identifier: Apache-2.0
# Float to integer: screen coordinates (any number format) to the
# rasterizer's 9-bit x / 8-bit y pixel ports, floor and saturate, counted.
add_library(gfx_float_to_int INTERFACE)
target_include_directories(gfx_float_to_int INTERFACE include)
target_link_libraries(gfx_float_to_int INTERFACE gfx_numeric)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()

# The float-to-integer SystemC stage.
gfx_add_stage_module(gfx_float_to_int_module gfx_float_to_int)
