// SPDX-License-Identifier: Apache-2.0
// ZBT SRAM + controller SystemC module (see zbt.h).
#include "gfx/zbt/zbt.h"

#include <stdexcept>

namespace gfx::zbt {

using sc_core::sc_time;

Zbt::Zbt(sc_core::sc_module_name name, const ZbtConfig& config)
    : sc_core::sc_module(name),
      config_(config),
      storage_(config.words, config.page_words),
      arbiter_(config.arbiter),
      period_(config.clock_period.value()) {
  if (period_ == 0) throw std::invalid_argument("ZBT clock period must be > 0");
  if (config.read_latency_cycles == 0 || config.write_latency_cycles == 0) {
    throw std::invalid_argument("ZBT access latency must be >= 1 cycle");
  }
}

std::uint64_t Zbt::cycle_at(const sc_time& t) const { return (t.value() + period_ - 1) / period_; }

sc_time Zbt::cycle_start(std::uint64_t cycle) const { return sc_time::from_value(cycle * period_); }

sc_time Zbt::completion(std::uint64_t cycle, Access a) const {
  const unsigned latency =
      a == Access::read ? config_.read_latency_cycles : config_.write_latency_cycles;
  return cycle_start(cycle + latency);
}

sc_time Zbt::write(Port p, const ZbtWrite* w, std::size_t n, sc_time at) {
  if (n == 0) return at;
  const std::uint64_t last = arbiter_.grant_burst(p, cycle_at(at), n, Access::write);
  for (std::size_t k = 0; k < n; ++k) storage_.write_word(w[k].addr, w[k].data, w[k].lanes);
  return completion(last, Access::write);
}

sc_time Zbt::write_pixels(Port p, const PixelWrite* px, std::size_t n, sc_time at) {
  if (n == 0) return at;
  const std::uint64_t last = arbiter_.grant_burst(p, cycle_at(at), n, Access::write);
  storage_.write_pixels(px, n);
  return completion(last, Access::write);
}

sc_time Zbt::read_words(Port p, std::uint64_t addr, std::size_t n, std::uint64_t* out, sc_time at) {
  if (n == 0) return at;
  const std::uint64_t last = arbiter_.grant_burst(p, cycle_at(at), n, Access::read);
  storage_.read_words(addr, out, n);
  return completion(last, Access::read);
}

sc_time Zbt::clear(std::uint64_t background_word, std::size_t words, sc_time at,
                   std::uint64_t first_word) {
  if (words == 0) return at;
  const std::uint64_t last = arbiter_.grant_burst(Port::clear, cycle_at(at), words, Access::write);
  storage_.fill(first_word, words, background_word);
  return completion(last, Access::write);
}

sc_time Zbt::cpu_write(std::uint64_t addr, std::uint64_t data, unsigned lanes, sc_time at) {
  const std::uint64_t c = arbiter_.grant(Port::cpu, cycle_at(at), Access::write);
  storage_.write_word(addr, data, lanes);
  return completion(c, Access::write);
}

sc_time Zbt::cpu_read(std::uint64_t addr, std::uint64_t& data, sc_time at) {
  const std::uint64_t c = arbiter_.grant(Port::cpu, cycle_at(at), Access::read);
  data = storage_.read_word(addr);
  return completion(c, Access::read);
}

sc_time Zbt::reserve(Port p, Access a, std::size_t n, sc_time at, std::uint64_t* cycles) {
  if (n == 0) return at;
  return completion(arbiter_.grant_burst(p, cycle_at(at), n, a, cycles), a);
}

ZbtStats Zbt::stats() const {
  ZbtStats s;
  const PortStats t = arbiter_.total();
  s.reads = t.reads;
  s.writes = t.writes;
  s.conflict_cycles = t.conflict_cycles;
  for (Port p : kAllPorts) s.ports[static_cast<std::size_t>(p)] = arbiter_.stats(p);
  s.pages_allocated = storage_.pages_allocated();
  s.out_of_range_reads = storage_.out_of_range_reads();
  s.out_of_range_writes = storage_.out_of_range_writes();
  return s;
}

}  // namespace gfx::zbt
