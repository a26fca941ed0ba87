// SPDX-License-Identifier: Apache-2.0
// vp: the gfx3d virtual platform's command line. Each sub-command lives in
// its own file (run_command.cpp, ...) and registers itself here.
#include <CLI/CLI.hpp>

#include <unistd.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <systemc>

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "commands.h"

// libsystemc refers to sc_main (its own main() would call it). vp has its
// own main() so that SystemC's banner does not precede vp's output; the
// simulation is started by the fidelity levels that need it.
extern "C" int sc_main(int, char*[]) { return 1; }

namespace gfx::vp {

std::string self_path() {
  std::vector<char> buf(4096);
  const ssize_t n = readlink("/proc/self/exe", buf.data(), buf.size() - 1);
  return n > 0 ? std::string(buf.data(), static_cast<std::size_t>(n)) : std::string("vp");
}

}  // namespace gfx::vp

int main(int argc, char** argv) {
#ifdef __GLIBC__
  // Keep the memory the process frees for its next allocations instead of
  // giving it back to the kernel: a block of 128 KiB or more would otherwise
  // be a fresh mmap, and a freed heap top would be trimmed, so the frame's
  // buffers (after the scene build has freed more than they need) and the
  // PNG writer's would fault in again page by page. On this project's
  // virtual machines a page fault costs microseconds: at `reference` the
  // 70,000-triangle sphere's frame and PNG took 2.2 + 1.8 to 6 ms with them
  // and 1.3 + 0.7 ms without.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);   // glibc's largest: allocations below 32 MiB from the heap
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
  CLI::App app{"gfx3d-vp: a virtual platform of the FPGA 3D wireframe graphics accelerator"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("vp ") + gfx::vp::version() + " (gfx3d-vp; SystemC " +
                                        sc_core::sc_release() + ")");
  app.footer(
      "Example: vp run configs/scenes/cube.yaml --set platform.fidelity=at --out out/cube\n"
      "Each command's --help has its own examples. The config keys: vp keys [PATTERN]; stats.json's fields: "
      "docs/stats.md.");

  const std::vector<gfx::vp::Command> commands = {
      gfx::vp::register_run(app),
      gfx::vp::register_keys(app),
      gfx::vp::register_unit_bench(app),
      gfx::vp::register_tradeoff(app),
      gfx::vp::register_sweep(app),
      gfx::vp::register_bench(app),
      gfx::vp::register_reproduce_thesis(app),
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // CLI11 reports an unknown sub-command as "A subcommand is required":
    // name it and list the sub-commands --help lists (a hidden one, in the
    // group "", is known but not offered).
    std::string known;
    bool is_known = false;
    for (const auto& c : commands) {
      if (!c.app->get_group().empty()) known += (known.empty() ? "" : ", ") + c.app->get_name();
      is_known |= argc > 1 && c.app->get_name() == argv[1];
    }
    if (argc > 1 && argv[1][0] != '-' && !is_known) {
      std::fprintf(stderr, "vp: command line: unknown sub-command \"%s\" (expected one of %s)\n", argv[1],
                   known.c_str());
      return 2;
    }
    if (argc == 1) {
      std::fprintf(stderr, "vp: command line: a sub-command is required (one of %s; vp --help)\n", known.c_str());
      return 2;
    }
    std::fprintf(stderr, "vp: command line: %s\n", e.what());
    return 2;
  }

  try {
    for (const auto& c : commands)
      if (c.app->parsed()) return c.action();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vp: %s\n", e.what());
    return 1;
  }
  return 1;
}
