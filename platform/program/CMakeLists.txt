# SPDX-License-Identifier: Apache-2.0
add_library(gfx_program src/scene_program.cpp src/elaboration_plan.cpp)
target_include_directories(gfx_program PUBLIC include)
target_link_libraries(gfx_program PUBLIC glm::glm gfx_config gfx_scene gfx_matrix_transform gfx_frame_buffer)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()
