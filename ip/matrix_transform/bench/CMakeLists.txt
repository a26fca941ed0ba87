# SPDX-License-Identifier: Apache-2.0
# Cost of the matrix transformation unit's arithmetic per number format
# (matrix_unit_bench), and of its batch forms per format, path and SIMD
# target (matrix_batch_bench). Built only when Google Benchmark is found.
if(TARGET benchmark::benchmark)
  add_executable(gfx_matrix_transform_bench matrix_unit_bench.cpp)
  target_link_libraries(gfx_matrix_transform_bench PRIVATE gfx_matrix_transform benchmark::benchmark
                        benchmark::benchmark_main)
  add_executable(gfx_matrix_batch_bench matrix_batch_bench.cpp)
  target_link_libraries(gfx_matrix_batch_bench PRIVATE gfx_matrix_transform benchmark::benchmark)
endif()
