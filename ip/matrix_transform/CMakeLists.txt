# Matrix transformation unit (world, view, projection, screen): the 4x4 by
# 4x1 multiplier with optional divide by w (header-only template core).
add_library(gfx_matrix_transform INTERFACE)
target_include_directories(gfx_matrix_transform INTERFACE include)
target_link_libraries(gfx_matrix_transform INTERFACE gfx_numeric)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()
