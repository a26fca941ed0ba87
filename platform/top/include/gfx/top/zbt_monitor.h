// SPDX-License-Identifier: Apache-2.0
// Fidelity cycle: the ZBT clock domain's view of the arbiter, cycle by
// cycle. Each ZBT cycle is either granted to a port (booked in the
// arbiter's calendar) or free; the monitor counts the granted cycles and
// holds, for the VCD, whether the current cycle is granted and each port's
// accesses so far.
//
// Why the calendar is exact here: the arbiter grants in the order requests
// reach it. At cycle level they reach it in cycle order or ahead of time by
// a port whose requests are fixed in advance: the DVI books its row reads
// a frame ahead (it has the highest priority, so cycle-by-cycle arbitration
// would give it the same cycles); the rasterizer books a line's pixel
// writes when it accepts the line and the frame clear when it accepts the
// frame start, one after the other (the same unit, never both at once);
// the CPU port books at its bus access. So a cycle booked by the
// rasterizer is one no higher-priority port had asked for when it was
// booked; the one case the calendar would get wrong (a CPU ZBT-window
// access during a line, which the hardware would serve first) does not
// occur in draw_scene, which never uses the window.
#pragma once

#include <array>
#include <cstdint>

#include "gfx/pipeline/cycle_scheduler.h"
#include "gfx/zbt/zbt_arbiter.h"

namespace gfx::top {

class ZbtMonitor final : public pipeline::Clocked {
 public:
  // The calendar keeps 2^24 cycles of history; accounting in bulk stays well inside it.
  static constexpr std::uint64_t kHeartbeatCycles = std::uint64_t{1} << 22;

  ZbtMonitor(std::uint64_t period, const zbt::ZbtArbiter& arbiter) : Clocked("zbt", period), arbiter_(arbiter) {}

  std::uint64_t busy_cycles() const { return busy_cycles_; }
  // For sc_trace.
  const bool& granted() const { return granted_; }
  const std::array<std::uint64_t, zbt::kPortCount>& accesses() const { return accesses_; }

 protected:
  std::uint64_t tick(std::uint64_t n) override {
    granted_ = arbiter_.booked(n);
    if (granted_) ++busy_cycles_;
    for (zbt::Port p : zbt::kAllPorts)
      accesses_[static_cast<std::size_t>(p)] = arbiter_.stats(p).accesses();
    return n + kHeartbeatCycles;
  }
  void idle(std::uint64_t from, std::uint64_t to) override { busy_cycles_ += arbiter_.booked_count(from, to); }

 private:
  const zbt::ZbtArbiter& arbiter_;
  std::uint64_t busy_cycles_ = 0;
  bool granted_ = false;
  std::array<std::uint64_t, zbt::kPortCount> accesses_{};
};

}  // namespace gfx::top
