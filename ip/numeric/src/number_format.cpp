#include "gfx/numeric/number_format.h"

namespace gfx::numeric {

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
