# SPDX-License-Identifier: Apache-2.0
gfx_add_test(matrix_unit_test SOURCES matrix_unit_test.cpp LIBS gfx_matrix_transform)
gfx_add_test(matrices_test SOURCES matrices_test.cpp LIBS gfx_matrix_transform)
# The unit's SystemC stage in the shared stage test bench (ip/pipeline/tests).
gfx_add_test(matrix_unit_module_test SYSTEMC SOURCES matrix_unit_module_test.cpp
  LIBS gfx_matrix_unit_module gfx_stage_bench)
# The batch forms on every SIMD target this CPU runs against the scalar path.
gfx_add_test(matrix_batch_test SOURCES matrix_batch_test.cpp LIBS gfx_matrix_transform)
