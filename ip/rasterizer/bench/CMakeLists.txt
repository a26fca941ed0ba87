# SPDX-License-Identifier: Apache-2.0
# Cost of Bresenham line drawing, alone and behind float to integer per
# number format (benchmarks). Built only when Google Benchmark is found.
if(TARGET benchmark::benchmark)
  add_executable(gfx_rasterizer_bench draw_line_bench.cpp)
  target_link_libraries(gfx_rasterizer_bench PRIVATE gfx_rasterizer gfx_float_to_int benchmark::benchmark
                        benchmark::benchmark_main)
endif()
