// SPDX-License-Identifier: Apache-2.0
// The ZBT SRAM with its controller as a SystemC module: storage + arbiter
// behind one C++ function per port (not TLM sockets), timed by the ZBT clock.
//
// Every port call takes the time `at` the requester issues it (its local
// time: sc_time_stamp() plus its quantum-keeper offset in lt) and returns the
// time the last access completes. The caller decides what to do with it: at
// fidelity lt it adds (returned - at) to its local time, at fidelity at it
// waits until the returned time. Data moves at the call (writes land in the
// storage, reads return the storage as it is now).
//
// Timing: `at` maps to the first ZBT clock edge at or after it (cycle
// ceil(at / period)); cycle c occupies [c, c + 1) periods. A write completes
// at the end of its cycle, a read `read_latency_cycles` after its cycle
// starts (2: the pipelined ZBT's address-to-data delay).
#pragma once

#include <systemc>

#include <array>
#include <cstddef>
#include <cstdint>

#include "gfx/zbt/zbt_arbiter.h"
#include "gfx/zbt/zbt_storage.h"
#include "gfx/zbt/zbt_word.h"

namespace gfx::zbt {

struct ZbtConfig {
  std::size_t words = ZbtStorage::kDefaultWords;  // ip.zbt.words
  std::size_t page_words = ZbtStorage::kDefaultPageWords;
  sc_core::sc_time clock_period = sc_core::sc_time(10, sc_core::SC_NS);  // from platform.clocks.zbt_mhz
  unsigned read_latency_cycles = 2;
  unsigned write_latency_cycles = 1;
  ArbiterConfig arbiter{};
};

// stats.json `zbt {reads, writes, conflict_cycles}`, with the detail behind it.
struct ZbtStats {
  std::uint64_t reads = 0;
  std::uint64_t writes = 0;
  std::uint64_t conflict_cycles = 0;
  std::array<PortStats, kPortCount> ports{};
  std::size_t pages_allocated = 0;
  std::uint64_t out_of_range_reads = 0;
  std::uint64_t out_of_range_writes = 0;
};

class Zbt : public sc_core::sc_module {
 public:
  Zbt(sc_core::sc_module_name name, const ZbtConfig& config = {});

  // Word writes with byte lanes (rasterizer, CPU window).
  sc_core::sc_time write(Port p, const ZbtWrite* w, std::size_t n, sc_core::sc_time at);
  // Pixel writes (two lanes each): pixel i goes to word i / 2.
  sc_core::sc_time write_pixels(Port p, const PixelWrite* px, std::size_t n, sc_core::sc_time at);
  // n consecutive words from addr into out.
  sc_core::sc_time read_words(Port p, std::uint64_t addr, std::size_t n, std::uint64_t* out,
                              sc_core::sc_time at);
  // The rasterizer's frame clear: `words` full-word writes of background_word
  // from first_word on, as one burst on the clear port.
  sc_core::sc_time clear(std::uint64_t background_word, std::size_t words, sc_core::sc_time at,
                         std::uint64_t first_word = 0);
  // The CPU's window onto the ZBT (the thesis's MicroBlaze port).
  sc_core::sc_time cpu_write(std::uint64_t addr, std::uint64_t data, unsigned lanes,
                             sc_core::sc_time at);
  sc_core::sc_time cpu_read(std::uint64_t addr, std::uint64_t& data, sc_core::sc_time at);

  // Books n access slots without moving data, for a port that reserves its
  // cycles ahead (the DVI) and moves the data later through storage().
  // cycles (if not null) receives the n granted cycles. Returns the
  // completion time of the last access.
  sc_core::sc_time reserve(Port p, Access a, std::size_t n, sc_core::sc_time at,
                           std::uint64_t* cycles = nullptr);

  // Cycle/time arithmetic of the ZBT clock.
  std::uint64_t cycle_at(const sc_core::sc_time& t) const;  // first edge at or after t
  sc_core::sc_time cycle_start(std::uint64_t cycle) const;
  sc_core::sc_time completion(std::uint64_t cycle, Access a) const;
  const sc_core::sc_time& clock_period() const { return config_.clock_period; }

  ZbtStorage& storage() { return storage_; }
  const ZbtStorage& storage() const { return storage_; }
  ZbtArbiter& arbiter() { return arbiter_; }
  const ZbtArbiter& arbiter() const { return arbiter_; }
  const ZbtConfig& config() const { return config_; }
  ZbtStats stats() const;

 private:
  ZbtConfig config_;
  ZbtStorage storage_;
  ZbtArbiter arbiter_;
  sc_core::sc_time::value_type period_ = 1;
};

}  // namespace gfx::zbt
