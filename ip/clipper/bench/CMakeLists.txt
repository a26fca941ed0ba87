# SPDX-License-Identifier: Apache-2.0
# Cost of Cohen-Sutherland 3D line clipping and of the batch outcodes per
# number format (benchmarks). Built only when Google Benchmark is found.
if(TARGET benchmark::benchmark)
  add_executable(gfx_clipper_bench clip_line_bench.cpp)
  target_link_libraries(gfx_clipper_bench PRIVATE gfx_clipper benchmark::benchmark benchmark::benchmark_main)
  add_executable(gfx_outcodes_bench outcodes_bench.cpp)
  target_link_libraries(gfx_outcodes_bench PRIVATE gfx_clipper benchmark::benchmark benchmark::benchmark_main)
endif()
