// SPDX-License-Identifier: Apache-2.0
// CpuSystem: the CPU and its firmware built from the config, bound to the
// register bank, and the run control (time limit, deadlock, SIGINT).
#include "gfx/cpu/cpu_system.h"

#include <csignal>
#include <cmath>
#include <cstdio>

#include <fmt/format.h>

#include "draw_scene.h"
#include "gfx/cpu/gdb_stub.h"
#include "gfx/cpu/rv32_iss.h"
#include "gfx/cpu/scene_image.h"
#include "gfx/register_bank/register_bank.h"

namespace gfx::cpu {

namespace {

volatile std::sig_atomic_t g_sigint = 0;
bool g_sigint_caught = false;

void on_sigint(int) { g_sigint = 1; }

// Why the bank cannot raise its interrupt while the CPU waits, or "".
std::string why_no_interrupt(const register_bank::RegisterBank& bank) {
  const std::uint32_t enabled = bank.irq_enable.value, pending = bank.irq_status.value;
  if (pending & enabled) return "";  // the line is rising
  switch (bank.frame_state()) {
    case register_bank::FrameState::drawing:
      return enabled & GFX3D_IRQ_FRAME_DONE ? "" : "a frame is being drawn, but IRQ_ENABLE.FRAME_DONE is off";
    case register_bank::FrameState::open:
      return "the frame is open: FRAME_END was not written, so no frame-done interrupt can come";
    case register_bank::FrameState::idle: break;
  }
  return "no frame is being drawn, so no frame-done interrupt can come";
}

}  // namespace

bool interrupt_requested() { return g_sigint != 0; }

void catch_sigint() {
  if (g_sigint_caught) return;
  g_sigint_caught = true;
  struct sigaction sa {};
  sa.sa_handler = &on_sigint;
  sa.sa_flags = SA_RESETHAND;  // the second SIGINT ends vp; no SA_RESTART: a blocking accept() returns
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
}

program::ElaborationPlan elaboration_plan(const FirmwareSpec& firmware, const config::Config& cfg,
                                          const program::SceneProgram& program) {
  return firmware.user() ? program::ElaborationPlan{} : program::plan_elaboration(cfg, program);
}

struct CpuSystem::Parts {
  sc_core::sc_signal<bool> irq{"cpu_irq"};
  std::unique_ptr<HostSceneImage> host_scene;
  std::unique_ptr<Rv32Iss> iss;
  std::unique_ptr<GdbStub> gdb;
};

CpuSystem::CpuSystem(const config::Config& cfg, const FirmwareSpec& firmware, const program::SceneProgram& program,
                     register_bank::RegisterBank& bank, const CpuSystemOptions& options)
    : cfg_(cfg), firmware_(firmware), parts_(std::make_unique<Parts>()) {
  const bool rv32 = firmware.isa == config::Isa::rv32;
  check_debuggable(firmware, options.gdb_port);
  if (options.gdb_port >= 0) {
    try {
      parts_->gdb = std::make_unique<GdbStub>(options.gdb_port);
    } catch (const std::runtime_error& e) {
      throw config::InputError("vp run", 0, "", fmt::format("--gdb {}: {}", options.gdb_port, e.what()));
    }
  }

  CpuOptions o;
  o.clock_mhz = cfg.platform.clocks.cpu_mhz;
  o.bus_cycles_per_access = static_cast<unsigned>(cfg.platform.cpu.bus_cycles_per_access);
  o.timing = options.timing;
  o.quantum = sc_core::sc_time(cfg.platform.quantum_ns, sc_core::SC_NS);
  o.stop_when_done = true;
  cpu_ = std::make_unique<Cpu>("cpu", o);
  cpu_->bus.bind(bank.bus);
  bank.irq(parts_->irq);
  cpu_->irq(parts_->irq);
  cpu_->set_interrupt_source([&bank] { return why_no_interrupt(bank); });
  cpu_->set_register_namer([&bank](std::uint64_t addr) -> std::string {
    if (addr < bank.base() || addr - bank.base() >= 0x1000) return "";
    const register_bank::Register* r = bank.find(static_cast<std::uint32_t>(addr - bank.base()));
    return r ? r->name() : "";
  });

  const bool has_scene = program.has_3d() || program.has_2d();
  if (rv32) {
    Rv32MemoryMap map;
    map.memory_base = cfg.platform.cpu.memory_base;
    map.memory_bytes = cfg.platform.cpu.memory_bytes;
    map.scene_base = cfg.platform.cpu.scene_base;
    map.register_base = cfg.platform.register_base;
    std::vector<std::uint8_t> scene = rv32_scene_image(program, map.scene_base);
    if (!has_scene) std::fill(scene.begin(), scene.begin() + 4, 0);  // no magic: gfx3d_scene() is NULL
    parts_->iss = std::make_unique<Rv32Iss>(*cpu_, *firmware.elf, map, std::move(scene), cfg.platform.cpu.cpi);
    if (parts_->gdb) {
      parts_->iss->attach(parts_->gdb.get());
      std::fprintf(stderr, "vp: waiting for GDB on 127.0.0.1:%d (gdb-multiarch %s -ex 'target remote 127.0.0.1:%d')\n",
                   parts_->gdb->port(), firmware.user() ? firmware.path.c_str() : GFX_EXAMPLE_RV32_ELF,
                   parts_->gdb->port());
      std::fflush(stderr);
    }
    Rv32Iss* iss = parts_->iss.get();
    cpu_->load_firmware([iss] { return iss->run(); });
    return;
  }
  parts_->host_scene = std::make_unique<HostSceneImage>(program);
  const std::string name = firmware.name();
  cpu_->set_describer([name] { return "the CPU (host) runs " + (name == "example" ? "the example firmware" : name); });
  cpu_->set_scene(has_scene ? parts_->host_scene->image() : nullptr);
  if (firmware.kind == FirmwareSpec::Kind::shared_object) {
    cpu_->set_hal_binder(firmware.so->bind);
    int (*main_fn)(void) = firmware.so->main;
    cpu_->load_firmware([main_fn] { return main_fn(); });
    return;
  }
  const gfx3d_scene_image* image = parts_->host_scene->image();
  const std::uint32_t base = cfg.platform.register_base;
  cpu_->load_firmware([image, base] { return draw_scene(image, base, GFX3D_WAIT_IRQ); });
}

CpuSystem::~CpuSystem() = default;

RunOutcome CpuSystem::run() {
  const double limit_ms = cfg_.platform.max_sim_time_ms;
  const sc_core::sc_time limit = limit_ms > 0 ? sc_core::sc_time(limit_ms, sc_core::SC_MS) : sc_core::sc_max_time();
  const sc_core::sc_time slice(1, sc_core::SC_MS);  // SIGINT is looked at between slices
  Cpu& cpu = *cpu_;
  catch_sigint();
  {
    for (;;) {
      if (g_sigint) {
        cpu.stop(StopReason::interrupted, fmt::format("interrupted (SIGINT) at {}; {}",
                                                      sc_core::sc_time_stamp().to_string(), cpu.describe_state()));
        break;
      }
      const sc_core::sc_time now = sc_core::sc_time_stamp();
      if (now >= limit) {
        cpu.stop(StopReason::sim_time_limit,
                 fmt::format("stopped at the simulated time limit, {} (platform.max_sim_time_ms = {:g}; 0 = none), "
                             "before the firmware ended; {}",
                             now.to_string(), limit_ms, cpu.describe_state()));
        break;
      }
      // One step to the next stop, `end`: the next slice or the limit.
      const sc_core::sc_time end = now + std::min(slice, limit - now);
      // Something is due, but not before `end` (a loosely timed CPU that ran
      // ahead waits beyond it): straight on to `end`. A step that could stop
      // early would move neither time nor a delta, and SystemC would warn
      // that it did nothing (W571).
      const bool nothing_due_before_end =
          sc_core::sc_get_status() == sc_core::SC_PAUSED && sc_core::sc_pending_activity() &&
          !sc_core::sc_pending_activity_at_current_time() && sc_core::sc_time_to_pending_activity() > end - now;
      // Otherwise up to `end`, stopping early if nothing is left to happen
      // (then the time is that of the last event).
      sc_core::sc_start(end - now, nothing_due_before_end ? sc_core::SC_RUN_TO_TIME : sc_core::SC_EXIT_ON_STARVATION);
      if (nothing_due_before_end) continue;
      if (sc_core::sc_get_status() == sc_core::SC_STOPPED || cpu.stopped() || cpu.exit_code()) break;
      if (!sc_core::sc_pending_activity()) {
        cpu.stop(StopReason::deadlock,
                 fmt::format("deadlock at {}: nothing in the simulation is left to happen and the firmware has not "
                             "ended; {}",
                             sc_core::sc_time_stamp().to_string(), cpu.describe_state()));
        break;
      }
      if (sc_core::sc_time_stamp() < end) sc_core::sc_start(end - sc_core::sc_time_stamp());
    }
  }
  if (parts_->gdb && cpu.stopped()) parts_->gdb->ended(0, cpu.stop_reason() == StopReason::interrupted ? 2 : 9);
  RunOutcome out;
  if (cpu.stopped()) {
    out.exit_status = cpu.stop_reason() == StopReason::interrupted ? 130 : 1;
    out.message = cpu.stop_message();
  } else if (cpu.exit_code().value_or(0) != 0) {
    out.exit_status = 1;
    out.message = fmt::format("the firmware ({}) returned {} from main", firmware_.name(), *cpu.exit_code());
  }
  return out;
}

void CpuSystem::fill_stats(output::RunStats& stats) const {
  const CpuStats& s = cpu_->stats();
  const std::uint64_t accesses = s.reads + s.writes;
  const std::uint64_t bus_cycles = accesses * cpu_->options().bus_cycles_per_access;
  nlohmann::json j;
  j["isa"] = config::isa_name(firmware_.isa);
  j["firmware"] = firmware_.name();
  if (parts_->iss) {
    const std::uint64_t n = parts_->iss->instructions();
    j["instructions"] = n;
    j["cycles"] = static_cast<std::uint64_t>(std::llround(static_cast<double>(n) * cfg_.platform.cpu.cpi)) + bus_cycles;
  } else {
    j["instructions"] = 0;  // host code is not counted
    j["cycles"] = bus_cycles;
  }
  j["bus_wait_ns"] = s.bus_wait_time.to_seconds() * 1e9;
  j["irq_wait_ns"] = s.irq_wait_time.to_seconds() * 1e9;
  j["exit_code"] = cpu_->exit_code().value_or(0);  // 0 also for a cut run: "stopped" says so
  j["reads"] = s.reads;
  j["writes"] = s.writes;
  j["bus_errors"] = s.bus_errors;
  j["irq_waits"] = s.irq_waits;
  j["syncs"] = s.syncs;
  stats.extra["cpu"] = j;
  if (cpu_->stopped()) {
    stats.extra["stopped"] = stop_reason_name(cpu_->stop_reason());
    stats.extra["stop_message"] = cpu_->stop_message();
  }
  if (firmware_.user()) {
    stats.extra["elaborate"] = "all";
    stats.extra["elaborate_why"] = "the firmware is the user's (" + firmware_.path +
                                   "): it may draw what the config's scene does not describe";
    stats.extra["units_left_out"] = nlohmann::json::array();
  }
}

}  // namespace gfx::cpu
