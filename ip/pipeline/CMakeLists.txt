# SPDX-License-Identifier: Apache-2.0
# The pipeline's common parts: the items between stages, the stage kernels
# every fidelity level shares (no SystemC), and the SystemC stage shell with
# the timing interface behind which `lt` and `at` differ.
add_library(gfx_pipeline INTERFACE)
target_include_directories(gfx_pipeline INTERFACE include)
target_link_libraries(gfx_pipeline INTERFACE gfx_numeric gfx_matrix_transform gfx_clipper gfx_float_to_int
                      gfx_rasterizer gfx_frame_buffer)

# Plain C++ parts of the timed levels: the clocked core of fidelity cycle
# (scheduler, FIFOs, stage state machine) and the Chrome trace recorder.
add_library(gfx_pipeline_cycle src/cycle_scheduler.cpp src/trace_recorder.cpp)
target_include_directories(gfx_pipeline_cycle PUBLIC include)
target_link_libraries(gfx_pipeline_cycle PRIVATE fmt::fmt)

# The SystemC side: the stage timing of each level and the fabric that links
# the stages (both made in src/make_stage_timing.cpp), the cycle engine.
add_library(gfx_pipeline_stage src/make_stage_timing.cpp src/cycle_engine.cpp)
target_include_directories(gfx_pipeline_stage PUBLIC include)
target_link_libraries(gfx_pipeline_stage PUBLIC PkgConfig::SYSTEMC gfx_pipeline gfx_pipeline_cycle gfx_log)
target_compile_definitions(gfx_pipeline_stage PRIVATE SC_INCLUDE_DYNAMIC_PROCESSES)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()
