// SPDX-License-Identifier: Apache-2.0
// RegisterBank's ZBT window: ZBT_DATA reads and writes one ZBT word at
// ZBT_ADDR and advances it, or refuses an address beyond the window.
#include <algorithm>

#include <fmt/format.h>

#include "gfx/register_bank/register_bank.h"

namespace gfx::register_bank {

std::uint32_t RegisterBank::zbt_window_words() const {
  return std::min<std::uint32_t>(port_.zbt_words(), GFX3D_ZBT_ADDR_MASK + 1u);
}

std::uint32_t RegisterBank::read_zbt_data(sc_core::sc_time& delay) {
  const std::uint32_t addr = zbt_addr.value;
  if (addr >= zbt_window_words()) {
    ++stats_.zbt_range_errors;
    misuse(zbt_data, false, 0, GFX3D_ERR_ZBT_RANGE,
           fmt::format("ZBT_ADDR = 0x{:08x} is beyond the {} words of the ZBT window: reads 0, "
                       "ZBT_ADDR stays",
                       addr, zbt_window_words()));
    zbt_data.value = 0;
    zbt_rdata_hi.value = 0;
    return 0;
  }
  const std::uint64_t word = port_.zbt_read(addr, delay);
  zbt_data.value = static_cast<std::uint32_t>(word);
  zbt_rdata_hi.value = static_cast<std::uint32_t>(word >> 32) & GFX3D_ZBT_HI_MASK;
  zbt_addr.value = addr + 1;
  return zbt_data.value;
}

void RegisterBank::write_zbt_data(std::uint32_t low, sc_core::sc_time& delay) {
  const std::uint32_t addr = zbt_addr.value;
  zbt_data.value = low;
  if (addr >= zbt_window_words()) {
    ++stats_.zbt_range_errors;
    misuse(zbt_data, true, low, GFX3D_ERR_ZBT_RANGE,
           fmt::format("ZBT_ADDR = 0x{:08x} is beyond the {} words of the ZBT window: dropped, "
                       "ZBT_ADDR stays",
                       addr, zbt_window_words()));
    return;
  }
  const std::uint64_t word = (std::uint64_t{zbt_wdata_hi.value} << 32) | low;
  port_.zbt_write(addr, word, zbt_lanes.value, delay);
  zbt_addr.value = addr + 1;
}

}  // namespace gfx::register_bank
