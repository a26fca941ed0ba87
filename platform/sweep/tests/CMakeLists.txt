# SPDX-License-Identifier: Apache-2.0
# The sweep library alone (sweep files, points, metrics, CSV, child
# processes), and `vp sweep` end to end on tiny sweeps of the cube scene.
gfx_add_test(sweep_test
  SOURCES sweep_file_test.cpp points_test.cpp metrics_test.cpp results_test.cpp process_test.cpp
  LIBS gfx_sweep gfx_config nlohmann_json::nlohmann_json fmt::fmt)

gfx_add_test(vp_sweep_test SOURCES vp_sweep_test.cpp LIBS gfx_sweep nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(vp_sweep_test PRIVATE VP_BINARY="$<TARGET_FILE:vp>")
add_dependencies(vp_sweep_test vp)
