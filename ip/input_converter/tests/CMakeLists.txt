# SPDX-License-Identifier: Apache-2.0
# Block 10's SystemC stage in the shared stage test bench (ip/pipeline/tests).
gfx_add_test(input_converter_module_test SYSTEMC SOURCES input_converter_module_test.cpp
  LIBS gfx_input_converter_module gfx_stage_bench)
