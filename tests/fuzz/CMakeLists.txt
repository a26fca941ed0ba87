# Fuzz targets (libFuzzer) for the inputs a user or a firmware controls: the
# config loader, the OBJ loader, register-bank access sequences, float18
# arithmetic against MPFR, and the clipper's guarantees. Each target is one
# LLVMFuzzerTestOneInput in fuzz_<name>.cpp with its seed corpus (and the
# inputs of any bug it found) in corpus/<name>/.
#
# GFX_FUZZ=ON (clang-14, see scripts/fuzz): each target is a libFuzzer binary
# fuzz_<name>, the whole project instrumented for coverage with ASan and
# UBSan. Otherwise each target is built with replay_main.cpp as
# fuzz_<name>_replay, and CTest runs it over its corpus, so the invariants
# are checked on every test run (and under GFX_SANITIZE).
function(gfx_fuzz_target name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS;INCLUDES" ${ARGN})
  if(GFX_FUZZ)
    set(exe fuzz_${name})
    add_executable(${exe} ${F_SOURCES})
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  else()
    set(exe fuzz_${name}_replay)
    add_executable(${exe} ${F_SOURCES} replay_main.cpp)
    add_test(NAME fuzz_corpus_${name} COMMAND ${exe} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  endif()
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${F_INCLUDES})
  target_link_libraries(${exe} PRIVATE ${F_LIBS} fmt::fmt)
endfunction()

gfx_fuzz_target(config SOURCES fuzz_config.cpp LIBS gfx_config)
gfx_fuzz_target(obj SOURCES fuzz_obj.cpp LIBS gfx_scene)
gfx_fuzz_target(register_bank SOURCES fuzz_register_bank.cpp LIBS gfx_register_bank PkgConfig::SYSTEMC)
gfx_fuzz_target(clipper SOURCES fuzz_clipper.cpp LIBS gfx_clipper)
if(TARGET PkgConfig::MPFR)
  set(numeric_tests ${PROJECT_SOURCE_DIR}/ip/numeric/tests)
  gfx_fuzz_target(float18 SOURCES fuzz_float18.cpp ${numeric_tests}/mpfr_reference.cpp
                  LIBS gfx_numeric PkgConfig::MPFR INCLUDES ${numeric_tests})
endif()
