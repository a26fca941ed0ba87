# SPDX-License-Identifier: Apache-2.0
# One SystemC elaboration per executable; tests/support/sc_gtest_main.cpp explains.
gfx_add_test(register_bank_test SYSTEMC
  SOURCES register_bank_test.cpp peripheral_test.cpp posted_write_test.cpp
  LIBS gfx_register_bank PkgConfig::SYSTEMC)
target_compile_definitions(register_bank_test PRIVATE SC_INCLUDE_DYNAMIC_PROCESSES)
# SystemC's headers test SC_INCLUDE_DYNAMIC_PROCESSES, so the precompiled
# SystemC header (built without it) would be refused: GoogleTest's only.
if(GFX_PCH)
  set_target_properties(register_bank_test PROPERTIES PRECOMPILE_HEADERS_REUSE_FROM gfx_test_pch)
  add_dependencies(register_bank_test gfx_test_pch)
endif()
