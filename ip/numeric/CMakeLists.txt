# SPDX-License-Identifier: Apache-2.0
# Number formats: float18 (bit-exact to the accelerator), float32, double,
# behind one NumberFormat<T> interface.
add_library(gfx_numeric src/float18.cpp src/number_format.cpp)
target_include_directories(gfx_numeric PUBLIC include)
# Reproducible arithmetic: no contraction of a*b+c into FMA.
target_compile_options(gfx_numeric PUBLIC -ffp-contract=off)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
