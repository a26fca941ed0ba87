# SPDX-License-Identifier: Apache-2.0
gfx_add_test(dvi_timing_test SOURCES dvi_timing_test.cpp LIBS gfx_dvi_core)
gfx_add_test(dvi_scan_out_test SOURCES scan_out_test.cpp LIBS gfx_dvi_core)
# SystemC 2.3 allows one elaboration per process, so each SystemC scenario
# is its own executable with a single test; configurations it compares are
# independent module instances in that one elaboration, and phases are
# successive sc_start calls.
foreach(scenario dvi_scan_test dvi_underrun_test dvi_tearing_test)
  gfx_add_test(${scenario} SYSTEMC SOURCES ${scenario}.cpp LIBS gfx_dvi)
endforeach()
