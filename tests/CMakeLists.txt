# Integration tests: the reference pipeline on the standard scenes (golden
# images, conservation, an independent projection check) and `vp` itself.
gfx_add_test(reference_pipeline_test
  SOURCES reference/golden_test.cpp reference/conservation_test.cpp reference/independent_projection_test.cpp
          reference/scene_runner.cpp
  LIBS gfx_reference gfx_program gfx_scene gfx_config gfx_output glm::glm fmt::fmt)

gfx_add_test(vp_cli_test SOURCES vp/vp_cli_test.cpp LIBS nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(vp_cli_test PRIVATE VP_BINARY="$<TARGET_FILE:vp>")
add_dependencies(vp_cli_test vp)
