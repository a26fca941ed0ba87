// main() for a SystemC test bench run by GoogleTest. A SystemC 2.3
// simulation can be elaborated once per process, so each test executable
// holds ONE elaboration (built on first use) and its test cases run phases
// of it with sc_start(); each case starts by resetting what it uses, so the
// cases pass alone (CTest runs each in its own process) and together.
// This main() replaces gtest_main's and SystemC's: it initialises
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
