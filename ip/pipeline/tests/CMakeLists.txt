# SPDX-License-Identifier: Apache-2.0
# The stage test bench every block's SystemC tests share (driver, sink,
# rigs; include/gfx/pipeline/testing/): one SystemC elaboration per
# executable, see tests/support/sc_gtest_main.cpp, the main() a test gets
# with gfx_add_test(... SYSTEMC ...).
add_library(gfx_stage_bench INTERFACE)
target_include_directories(gfx_stage_bench INTERFACE include)
target_link_libraries(gfx_stage_bench INTERFACE gfx_numeric gfx_pipeline_stage PkgConfig::SYSTEMC)

gfx_add_test(stage_timing_test SYSTEMC SOURCES stage_timing_test.cpp LIBS gfx_stage_bench)
gfx_add_test(stage_module_test SYSTEMC SOURCES stage_module_test.cpp LIBS gfx_stage_bench)
# lt's chain carried depth first against the stamp chain stepped (toy stages).
gfx_add_test(lt_chain_test SYSTEMC SOURCES lt_chain_test.cpp LIBS gfx_stage_bench)
# The clocked core of fidelity cycle alone (no SystemC kernel, plain gtest main).
gfx_add_test(cycle_stage_test SOURCES cycle_stage_test.cpp LIBS gfx_pipeline_cycle)
# The Chrome trace writer alone (plain C++).
gfx_add_test(trace_recorder_test SOURCES trace_recorder_test.cpp LIBS gfx_pipeline_cycle nlohmann_json::nlohmann_json)
# The stage kernels' batch forms against their per-item forms (no SystemC).
gfx_add_test(kernels_test SOURCES kernels_test.cpp LIBS gfx_pipeline)
# The store of a stage's results prepared at lt for a batch (no SystemC).
gfx_add_test(look_ahead_test SOURCES look_ahead_test.cpp LIBS gfx_pipeline)
# A FIFO's level written while the run goes, for the trace at `at` (no SystemC).
gfx_add_test(fifo_level_stream_test SOURCES fifo_level_stream_test.cpp LIBS gfx_pipeline)
