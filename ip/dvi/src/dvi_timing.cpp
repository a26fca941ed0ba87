// SPDX-License-Identifier: Apache-2.0
// DVI/VGA scan timing arithmetic (see dvi_timing.h).
#include "gfx/dvi/dvi_timing.h"

#include <stdexcept>

namespace gfx::dvi {

DviTiming::DviTiming(const DviTimingConfig& config) : c_(config) {
  if (c_.h_active == 0 || c_.v_active == 0 || c_.source_width == 0 || c_.source_height == 0 ||
      c_.pixel_clock_hz == 0) {
    throw std::invalid_argument("DVI timing: active size, source size and pixel clock must be > 0");
  }
  if (c_.h_active % c_.source_width != 0 || c_.v_active % c_.source_height != 0) {
    throw std::invalid_argument("DVI timing: the active area must be a whole multiple of the frame-buffer size");
  }
  if (c_.source_width % 2 != 0) {
    throw std::invalid_argument("DVI timing: the frame-buffer width must be even (two pixels a ZBT word)");
  }
}

std::uint64_t DviTiming::picoseconds(std::uint64_t ticks) const {
  const unsigned __int128 hz = c_.pixel_clock_hz;
  const unsigned __int128 scaled = static_cast<unsigned __int128>(ticks) * 1'000'000'000'000u;
  return static_cast<std::uint64_t>((scaled + hz / 2) / hz);
}

}  // namespace gfx::dvi
