# SPDX-License-Identifier: Apache-2.0
# What test executables share: gfx_sc_gtest_main, the main() of every
# SystemC test (compiled once; sc_gtest_main.cpp explains).
add_library(gfx_sc_gtest_main OBJECT sc_gtest_main.cpp)
target_link_libraries(gfx_sc_gtest_main PUBLIC GTest::gtest PkgConfig::SYSTEMC)
