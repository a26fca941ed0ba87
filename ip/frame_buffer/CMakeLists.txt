# SPDX-License-Identifier: Apache-2.0
# Frame buffer: 320 x 240 RGB 6:6:6 pixels packed two per 36-bit ZBT word,
# with the ZBT's four 9-bit byte-write lanes.
add_library(gfx_frame_buffer src/frame_buffer.cpp)
target_include_directories(gfx_frame_buffer PUBLIC include)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()
