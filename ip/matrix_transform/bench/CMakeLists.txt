# Cost of the matrix transformation unit's arithmetic per number format
# (benchmarks). Built only when Google Benchmark is found.
if(TARGET benchmark::benchmark)
  add_executable(gfx_matrix_transform_bench matrix_unit_bench.cpp)
  target_link_libraries(gfx_matrix_transform_bench PRIVATE gfx_matrix_transform benchmark::benchmark
                        benchmark::benchmark_main)
endif()
