# SPDX-License-Identifier: Apache-2.0
# Fidelity `reference`: the algorithm cores chained without SystemC.
add_library(gfx_reference src/reference_pipeline.cpp src/endpoint_error.cpp)
target_include_directories(gfx_reference PUBLIC include)
target_link_libraries(gfx_reference PUBLIC gfx_pipeline gfx_program gfx_output gfx_frame_buffer)
