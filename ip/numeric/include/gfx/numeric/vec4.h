// SPDX-License-Identifier: Apache-2.0
// A homogeneous vertex (x, y, z, w) in any number format.
#pragma once

namespace gfx::numeric {

template <class T>
struct Vec4 {
  T x{}, y{}, z{}, w{};
  friend bool operator==(const Vec4& a, const Vec4& b) {
    return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w;
  }
  friend bool operator!=(const Vec4& a, const Vec4& b) { return !(a == b); }
};

}  // namespace gfx::numeric
