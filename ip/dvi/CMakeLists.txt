# SPDX-License-Identifier: Apache-2.0
# DVI display controller: plain C++ scan timing (640 x 480 at 60 Hz showing
# the QVGA frame buffer doubled), line buffer and frame capture, and the
# SystemC controller that scans the ZBT out through its DVI read port.
add_library(gfx_dvi_core src/dvi_timing.cpp src/scan_out.cpp)
target_include_directories(gfx_dvi_core PUBLIC include)
target_link_libraries(gfx_dvi_core PUBLIC gfx_zbt_core)

add_library(gfx_dvi src/dvi_controller.cpp)
target_link_libraries(gfx_dvi PUBLIC gfx_dvi_core gfx_zbt)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()
