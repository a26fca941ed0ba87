// SPDX-License-Identifier: Apache-2.0
// main() of every SystemC test executable run by GoogleTest (target
// gfx_sc_gtest_main; gfx_add_test(... SYSTEMC ...) links it instead of
// gtest_main). A SystemC 2.3 simulation can be elaborated once per process,
// so each test executable holds ONE elaboration (built on first use) and its
// test cases run phases of it with sc_start() or inspect what one run
// recorded; each case passes alone (CTest runs each in its own process) and
// together. This main() replaces gtest_main's and SystemC's: it initialises
// GoogleTest, then enters the simulator through sc_elab_and_sim, whose
// sc_main runs the tests.
#include <cstdlib>

#include <gtest/gtest.h>
#include <systemc>

int sc_main(int, char*[]) { return RUN_ALL_TESTS(); }

int main(int argc, char* argv[]) {
  setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 0);  // keep --gtest_list_tests parseable
  ::testing::InitGoogleTest(&argc, argv);
  return sc_core::sc_elab_and_sim(argc, argv);
}
