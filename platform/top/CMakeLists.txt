# SPDX-License-Identifier: Apache-2.0
# The platform top: the accelerator's blocks joined by TLM FIFOs, the register
# bank, the CPU running the firmware; fidelity lt, at and cycle; one unit
# alone at cycle (unit_bench, for vp reproduce-thesis).
add_library(gfx_top src/platform.cpp src/accelerator_float18.cpp src/accelerator_float32.cpp
            src/accelerator_double.cpp src/unit_bench.cpp)
target_include_directories(gfx_top PUBLIC include)
target_link_libraries(gfx_top PUBLIC gfx_config gfx_program gfx_output gfx_input_converter_module
                      gfx_matrix_unit_module gfx_clipper_module gfx_float_to_int_module gfx_rasterizer_module
                      gfx_zbt gfx_dvi gfx_register_bank gfx_cpu)
