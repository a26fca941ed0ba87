# SPDX-License-Identifier: Apache-2.0
# One SystemC elaboration per executable; tests/support/sc_gtest_main.cpp explains.
gfx_add_test(register_bank_test SYSTEMC
  SOURCES register_bank_test.cpp peripheral_test.cpp
  LIBS gfx_register_bank PkgConfig::SYSTEMC)
target_compile_definitions(register_bank_test PRIVATE SC_INCLUDE_DYNAMIC_PROCESSES)
