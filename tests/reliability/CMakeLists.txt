# SPDX-License-Identifier: Apache-2.0
# Reliability tests: determinism of `vp run` at every fidelity
# level, and docs/errors.md checked against what `vp` really says for every
# bad input (inputs/ holds the files its rows use).
gfx_add_test(determinism_test SOURCES determinism_test.cpp
  LIBS gfx_vp_runner nlohmann_json::nlohmann_json fmt::fmt)
gfx_add_test(errors_doc_test SOURCES errors_doc_test.cpp LIBS gfx_vp_runner fmt::fmt)
target_compile_definitions(errors_doc_test PRIVATE VP_BINARY="$<TARGET_FILE:vp>")
add_dependencies(errors_doc_test vp)

# Numerical extremes end to end: every level (the SystemC ones in forked
# children, one elaboration each) in every number format.
gfx_add_test(extremes_test SOURCES extremes_test.cpp
  LIBS gfx_top gfx_reference gfx_program gfx_scene gfx_config gfx_output gfx_vp_runner
       nlohmann_json::nlohmann_json fmt::fmt)
