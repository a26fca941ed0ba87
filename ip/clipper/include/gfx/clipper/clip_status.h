// SPDX-License-Identifier: Apache-2.0
// What the clipper did with a line, and the stable names of those outcomes
// (they are the keys of stats.json "lines_rejected_by_reason").
#pragma once

#include <array>
#include <string_view>

namespace gfx::clipper {

enum class ClipStatus {
  accepted,               // trivially accepted: both outcodes 0, returned unchanged
  clipped,                // partly inside: returned clipped onto the volume
  rejected_outside,       // trivially rejected: the outcodes share a bit
  rejected_non_finite,    // a coordinate (x, y, z or w) is NaN or infinite
  rejected_clipped_away,  // rejected after clipping: the line passes outside
                          // the volume (e.g. beside an edge or corner)
  rejected_overflow,      // an intersection overflowed the number format
                          // (coordinate differences beyond its range)
};

inline constexpr std::array<ClipStatus, 6> kAllClipStatuses = {
    ClipStatus::accepted,           ClipStatus::clipped,
    ClipStatus::rejected_outside,   ClipStatus::rejected_non_finite,
    ClipStatus::rejected_clipped_away, ClipStatus::rejected_overflow};

constexpr bool is_drawn(ClipStatus s) { return s == ClipStatus::accepted || s == ClipStatus::clipped; }

// The enumerator's own name: "accepted", "clipped", "rejected_outside", ...
constexpr std::string_view reason_name(ClipStatus s) {
  switch (s) {
    case ClipStatus::accepted: return "accepted";
    case ClipStatus::clipped: return "clipped";
    case ClipStatus::rejected_outside: return "rejected_outside";
    case ClipStatus::rejected_non_finite: return "rejected_non_finite";
    case ClipStatus::rejected_clipped_away: return "rejected_clipped_away";
    case ClipStatus::rejected_overflow: return "rejected_overflow";
  }
  return "unknown";
}

}  // namespace gfx::clipper
