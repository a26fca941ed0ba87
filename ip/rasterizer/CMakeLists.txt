# Rasterizer: Bresenham line drawing for all eight octants, one pixel per
# step (the thesis's line rasterizer, section 3.3.1). Header only.
add_library(gfx_rasterizer INTERFACE)
target_include_directories(gfx_rasterizer INTERFACE include)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()
