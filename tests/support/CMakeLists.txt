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

# The precompiled headers every test executable reuses (gfx_add_test,
# GFX_PCH): GoogleTest and GoogleMock in gfx_test_pch's, the same plus
# SystemC and TLM in gfx_sc_gtest_main's for a SystemC bench. A reuser may
# add definitions the headers do not test (FMT_SHARED, VP_BINARY, ...), but
# none that they do: GCC refuses the header then (-Winvalid-pch, an error
# with -Werror), and clang would use it as it was built. So a target
# compiled with SC_INCLUDE_DYNAMIC_PROCESSES reuses gfx_test_pch, without
# SystemC in it.
# ccache caches them with the sloppiness scripts/ccache-env sets. With
# clang, -fno-pch-timestamp keeps the headers' modification times out of the
# file, but the build folder's path stays in it: the sanitizer build turns
# GFX_PCH off (scripts/sanitize-env says why).
if(GFX_PCH)
  add_library(gfx_test_pch OBJECT pch.cpp)
  target_link_libraries(gfx_test_pch PUBLIC GTest::gtest GTest::gmock)
  target_precompile_headers(gfx_test_pch PRIVATE <gtest/gtest.h> <gmock/gmock.h>)
  target_link_libraries(gfx_sc_gtest_main PUBLIC GTest::gmock)
  target_precompile_headers(gfx_sc_gtest_main PRIVATE <gtest/gtest.h> <gmock/gmock.h> <systemc> <tlm>)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    target_compile_options(gfx_test_pch PRIVATE "SHELL:-Xclang -fno-pch-timestamp")
    target_compile_options(gfx_sc_gtest_main PRIVATE "SHELL:-Xclang -fno-pch-timestamp")
  endif()
endif()
