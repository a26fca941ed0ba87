// SPDX-License-Identifier: Apache-2.0
#include "gfx/numeric/number_format.h"

#include <cmath>
#include <cstdint>
#include <limits>

namespace gfx::numeric {

namespace detail {

std::int32_t floor_to_int32(double v, FloatFlags& flags) {
  if (std::isnan(v)) {
    ++flags.invalid;
    return 0;
  }
  const double fl = std::floor(v);
  if (fl < -2147483648.0) {
    ++flags.invalid;
    return std::numeric_limits<std::int32_t>::min();
  }
  if (fl > 2147483647.0) {
    ++flags.invalid;
    return std::numeric_limits<std::int32_t>::max();
  }
  return static_cast<std::int32_t>(fl);
}

}  // namespace detail

std::string_view format_name(Format f) {
  switch (f) {
    case Format::float18: return "float18";
    case Format::float32: return "float32";
    case Format::float64: break;
  }
  return "double";
}

bool parse_format(std::string_view s, Format& out) {
  if (s == "float18") out = Format::float18;
  else if (s == "float32") out = Format::float32;
  else if (s == "double") out = Format::float64;
  else return false;
  return true;
}

}  // namespace gfx::numeric
