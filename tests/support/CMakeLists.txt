# SPDX-License-Identifier: Apache-2.0
# What test executables share: gfx_sc_gtest_main, the main() of every
# SystemC test (compiled once; sc_gtest_main.cpp explains).
add_library(gfx_sc_gtest_main OBJECT sc_gtest_main.cpp)
target_link_libraries(gfx_sc_gtest_main PUBLIC GTest::gtest PkgConfig::SYSTEMC)
# gfx_test_source_dir: the repository's path for every test (source_dir.h);
# the one file compiled with it.
add_library(gfx_test_source_dir STATIC source_dir.cpp)
target_include_directories(gfx_test_source_dir PUBLIC include)
target_compile_definitions(gfx_test_source_dir PRIVATE GFX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
