// vp: run the gfx3d virtual platform.
//   vp run CONFIG [--set key=value]... [--out DIR]
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <exception>

#include <systemc>

#include "commands.h"

// libsystemc refers to sc_main (its own main() would call it). vp has its
// own main() so that SystemC's banner does not precede vp's output; the
// simulation is started by the fidelity levels that need it.
int sc_main(int, char*[]) { return 1; }

int main(int argc, char** argv) {
  CLI::App app{"gfx3d-vp: a virtual platform of the FPGA 3D wireframe graphics accelerator"};
  app.require_subcommand(1);

  gfx::vp::RunOptions run;
  CLI::App* run_cmd = app.add_subcommand("run", "Run the firmware on the platform; write frame PNGs and stats.json");
  run_cmd->add_option("config", run.config, "Platform config (YAML)")->required();
  run_cmd->add_option("--set", run.overrides, "Override a config key: dotted.key=value (repeatable)");
  run_cmd->add_option("--out", run.out_dir, "Output directory")->capture_default_str();
  run_cmd->add_flag("--log-regs", run.log_registers, "Log every register access: time, register, value");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "vp: command line: %s\n", e.what());
    return 2;
  }

  try {
    if (run_cmd->parsed()) return gfx::vp::run_command(run);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vp: %s\n", e.what());
    return 1;
  }
  return 1;
}
