# SPDX-License-Identifier: Apache-2.0
# Block 10: float32 host input to the pipeline's number format (the core is
# NumberFormat<T>::from_float; this folder holds its SystemC stage).
gfx_add_stage_module(gfx_input_converter_module)

add_subdirectory(tests)
