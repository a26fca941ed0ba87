# Reliability tests (issue 7): determinism of `vp run` at every fidelity
# level, and docs/errors.md checked against what `vp` really says for every
# bad input (inputs/ holds the files its rows use).
gfx_add_test(determinism_test SOURCES determinism_test.cpp
  LIBS gfx_vp_runner nlohmann_json::nlohmann_json fmt::fmt)
gfx_add_test(errors_doc_test SOURCES errors_doc_test.cpp LIBS gfx_vp_runner fmt::fmt)
target_compile_definitions(errors_doc_test PRIVATE VP_BINARY="$<TARGET_FILE:vp>")
add_dependencies(errors_doc_test vp)
