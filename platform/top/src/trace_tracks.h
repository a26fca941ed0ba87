// SPDX-License-Identifier: Apache-2.0
// The tracks of `vp run --trace` beside the stages': the CPU's bus accesses
// (and the time each waited, e.g. for pix_ready) on track "cpu", and the
// ZBT's grants on one track a port ("zbt rasterizer", "zbt clear", "zbt
// dvi", "zbt cpu"), adjacent grants of a port joined into one slice with the
// number of accesses and the conflict cycles they waited.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include <systemc>

#include "gfx/pipeline/trace_recorder.h"
#include "gfx/register_bank/register_bank.h"
#include "gfx/zbt/zbt.h"

namespace gfx::top {

inline double to_us(const sc_core::sc_time& t) { return t.to_seconds() * 1e6; }

class CpuTrack {
 public:
  // access_time: what one bus access takes when nothing makes it wait.
  CpuTrack(pipeline::TraceRecorder& r, const sc_core::sc_time& access_time)
      : r_(r), tid_(r.add_track("cpu")), access_us_(to_us(access_time)) {}

  // At the end of the access (the bank's observer): from its issue until now
  // it waited; then the bus takes access_time.
  void access(const register_bank::AccessRecord& a) {
    const double issued = to_us(a.time), now = to_us(sc_core::sc_time_stamp());
    if (now > issued) r_.slice(tid_, "stall", "bus access waits", issued, now - issued);
    r_.slice(tid_, a.write ? "bus write" : "bus read", a.name, std::max(now, issued), access_us_);
  }

 private:
  pipeline::TraceRecorder& r_;
  int tid_;
  double access_us_;
};

class ZbtTracks {
 public:
  ZbtTracks(pipeline::TraceRecorder& r, const sc_core::sc_time& period) : r_(r), period_us_(to_us(period)) {
    for (zbt::Port p : zbt::kAllPorts) tids_[index(p)] = r.add_track(std::string("zbt ") + zbt::to_string(p));
  }
  ~ZbtTracks() { flush(); }

  void grant(zbt::Port p, zbt::Access a, std::uint64_t asked, std::uint64_t last, std::uint64_t n) {
    Pending& s = pending_[index(p)];
    const std::uint64_t conflict = last - asked - (n - 1);
    if (s.n > 0 && s.access == a && asked == s.last + 1) {
      s.last = last;
      s.n += n;
      s.conflict += conflict;
      return;
    }
    emit(p);
    s = Pending{a, asked, last, n, conflict};
  }
  void flush() {
    for (zbt::Port p : zbt::kAllPorts) emit(p);
  }

 private:
  struct Pending {
    zbt::Access access = zbt::Access::read;
    std::uint64_t first = 0, last = 0, n = 0, conflict = 0;
  };
  static std::size_t index(zbt::Port p) { return static_cast<std::size_t>(p); }
  void emit(zbt::Port p) {
    Pending& s = pending_[index(p)];
    if (s.n == 0) return;
    r_.slice(tids_[index(p)], s.conflict ? "zbt conflict" : "zbt", s.access == zbt::Access::read ? "read" : "write",
             static_cast<double>(s.first) * period_us_, static_cast<double>(s.last + 1 - s.first) * period_us_, s.n,
             "conflict_cycles", s.conflict);
    s.n = 0;
  }

  pipeline::TraceRecorder& r_;
  double period_us_;
  std::array<int, zbt::kPortCount> tids_{};
  std::array<Pending, zbt::kPortCount> pending_{};
};

}  // namespace gfx::top
