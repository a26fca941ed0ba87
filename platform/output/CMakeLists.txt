# SPDX-License-Identifier: Apache-2.0
# Outputs of a run: PNG frames (libpng) and stats.json (nlohmann-json).
add_library(gfx_output src/png.cpp src/stats.cpp)
target_include_directories(gfx_output PUBLIC include)
target_link_libraries(gfx_output PUBLIC gfx_numeric nlohmann_json::nlohmann_json PRIVATE PNG::PNG fmt::fmt)

gfx_add_test(output_test SOURCES tests/progress_line_test.cpp LIBS gfx_output)
