# SPDX-License-Identifier: Apache-2.0
# Integration tests: the reference pipeline on the standard scenes (golden
# images, conservation, an independent projection check), `vp` itself, and
# the SystemC platform at lt and at against reference.
gfx_add_test(reference_pipeline_test
  SOURCES reference/golden_test.cpp reference/conservation_test.cpp reference/independent_projection_test.cpp
          reference/scene_runner.cpp
  LIBS gfx_reference gfx_program gfx_scene gfx_config gfx_output glm::glm fmt::fmt)

add_library(gfx_vp_runner STATIC vp/vp_runner.cpp)
target_include_directories(gfx_vp_runner PUBLIC vp)
target_link_libraries(gfx_vp_runner PUBLIC fmt::fmt gfx_test_source_dir)
target_compile_definitions(gfx_vp_runner PRIVATE VP_BINARY="$<TARGET_FILE:vp>")
add_dependencies(gfx_vp_runner vp)

gfx_add_test(vp_cli_test SOURCES vp/vp_cli_test.cpp LIBS gfx_vp_runner gfx_config nlohmann_json::nlohmann_json fmt::fmt)
gfx_add_test(platform_run_test SOURCES platform/platform_run_test.cpp
  LIBS gfx_vp_runner gfx_output nlohmann_json::nlohmann_json fmt::fmt)
gfx_add_test(cycle_run_test SOURCES platform/cycle_run_test.cpp
  LIBS gfx_vp_runner gfx_output nlohmann_json::nlohmann_json fmt::fmt)
gfx_add_test(timing_accuracy_test SOURCES platform/timing_accuracy_test.cpp
  LIBS gfx_vp_runner nlohmann_json::nlohmann_json fmt::fmt)
gfx_add_test(elaboration_test SOURCES platform/elaboration_test.cpp
  LIBS gfx_vp_runner gfx_output nlohmann_json::nlohmann_json fmt::fmt)
gfx_add_test(vp_stats_doc_test SOURCES vp/stats_doc_test.cpp
  LIBS gfx_vp_runner gfx_output gfx_clipper nlohmann_json::nlohmann_json fmt::fmt)
gfx_add_test(vp_run_output_test SOURCES vp/run_output_test.cpp LIBS gfx_vp_runner nlohmann_json::nlohmann_json fmt::fmt)
gfx_add_test(vp_tradeoff_test SOURCES vp/tradeoff_test.cpp LIBS gfx_vp_runner fmt::fmt)
gfx_add_test(vp_reproduce_thesis_test SOURCES vp/reproduce_thesis_test.cpp LIBS gfx_vp_runner fmt::fmt)
gfx_add_test(vp_bench_test SOURCES vp/bench_test.cpp LIBS gfx_vp_runner nlohmann_json::nlohmann_json fmt::fmt)
gfx_add_test(vp_log_option_test SOURCES vp/log_option_test.cpp LIBS gfx_vp_runner fmt::fmt)

# Firmware that users bring (RV32 ELF and host .so), run by vp.
add_subdirectory(firmware)

# Fuzz targets: libFuzzer binaries with GFX_FUZZ, corpus replays otherwise.
add_subdirectory(fuzz)

# Reliability: determinism at every fidelity level, docs/errors.md checked.
add_subdirectory(reliability)

# The repository stands alone: no file cites design notes outside it or issue
# numbers (the check, and the check that it finds planted mentions).
add_test(NAME repo_stands_alone COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/repo/stands_alone_test.sh ${PROJECT_SOURCE_DIR})
add_test(NAME repo_stands_alone_selftest
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/repo/stands_alone_selftest.sh ${CMAKE_CURRENT_BINARY_DIR}/stands_alone_selftest)
# Every source names its licence (SPDX), and the check finds one that does not.
add_test(NAME repo_spdx COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/repo/spdx_test.sh ${PROJECT_SOURCE_DIR})
add_test(NAME repo_spdx_selftest
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/repo/spdx_selftest.sh ${CMAKE_CURRENT_BINARY_DIR}/spdx_selftest)
