// SPDX-License-Identifier: Apache-2.0
// float18 outcodes on order keys (outcode.h: outcode_float18, and the batch
// form outcodes_of_float18) against the per-comparison outcode that follows
// the tables (outcode_by_compares): the same bits and the same flags, in
// every volume, for every one of the 2^18 encodings in each coordinate
// (zero-exponent encodings, infinities and NaNs of both signs included),
// each against bounds from every class of encoding, and for a million
// seeded vertices whose coordinates lie on, next to and across the planes;
// and a line's two endpoints at once (outcodes_if_finite) likewise.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "gfx/clipper/outcode.h"
#include "test_support.h"

namespace gfx::clipper::test {
namespace {

Float18 bits18(std::uint32_t b) { return Float18::from_bits(b); }

// One of each class, both signs: zero, zero-exponent encodings (read as
// zero), the smallest normals, 1/8, 1 and its neighbours, the largest
// finite, infinity, quiet and signalling NaNs.
const std::vector<Float18>& edge_values() {
  static const std::vector<Float18> v = [] {
    std::vector<Float18> r;
    for (std::uint32_t m : {0x00000u, 0x00001u, 0x00FFFu, 0x01000u, 0x01001u, 0x0C000u, 0x0EFFFu, 0x0F000u, 0x0F001u,
                            0x1EFFFu, 0x1F000u, 0x1F001u, 0x1F800u, 0x1FFFFu})
      for (std::uint32_t s : {0u, Float18::kSignBit}) r.push_back(bits18(m | s));
    return r;
  }();
  return v;
}

const std::vector<ClipVolume<Float18>>& volumes() {
  static const std::vector<ClipVolume<Float18>> all = {
      parallel_volume<Float18>(),
      perspective_volume<Float18>(v<Float18>(-0.125)),
      perspective_volume<Float18>(bits18(0)),                         // the apex
      perspective_volume<Float18>(bits18(Float18::kSignBit | 0x7)),   // -0, a zero-exponent encoding
      perspective_volume<Float18>(bits18(Float18::kCanonicalNaN)),    // not valid, still defined
      homogeneous_volume<Float18>(),
      {Volume::parallel, bits18(Float18::kCanonicalNaN)},             // z_min not used
      {Volume::homogeneous, bits18(Float18::kSignBit | 0x1F001)},     // z_min not used
  };
  return all;
}

struct Mismatch {
  std::uint64_t count = 0;
  std::string first;
};

// outcode() (float18: on order keys) against outcode_by_compares, bits and
// each flag; the first difference is kept for the message.
void check(const Vec4<Float18>& p, const ClipVolume<Float18>& vol, Mismatch& m) {
  FloatFlags want_f, got_f;
  const std::uint8_t want = detail::outcode_by_compares(p, vol, want_f);
  const std::uint8_t got = outcode(p, vol, got_f);
  if (got == want && got_f == want_f) return;
  if (m.count++ == 0) {
    char s[160];
    std::snprintf(s, sizeof s, "(%05x %05x %05x %05x) kind %d z_min %05x: %02x invalid %llu, want %02x invalid %llu",
                  p.x.bits(), p.y.bits(), p.z.bits(), p.w.bits(), static_cast<int>(vol.kind), vol.z_min.bits(), got,
                  static_cast<unsigned long long>(got_f.invalid), want,
                  static_cast<unsigned long long>(want_f.invalid));
    m.first = s;
  }
}

// outcodes_if_finite (float18: both endpoints at once) against the finite
// checks and outcode_by_compares on each endpoint.
void check_line(const Vec4<Float18>& p0, const Vec4<Float18>& p1, const ClipVolume<Float18>& vol, Mismatch& m) {
  const auto finite = [](const Vec4<Float18>& p) {
    return p.x.is_finite() && p.y.is_finite() && p.z.is_finite() && p.w.is_finite();
  };
  FloatFlags want_f, got_f;
  const bool want = finite(p0) && finite(p1);
  std::uint8_t want_oc[2] = {0, 0}, got_oc[2] = {0, 0};
  if (want) {
    want_oc[0] = detail::outcode_by_compares(p0, vol, want_f);
    want_oc[1] = detail::outcode_by_compares(p1, vol, want_f);
  }
  const bool got = outcodes_if_finite(p0, p1, vol, got_oc, got_f);
  if (got == want && got_f == want_f && (!got || (got_oc[0] == want_oc[0] && got_oc[1] == want_oc[1]))) return;
  if (m.count++ == 0) {
    char s[200];
    std::snprintf(s, sizeof s,
                  "line (%05x %05x %05x %05x) (%05x %05x %05x %05x) kind %d: %d %02x %02x, want %d %02x %02x",
                  p0.x.bits(), p0.y.bits(), p0.z.bits(), p0.w.bits(), p1.x.bits(), p1.y.bits(), p1.z.bits(),
                  p1.w.bits(), static_cast<int>(vol.kind), got, got_oc[0], got_oc[1], want, want_oc[0], want_oc[1]);
    m.first = s;
  }
}

// Every encoding a in every place: as a coordinate against a bound b (x and
// y against z in the perspective volume, against w in the homogeneous one)
// and as the bound itself, b running through the edge values and a seeded
// random encoding.
TEST(OutcodeFloat18, EveryEncodingMatchesTheComparisons) {
  const auto& edges = edge_values();
  Rng rng(18);
  for (const auto& vol : volumes()) {
    Mismatch m;
    for (std::uint32_t bits = 0; bits <= Float18::kMask; ++bits) {
      const Float18 a = bits18(bits);
      const Float18 b = edges[bits % edges.size()];
      const Float18 r = bits18(static_cast<std::uint32_t>(rng.index(1 << 18)));
      check({a, a, b, b}, vol, m);  // x, y against z or w
      check({b, b, a, a}, vol, m);  // a as the bound; z against w
      check({a, r, b, a}, vol, m);
      check({r, a, a, b}, vol, m);  // z against w
      check_line({a, a, b, b}, {r, a, a, b}, vol, m);
      check_line({b, b, a, a}, {a, r, b, a}, vol, m);
    }
    EXPECT_EQ(m.count, 0u) << m.first;
  }
}

// Coordinates on, one to three steps of the encoding beside, and across the
// planes (x = -z + k, y = z - k, ..., through 0 and the sign change), where
// an ordering mistake would show.
TEST(OutcodeFloat18, RandomVerticesAroundThePlanesMatchTheComparisons) {
  const auto& edges = edge_values();
  Rng rng(0x0C0DE);
  auto random_bits = [&] { return static_cast<std::uint32_t>(rng.index(1 << 18)); };
  // a +- k encoding steps, possibly across zero or into the other sign, or its negation.
  auto near = [&](Float18 a) {
    const int step = rng.index(7) - 3;
    std::uint32_t b = a.bits();
    const std::uint32_t mag = b & ~Float18::kSignBit;
    if (step < 0 && mag < static_cast<std::uint32_t>(-step)) b = (b ^ Float18::kSignBit) & Float18::kSignBit;
    else b = (b & Float18::kSignBit) | ((mag + static_cast<std::uint32_t>(step)) & 0x1FFFF);
    if (rng.coin()) b ^= Float18::kSignBit;
    return bits18(b);
  };
  for (const auto& vol : volumes()) {
    Mismatch m;
    for (int i = 0; i < 125000; ++i) {
      const Float18 bound = rng.index(4) == 0 ? edges[rng.index(static_cast<int>(edges.size()))]
                                              : bits18(random_bits() & ~0x10000u);  // |value| < 2
      const Float18 w = rng.index(3) == 0 ? near(bound) : bound;
      check({near(bound), near(bound), bound, w}, vol, m);
      check({near(w), near(w), near(w), w}, vol, m);
      check({bits18(random_bits()), bits18(random_bits()), bits18(random_bits()), bits18(random_bits())}, vol, m);
      const Vec4<Float18> p0{near(v<Float18>(1)), near(v<Float18>(-1)), near(vol.z_min), near(v<Float18>(-1))};
      const Vec4<Float18> p1{near(bound), near(bound), bound, w};
      check(p0, vol, m);
      check_line(p0, p1, vol, m);
      check_line(p1, p0, vol, m);
    }
    EXPECT_EQ(m.count, 0u) << m.first;
  }
}

// The batch form on the same vertices: outcode_by_compares' bits where x, y,
// z and w are finite, kNonFiniteCode where one is not.
TEST(OutcodeFloat18, BatchFormMatchesTheComparisons) {
  const auto& edges = edge_values();
  std::vector<Float18> c[4];
  Rng rng(7);
  for (std::uint32_t bits = 0; bits <= Float18::kMask; ++bits) {
    const Float18 a = bits18(bits), b = edges[bits % edges.size()];
    const Float18 r = bits18(static_cast<std::uint32_t>(rng.index(1 << 18)));
    const Float18 p[4][4] = {{a, a, b, b}, {b, b, a, a}, {a, r, b, a}, {r, a, a, b}};
    for (const auto& q : p)
      for (int k = 0; k < 4; ++k) c[k].push_back(q[k]);
  }
  std::vector<std::uint8_t> got(c[0].size());
  for (const auto& vol : volumes()) {
    outcodes(c[0].data(), c[1].data(), c[2].data(), c[3].data(), got.size(), vol, got.data());
    std::uint64_t mismatches = 0;
    for (std::size_t i = 0; i < got.size(); ++i) {
      const Vec4<Float18> p{c[0][i], c[1][i], c[2][i], c[3][i]};
      FloatFlags f;
      const bool finite = p.x.is_finite() && p.y.is_finite() && p.z.is_finite() && p.w.is_finite();
      const std::uint8_t want = finite ? detail::outcode_by_compares(p, vol, f) : kNonFiniteCode;
      if (got[i] != want && mismatches++ == 0)
        ADD_FAILURE() << "vertex " << i << " kind " << static_cast<int>(vol.kind) << ": " << int(got[i]) << " want "
                      << int(want);
    }
    EXPECT_EQ(mismatches, 0u);
  }
}

}  // namespace
}  // namespace gfx::clipper::test
