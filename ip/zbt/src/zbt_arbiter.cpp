// SPDX-License-Identifier: Apache-2.0
// ZBT port arbiter on a sliding-window calendar of booked cycles (see
// zbt_arbiter.h for the priority rule and out-of-order behaviour).
#include "gfx/zbt/zbt_arbiter.h"

#include <algorithm>
#include <stdexcept>

namespace gfx::zbt {

namespace {

int popcount(std::uint64_t x) { return __builtin_popcountll(x); }
int lowest_bit(std::uint64_t x) { return __builtin_ctzll(x); }
int highest_bit(std::uint64_t x) { return 63 - __builtin_clzll(x); }

// The lowest n set bits of x (n < popcount(x)).
std::uint64_t lowest_bits(std::uint64_t x, std::uint64_t n) {
  std::uint64_t picked = 0;
  for (std::uint64_t k = 0; k < n; ++k) {
    const std::uint64_t low = x & (~x + 1);
    picked |= low;
    x ^= low;
  }
  return picked;
}

}  // namespace

const char* to_string(Port p) {
  switch (p) {
    case Port::dvi: return "dvi";
    case Port::cpu: return "cpu";
    case Port::rasterizer: return "rasterizer";
    case Port::clear: return "clear";
  }
  return "?";
}

ZbtArbiter::ZbtArbiter(const ArbiterConfig& config) : config_(config) {
  if (config_.history_cycles < 64) throw std::invalid_argument("ZBT arbiter history must be >= 64 cycles");
  rank_.fill(-1);
  for (std::size_t r = 0; r < kPortCount; ++r) {
    const auto p = static_cast<std::size_t>(config_.priority[r]);
    if (p >= kPortCount || rank_[p] != -1) {
      throw std::invalid_argument("ZBT arbiter priority must name each port once");
    }
    rank_[p] = static_cast<int>(r);
  }
}

bool ZbtArbiter::booked(std::uint64_t cycle) const {
  if (cycle < window_begin()) return true;
  const std::uint64_t w = cycle / 64 - base_word_;
  if (w >= bits_.size()) return false;
  return (bits_[w] >> (cycle % 64)) & 1u;
}

std::uint64_t ZbtArbiter::first_free(std::uint64_t cycle) const {
  cycle = std::max(cycle, window_begin());
  std::uint64_t w = cycle / 64 - base_word_;
  if (w >= bits_.size()) return cycle;
  const std::uint64_t word = bits_[w] | ((std::uint64_t{1} << (cycle % 64)) - 1);
  if (word != ~std::uint64_t{0}) return cycle - cycle % 64 + static_cast<std::uint64_t>(lowest_bit(~word));
  // Skip fully booked words through the summary, 64 words at a time.
  ++w;
  std::uint64_t f = w / 64;
  if (f >= full_.size()) return (base_word_ + w) * 64;
  std::uint64_t summary = full_[f] | ((std::uint64_t{1} << (w % 64)) - 1);
  while (summary == ~std::uint64_t{0}) {
    if (++f >= full_.size()) return (base_word_ + f * 64) * 64;
    summary = full_[f];
  }
  w = f * 64 + static_cast<std::uint64_t>(lowest_bit(~summary));
  if (w >= bits_.size()) return (base_word_ + w) * 64;
  return (base_word_ + w) * 64 + static_cast<std::uint64_t>(lowest_bit(~bits_[w]));
}

std::uint64_t ZbtArbiter::booked_count(std::uint64_t begin, std::uint64_t end) const {
  if (end <= begin) return 0;
  std::uint64_t n = 0;
  if (begin < window_begin()) {
    n += std::min(end, window_begin()) - begin;
    begin = window_begin();
  }
  const std::uint64_t stored_end = std::min(end, (base_word_ + bits_.size()) * 64);
  for (std::uint64_t c = begin; c < stored_end;) {
    const std::uint64_t w = c / 64 - base_word_;
    const unsigned lo = c % 64;
    const std::uint64_t hi = std::min<std::uint64_t>(64, stored_end - (c - lo));
    std::uint64_t mask = ~std::uint64_t{0} << lo;
    if (hi < 64) mask &= (std::uint64_t{1} << hi) - 1;
    n += static_cast<std::uint64_t>(popcount(bits_[w] & mask));
    c += hi - lo;
  }
  return n;
}

void ZbtArbiter::slide_or_grow(std::uint64_t cycle) {
  const std::uint64_t h = config_.history_cycles;
  if (cycle >= slide_at()) {
    // Slide: keep h cycles behind the new latest booking; older ones are
    // forgotten (and count as booked from now on). The base moves in steps
    // of 64 words so that the summary of full words stays aligned.
    const std::uint64_t new_base = (cycle - h) / 4096 * 64;
    const std::uint64_t drop = new_base - base_word_;
    if (drop >= bits_.size()) {
      bits_.clear();
      full_.clear();
    } else {
      bits_.erase(bits_.begin(), bits_.begin() + static_cast<std::ptrdiff_t>(drop));
      full_.erase(full_.begin(), full_.begin() + static_cast<std::ptrdiff_t>(drop / 64));
    }
    base_word_ = new_base;
  }
  const std::uint64_t w = cycle / 64 - base_word_;
  if (w >= bits_.size()) {
    // Grow by whole summary words' worth (64 x 64 cycles at least), not one
    // word per call: the rasterizer's lines each reach a new calendar word.
    // Words past the latest booking are free whether stored or not, so the
    // size is invisible to every query.
    bits_.resize(std::max<std::size_t>((w / kGrowWords + 1) * kGrowWords, bits_.size()), 0);
    full_.resize(bits_.size() / 64, 0);
  }
}

void ZbtArbiter::book_bits(std::uint64_t w, std::uint64_t mask) {
  bits_[w] |= mask;
  if (bits_[w] == ~std::uint64_t{0}) full_[w / 64] |= std::uint64_t{1} << (w % 64);
}

// Books the first n free cycles >= cycle, in order; returns the last.
std::uint64_t ZbtArbiter::take(std::uint64_t cycle, std::uint64_t n, std::uint64_t* cycles) {
  // At or after the horizon every cycle is free, so the burst gets exactly
  // cycle .. cycle + n - 1; when none of them would slide the window, the
  // loop below would only book them word by word: do that directly.
  const std::uint64_t end = cycle + n;  // n >= 1
  if (cycle >= horizon_ && cycle >= window_begin() && end <= slide_at()) {
    make_room(end - 1);
    for (std::uint64_t c = cycle; c < end;) {
      const unsigned lo = c % 64;
      const std::uint64_t k = std::min<std::uint64_t>(64 - lo, end - c);
      book_bits(c / 64 - base_word_, (k == 64 ? ~std::uint64_t{0} : ((std::uint64_t{1} << k) - 1)) << lo);
      c += k;
    }
    if (cycles)
      for (std::uint64_t c = cycle; c < end; ++c) *cycles++ = c;
    horizon_ = end;
    return end - 1;
  }
  std::uint64_t last = cycle;
  while (n > 0) {
    cycle = first_free(cycle);
    make_room(cycle);
    const std::uint64_t w = cycle / 64 - base_word_;
    const unsigned lo = cycle % 64;
    // The common case: the rest of the burst fits this word from `cycle` on
    // and all of it is free, so it is those cycles, without counting bits.
    const std::uint64_t run =
        n <= 64 - lo ? (n == 64 ? ~std::uint64_t{0} : ((std::uint64_t{1} << n) - 1) << lo) : 0;
    std::uint64_t picked = run;
    if (run == 0 || (bits_[w] & run) != 0) {
      const std::uint64_t free = ~bits_[w] & (~std::uint64_t{0} << lo);
      picked = static_cast<std::uint64_t>(popcount(free)) > n ? lowest_bits(free, n) : free;
    }
    book_bits(w, picked);
    const std::uint64_t word_cycle = (base_word_ + w) * 64;
    if (cycles) {
      for (std::uint64_t x = picked; x != 0; x &= x - 1) {
        *cycles++ = word_cycle + static_cast<std::uint64_t>(lowest_bit(x));
      }
    }
    n -= picked == run ? n : static_cast<std::uint64_t>(popcount(picked));
    last = word_cycle + static_cast<std::uint64_t>(highest_bit(picked));
    cycle = last + 1;
  }
  horizon_ = std::max(horizon_, last + 1);
  return last;
}

void ZbtArbiter::count(Port p, Access a, std::uint64_t n, std::uint64_t conflict, bool late) {
  PortStats& s = stats_[static_cast<std::size_t>(p)];
  (a == Access::read ? s.reads : s.writes) += n;
  s.conflict_cycles += conflict;
  if (late) ++s.late_requests;
}

std::uint64_t ZbtArbiter::grant(Port p, std::uint64_t requested_cycle, Access a) {
  const bool late = requested_cycle < window_begin();
  const std::uint64_t granted = take(requested_cycle, 1, nullptr);
  count(p, a, 1, granted - requested_cycle, late);
  if (observer_) observer_(p, a, requested_cycle, granted, 1);
  return granted;
}

std::uint64_t ZbtArbiter::grant_burst(Port p, std::uint64_t requested_cycle, std::uint64_t n,
                                      Access a, std::uint64_t* cycles) {
  if (n == 0) return requested_cycle;
  const bool late = requested_cycle < window_begin();
  const std::uint64_t last = take(requested_cycle, n, cycles);
  count(p, a, n, last - requested_cycle - (n - 1), late);
  if (observer_) observer_(p, a, requested_cycle, last, n);
  return last;
}

std::vector<ArbiterGrant> ZbtArbiter::arbitrate(const std::vector<ArbiterRequest>& requests) {
  std::vector<ArbiterGrant> grants(requests.size());
  // Per port: its requests in the order given, the one being served, how
  // many of its accesses remain, and the cycle from which it may go.
  struct PortQueue {
    std::vector<std::size_t> items;
    std::size_t head = 0;
    std::uint64_t remaining = 0;
    std::uint64_t ready = 0;   // earliest cycle the head access may take
    std::uint64_t asked = 0;   // the cycle it asked for (conflicts count from here)
    std::uint64_t previous = 0;
    bool served_before = false;
  };
  std::array<PortQueue, kPortCount> q;
  for (std::size_t i = 0; i < requests.size(); ++i) {
    q[static_cast<std::size_t>(requests[i].port)].items.push_back(i);
  }
  // Moves a port to its next request with accesses to make; zero-count
  // requests are granted at their requested cycle and book nothing.
  auto load = [&](PortQueue& pq) {
    while (pq.head < pq.items.size()) {
      const ArbiterRequest& r = requests[pq.items[pq.head]];
      if (r.count > 0) {
        pq.remaining = r.count;
        pq.asked = r.cycle;
        pq.ready = pq.served_before ? std::max(r.cycle, pq.previous + 1) : r.cycle;
        if (r.cycle < window_begin()) ++stats_[static_cast<std::size_t>(r.port)].late_requests;
        return;
      }
      grants[pq.items[pq.head]] = ArbiterGrant{r.cycle, r.cycle};
      ++pq.head;
    }
    pq.remaining = 0;
  };
  for (auto& pq : q) load(pq);

  auto active = [&](const PortQueue& pq) { return pq.remaining > 0; };
  std::uint64_t cycle = ~std::uint64_t{0};
  for (const auto& pq : q) {
    if (active(pq)) cycle = std::min(cycle, pq.ready);
  }
  for (;;) {
    bool any = false;
    std::uint64_t next_ready = ~std::uint64_t{0};
    for (const auto& pq : q) {
      if (active(pq)) {
        any = true;
        next_ready = std::min(next_ready, pq.ready);
      }
    }
    if (!any) break;
    cycle = first_free(std::max(cycle, next_ready));
    PortQueue* winner = nullptr;
    for (Port p : config_.priority) {
      PortQueue& pq = q[static_cast<std::size_t>(p)];
      if (active(pq) && pq.ready <= cycle) {
        winner = &pq;
        break;
      }
    }
    if (!winner) continue;  // cannot happen: next_ready <= cycle
    make_room(cycle);
    book_bits(cycle / 64 - base_word_, std::uint64_t{1} << (cycle % 64));
    horizon_ = std::max(horizon_, cycle + 1);

    const std::size_t index = winner->items[winner->head];
    const ArbiterRequest& r = requests[index];
    count(r.port, r.access, 1, cycle - winner->asked, false);
    if (winner->remaining == r.count) grants[index].first = cycle;
    winner->previous = cycle;
    winner->served_before = true;
    if (--winner->remaining == 0) {
      grants[index].last = cycle;
      ++winner->head;
      load(*winner);
    } else {
      winner->ready = winner->asked = cycle + 1;
    }
    ++cycle;
  }
  if (observer_)
    for (std::size_t i = 0; i < requests.size(); ++i)
      if (requests[i].count > 0)
        observer_(requests[i].port, requests[i].access, requests[i].cycle, grants[i].last, requests[i].count);
  return grants;
}

PortStats ZbtArbiter::total() const {
  PortStats t;
  for (const auto& s : stats_) t += s;
  return t;
}

}  // namespace gfx::zbt
