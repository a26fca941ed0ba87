# SPDX-License-Identifier: Apache-2.0
# float18 proven against MPFR, plus the float32/double formats' flags.
if(NOT TARGET PkgConfig::MPFR)
  message(FATAL_ERROR "The numeric tests need MPFR (libmpfr-dev): the float18 reference")
endif()
gfx_add_test(gfx_numeric_tests
  SOURCES mpfr_reference.cpp float18_mpfr_test.cpp float18_encoding_test.cpp
          float18_extremes_test.cpp ieee_format_test.cpp number_format_test.cpp
  LIBS gfx_numeric PkgConfig::MPFR)
