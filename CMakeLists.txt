# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.20)
project(gfx3d_vp VERSION 0.1.0 LANGUAGES C CXX)

# Debian's SystemC 2.3.4 is built for C++17; C++20 fails to link
# (sc_api_version_2_3_4_cxx202002L). Firmware is C99.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

add_compile_options(-Wall -Wextra)
option(GFX_WERROR "Treat warnings as errors" OFF)
if(GFX_WERROR)
  add_compile_options(-Werror)
endif()

# Sanitizers. GFX_SANITIZE: the whole build with AddressSanitizer and
# UndefinedBehaviorSanitizer, stopping at the first report. GFX_FUZZ: the
# same with clang's coverage instrumentation for libFuzzer, and the libFuzzer
# targets of tests/fuzz besides the rest: the sanitizer build of
# scripts/sanitize and scripts/fuzz (scripts/sanitize-env).
option(GFX_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(GFX_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang-14)" OFF)
if(GFX_SANITIZE OR GFX_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GFX_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GFX_FUZZ needs clang: -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
# gfx_no_fuzz_coverage(TARGET): the target's own files without libFuzzer's
# coverage instrumentation. For what no fuzz target links (the test
# executables, vp): the coverage only guides the fuzzer, and compiling it
# costs about a tenth of a sanitized compile. The libraries keep it.
function(gfx_no_fuzz_coverage target)
  if(GFX_FUZZ)
    target_compile_options(${target} PRIVATE -fno-sanitize=fuzzer-no-link)
  endif()
endfunction()

find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMC REQUIRED IMPORTED_TARGET systemc)
find_package(glm REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(PNG REQUIRED)
find_package(GTest REQUIRED)
# The Google Benchmarks of the IP blocks (ip/*/bench), when Google Benchmark
# is found. They are not tests: CI and the sanitizer build leave them out
# (-DGFX_BENCHMARKS=OFF).
option(GFX_BENCHMARKS "Build the Google Benchmarks (ip/*/bench) if Google Benchmark is found" ON)
if(GFX_BENCHMARKS)
  find_package(benchmark QUIET)
endif()
# Portable SIMD with run-time dispatch (libhwy-dev): the batch kernels.
find_package(hwy REQUIRED)
pkg_check_modules(MPFR IMPORTED_TARGET mpfr)

# Precompiled headers for the test executables (tests/support/CMakeLists.txt).
option(GFX_PCH "Precompiled headers (GoogleTest, GoogleMock, SystemC, TLM) for the test executables" ON)

enable_testing()
include(GoogleTest)

# gfx_add_test(NAME [SYSTEMC] SOURCES src... LIBS lib...): one GoogleTest
# executable, its cases registered with CTest. SYSTEMC: a SystemC test bench,
# whose main() is gfx_sc_gtest_main's (tests/support) instead of gtest_main's.
function(gfx_add_test name)
  cmake_parse_arguments(T "SYSTEMC" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  if(T_SYSTEMC)
    set(main gfx_sc_gtest_main)
  else()
    set(main GTest::gtest_main)
  endif()
  # gfx_test_source_dir: the repository's path (gfx/testing/source_dir.h).
  target_link_libraries(${name} PRIVATE ${T_LIBS} ${main} GTest::gtest GTest::gmock gfx_test_source_dir)
  if(GFX_PCH)
    # The precompiled headers of tests/support: GoogleTest and GoogleMock,
    # plus SystemC and TLM for a SystemC bench.
    if(T_SYSTEMC)
      target_precompile_headers(${name} REUSE_FROM gfx_sc_gtest_main)
    else()
      target_precompile_headers(${name} REUSE_FROM gfx_test_pch)
    endif()
  endif()
  gfx_no_fuzz_coverage(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "GFX_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()
add_subdirectory(tests/support)

# gfx_add_stage_module(NAME [LIBS...]): a block's SystemC stage, header only
# (include/gfx/<block>/<block>_module.h), on the pipeline's StageModule and
# the block's core (LIBS).
function(gfx_add_stage_module name)
  add_library(${name} INTERFACE)
  target_include_directories(${name} INTERFACE include)
  target_link_libraries(${name} INTERFACE ${ARGN} gfx_pipeline gfx_pipeline_stage)
endfunction()

# One folder per hardware block (algorithm core + SystemC module + tests).
set(GFX_IP_BLOCKS log numeric matrix_transform clipper float_to_int rasterizer
    frame_buffer pipeline input_converter zbt dvi register_bank)
foreach(block ${GFX_IP_BLOCKS})
  if(EXISTS ${PROJECT_SOURCE_DIR}/ip/${block}/CMakeLists.txt)
    add_subdirectory(ip/${block})
  endif()
endforeach()

foreach(dir firmware_stubs platform tests)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
