# SPDX-License-Identifier: Apache-2.0
# Cost of one operation through NumberFormat<T> in each format (for the
# speed/accuracy trade). Built only when Google Benchmark is found.
if(TARGET benchmark::benchmark)
  add_executable(gfx_numeric_bench number_format_bench.cpp)
  target_link_libraries(gfx_numeric_bench PRIVATE gfx_numeric benchmark::benchmark benchmark::benchmark_main)
endif()
