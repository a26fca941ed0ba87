# SPDX-License-Identifier: Apache-2.0
# Throughput sweeps: sweep files (a base config, a grid, zips,
# metrics), their points, running one point as a child `vp run` with a time
# limit, metrics from stats.json, results.csv and gnuplot plots. Plain C++
# and POSIX; no SystemC. The `vp sweep` command is platform/vp/sweep_command.cpp.
add_library(gfx_sweep
  src/sweep_file.cpp
  src/points.cpp
  src/metrics.cpp
  src/results.cpp
  src/process.cpp
  src/run_point.cpp
  src/plots.cpp)
target_include_directories(gfx_sweep PUBLIC include)
target_link_libraries(gfx_sweep
  PUBLIC gfx_config nlohmann_json::nlohmann_json
  PRIVATE gfx_output yaml-cpp fmt::fmt)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()

# `vp sweep` (platform/vp/sweep_command.cpp) needs this library; vp is
# defined before this folder (platform/CMakeLists.txt lists sweep after vp).
if(TARGET vp)
  target_link_libraries(vp PRIVATE gfx_sweep)
endif()
