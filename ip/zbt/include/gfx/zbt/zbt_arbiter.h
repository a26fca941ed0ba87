// SPDX-License-Identifier: Apache-2.0
// The ZBT controller's arbiter: one access per ZBT clock, shared by four
// ports (DVI scan-out reads, CPU window reads/writes, rasterizer pixel
// writes, the rasterizer's frame clear). Plain C++, in ZBT cycles.
//
// Bookings live in a calendar (a sliding-window bitset, one bit per ZBT
// cycle), so requests may arrive in any time order, as they do under
// temporal decoupling: each access gets the first free cycle at or after the
// cycle it asks for, a cycle is never given twice, and a booking is final
// (the requester has already accounted its time, so it is never taken back).
//
// The priority rule (default DVI > CPU > rasterizer > clear):
//  - arbitrate(): requests presented together are arbitrated exactly as the
//    hardware does it: at each free cycle the highest-priority port with a
//    request pending (requested cycle reached) gets the cycle; each port's
//    requests are served in order. This is the per-clock rule.
//  - grant()/grant_burst(): requests arrive one at a time, so contention is
//    first booked, first served. Priority then comes from booking ahead: the
//    DVI's reads are known in advance (they follow the display timing), so
//    its controller books them before competitors ask for those cycles (by
//    default a frame ahead), and later requests flow around them. A
//    higher-priority request that arrives after a lower-priority one has
//    booked its cycle (out-of-order arrival beyond the look-ahead) is pushed
//    to the next free cycle: priority degrades to arrival order there, and
//    the delay shows up as conflict cycles (and, for the DVI, underruns).
//
// Conflict cycles of an access = granted cycle - requested cycle; a burst's
// access k asks for the cycle after access k-1's grant, so a burst of n
// accesses costs (last - requested - (n - 1)) conflict cycles.
//
// The calendar keeps at least `history_cycles` behind the latest booking.
// Cycles older than the window are treated as booked: a request for one
// (arriving that late) is granted from the window start and counted in
// late_requests, so even then no cycle is given twice.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace gfx::zbt {

enum class Port : std::uint8_t { dvi = 0, cpu = 1, rasterizer = 2, clear = 3 };
constexpr std::size_t kPortCount = 4;
constexpr std::array<Port, kPortCount> kAllPorts = {Port::dvi, Port::cpu, Port::rasterizer,
                                                   Port::clear};
const char* to_string(Port p);

enum class Access : std::uint8_t { read, write };

struct PortStats {
  std::uint64_t reads = 0;
  std::uint64_t writes = 0;
  std::uint64_t conflict_cycles = 0;
  std::uint64_t late_requests = 0;  // asked for a cycle older than the calendar window
  std::uint64_t accesses() const { return reads + writes; }
  PortStats& operator+=(const PortStats& o) {
    reads += o.reads;
    writes += o.writes;
    conflict_cycles += o.conflict_cycles;
    late_requests += o.late_requests;
    return *this;
  }
};

struct ArbiterConfig {
  std::uint64_t history_cycles = std::uint64_t{1} << 24;
  // Highest priority first; must name each port once.
  std::array<Port, kPortCount> priority = {Port::dvi, Port::cpu, Port::rasterizer, Port::clear};
};

// A request for arbitrate(): `count` consecutive accesses from `cycle` on.
struct ArbiterRequest {
  Port port = Port::cpu;
  Access access = Access::read;
  std::uint64_t cycle = 0;
  std::uint64_t count = 1;
};
struct ArbiterGrant {
  std::uint64_t first = 0;  // cycle of the first access
  std::uint64_t last = 0;   // cycle of the last access
};

class ZbtArbiter {
 public:
  explicit ZbtArbiter(const ArbiterConfig& config = {});

  // Books the first free cycle >= requested_cycle; returns it.
  std::uint64_t grant(Port p, std::uint64_t requested_cycle, Access a);
  // Books n accesses in order (each the first free cycle after the previous
  // one); returns the last one's cycle (requested_cycle when n == 0). When
  // cycles is not null it receives the n granted cycles.
  std::uint64_t grant_burst(Port p, std::uint64_t requested_cycle, std::uint64_t n, Access a,
                            std::uint64_t* cycles = nullptr);
  // Exact per-cycle priority arbitration of requests pending together (see
  // above); one grant per request, in the order given.
  std::vector<ArbiterGrant> arbitrate(const std::vector<ArbiterRequest>& requests);

  // Told of every grant (vp run --trace): the port, the access, the cycle it
  // asked for, the cycle its last access got, how many accesses. Unset: no
  // cost.
  using GrantObserver = std::function<void(Port, Access, std::uint64_t asked, std::uint64_t last, std::uint64_t n)>;
  void set_grant_observer(GrantObserver o) { observer_ = std::move(o); }

  bool booked(std::uint64_t cycle) const;
  std::uint64_t first_free(std::uint64_t cycle) const;
  // Booked cycles in [begin, end) (utilisation); cycles older than the
  // window count as booked.
  std::uint64_t booked_count(std::uint64_t begin, std::uint64_t end) const;
  std::uint64_t window_begin() const { return base_word_ * 64; }  // older cycles count as booked
  std::uint64_t horizon() const { return horizon_; }               // one past the latest booking

  int rank(Port p) const { return rank_[static_cast<std::size_t>(p)]; }  // 0 = highest
  const ArbiterConfig& config() const { return config_; }
  const PortStats& stats(Port p) const { return stats_[static_cast<std::size_t>(p)]; }
  PortStats total() const;
  std::uint64_t reads() const { return total().reads; }
  std::uint64_t writes() const { return total().writes; }
  std::uint64_t conflict_cycles() const { return total().conflict_cycles; }

 private:
  std::uint64_t take(std::uint64_t cycle, std::uint64_t n, std::uint64_t* cycles);
  // Makes cycle's calendar word exist (sliding the window first when cycle
  // is far enough ahead of it).
  void make_room(std::uint64_t cycle) {
    if (cycle >= slide_at() || cycle / 64 - base_word_ >= bits_.size()) slide_or_grow(cycle);
  }
  void slide_or_grow(std::uint64_t cycle);
  // make_room(cycle) slides the window for cycles from here on.
  std::uint64_t slide_at() const { return window_begin() + 2 * config_.history_cycles + 4096; }
  void book_bits(std::uint64_t w, std::uint64_t mask);
  void count(Port p, Access a, std::uint64_t n, std::uint64_t conflict, bool late);

  static constexpr std::size_t kGrowWords = 4096;  // calendar growth step, a multiple of 64 words

  ArbiterConfig config_;
  std::array<int, kPortCount> rank_{};
  std::array<PortStats, kPortCount> stats_{};
  std::vector<std::uint64_t> bits_;  // bit c % 64 of bits_[c / 64 - base_word_]: cycle c booked
  std::vector<std::uint64_t> full_;  // bit w % 64 of full_[w / 64]: bits_[w] fully booked
  std::uint64_t base_word_ = 0;      // a multiple of 64, so full_ stays aligned
  std::uint64_t horizon_ = 0;
  GrantObserver observer_;
};

}  // namespace gfx::zbt
