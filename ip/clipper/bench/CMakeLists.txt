# SPDX-License-Identifier: Apache-2.0
# Cost of Cohen-Sutherland 3D line clipping per number format
# (benchmarks). Built only when Google Benchmark is found.
if(TARGET benchmark::benchmark)
  add_executable(gfx_clipper_bench clip_line_bench.cpp)
  target_link_libraries(gfx_clipper_bench PRIVATE gfx_clipper benchmark::benchmark benchmark::benchmark_main)
endif()
