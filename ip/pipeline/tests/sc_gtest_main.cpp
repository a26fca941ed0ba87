// main() for the stage modules' SystemC test benches run by GoogleTest
// (the register bank's pattern). SystemC 2.3 elaborates once per process,
// so each executable builds its rigs once (testing::elaborate_and_run) and
// its test cases inspect them; each case passes alone (CTest runs each in
// its own process) and together. This main() replaces gtest_main's and
// SystemC's: it initialises GoogleTest, then enters the simulator through
// sc_elab_and_sim, whose sc_main runs the tests.
#include <cstdlib>

#include <gtest/gtest.h>
#include <systemc>

int sc_main(int, char*[]) { return RUN_ALL_TESTS(); }

int main(int argc, char* argv[]) {
  setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 0);  // keep --gtest_list_tests parseable
  ::testing::InitGoogleTest(&argc, argv);
  return sc_core::sc_elab_and_sim(argc, argv);
}
