// libsystemc refers to sc_main; in the test binaries GoogleTest's main runs
// the tests (which call sc_start themselves when they simulate), so this
// one is never called.
extern "C" int sc_main(int, char**) { return 0; }
