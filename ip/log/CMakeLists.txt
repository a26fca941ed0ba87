# SPDX-License-Identifier: Apache-2.0
# The one logger (spdlog): a logger a module with its own level, set from the
# command line (vp run --log LEVEL, --log MODULE=LEVEL), all writing to one
# stderr sink that tests can capture. Also takes SystemC's reports.
find_package(spdlog REQUIRED)
add_library(gfx_log src/log.cpp src/systemc_reports.cpp)
target_include_directories(gfx_log PUBLIC include)
target_link_libraries(gfx_log PUBLIC spdlog::spdlog fmt::fmt PRIVATE PkgConfig::SYSTEMC)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()
