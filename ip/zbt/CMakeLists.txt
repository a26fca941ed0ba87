# SPDX-License-Identifier: Apache-2.0
# ZBT SRAM and its controller: plain C++ storage (36-bit words, byte lanes,
# pages allocated on first touch) and port arbiter (one access per ZBT
# clock, a calendar of booked cycles), and the SystemC module around them.
add_library(gfx_zbt_core src/zbt_storage.cpp src/zbt_arbiter.cpp)
target_include_directories(gfx_zbt_core PUBLIC include)
# The word, lane and pixel conventions are the frame buffer's.
target_link_libraries(gfx_zbt_core PUBLIC gfx_frame_buffer)

add_library(gfx_zbt src/zbt.cpp)
target_link_libraries(gfx_zbt PUBLIC gfx_zbt_core PkgConfig::SYSTEMC)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()
