# SPDX-License-Identifier: Apache-2.0
# Block 10: float32 host input to the pipeline's number format (the core is
# NumberFormat<T>::from_float; this folder holds its SystemC stage).
add_library(gfx_input_converter_module INTERFACE)
target_include_directories(gfx_input_converter_module INTERFACE include)
target_link_libraries(gfx_input_converter_module INTERFACE gfx_pipeline gfx_pipeline_stage)

add_subdirectory(tests)
