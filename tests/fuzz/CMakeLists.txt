# SPDX-License-Identifier: Apache-2.0
# Fuzz targets (libFuzzer) for the inputs a user or a firmware controls: the
# config loader, the OBJ loader, register-bank access sequences, float18
# arithmetic against MPFR, and the clipper's guarantees. Each target is one
# LLVMFuzzerTestOneInput in fuzz_<name>.cpp with its seed corpus (and the
# inputs of any bug it found) in corpus/<name>/.
#
# Each target's sources build once (an object library) and link into
# fuzz_<name>_replay, with replay_main.cpp, which CTest runs over the corpus
# (fuzz_corpus_<name>): every test run checks the invariants on the seeds
# and the regressions, under the sanitizers too. With GFX_FUZZ (clang-14, the
# sanitizer build of scripts/sanitize, which scripts/fuzz uses) the same
# objects also link with libFuzzer into fuzz_<name>.
function(gfx_fuzz_target name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS;INCLUDES" ${ARGN})
  add_library(fuzz_${name}_input OBJECT ${F_SOURCES})
  target_include_directories(fuzz_${name}_input PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${F_INCLUDES})
  target_link_libraries(fuzz_${name}_input PUBLIC ${F_LIBS} fmt::fmt)
  add_executable(fuzz_${name}_replay replay_main.cpp)
  target_link_libraries(fuzz_${name}_replay PRIVATE fuzz_${name}_input)
  add_test(NAME fuzz_corpus_${name} COMMAND fuzz_${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(GFX_FUZZ)
    add_executable(fuzz_${name} $<TARGET_OBJECTS:fuzz_${name}_input>)
    target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS} fmt::fmt)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
endfunction()

gfx_fuzz_target(config SOURCES fuzz_config.cpp LIBS gfx_config)
gfx_fuzz_target(obj SOURCES fuzz_obj.cpp LIBS gfx_scene)
gfx_fuzz_target(register_bank SOURCES fuzz_register_bank.cpp LIBS gfx_register_bank PkgConfig::SYSTEMC
  INCLUDES ${PROJECT_SOURCE_DIR}/ip/register_bank/tests)
gfx_fuzz_target(clipper SOURCES fuzz_clipper.cpp LIBS gfx_clipper)
if(TARGET PkgConfig::MPFR)
  set(numeric_tests ${PROJECT_SOURCE_DIR}/ip/numeric/tests)
  gfx_fuzz_target(float18 SOURCES fuzz_float18.cpp ${numeric_tests}/mpfr_reference.cpp
                  LIBS gfx_numeric PkgConfig::MPFR INCLUDES ${numeric_tests})
endif()
