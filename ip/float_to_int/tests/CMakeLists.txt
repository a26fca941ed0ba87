# SPDX-License-Identifier: Apache-2.0
gfx_add_test(float_to_int_test SOURCES float_to_int_test.cpp LIBS gfx_float_to_int)
# The SystemC stage in the shared stage test bench (ip/pipeline/tests).
gfx_add_test(float_to_int_module_test SYSTEMC SOURCES float_to_int_module_test.cpp
  LIBS gfx_float_to_int_module gfx_stage_bench)
