// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the OBJ loader (platform/scene, parse_obj) on arbitrary
// bytes.
//
// Invariants:
// - bad input throws config::InputError and nothing else: one line naming
//   "fuzz.obj", no key, a line inside the file (or none); never the
//   loader's "read inconsistently" / "tinyobjloader cannot read it", which
//   would mean its line check and tinyobjloader disagree about the file;
// - a mesh that loads is well formed (edges sorted, unique, a < b, in range,
//   every position used, at least one edge), and equals an independent
//   reading of the same text: vertex positions by strtod rounded to float32,
//   edges as pairs of positions from the `f` sides and `l` segments
//   (so tinyobjloader's number parsing is checked too).
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "fuzz_check.h"
#include "gfx/scene/mesh.h"

namespace {

using gfx::config::InputError;
using Point = std::array<std::uint32_t, 3>;  // float32 bits, -0 read as +0

const char* const kFile = "fuzz.obj";

std::uint32_t key_of(float f) {
  if (f == 0.0f) f = 0.0f;
  std::uint32_t b;
  std::memcpy(&b, &f, 4);
  return b;
}

std::vector<std::string> tokens(const std::string& line) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t s = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > s) out.push_back(line.substr(s, i - s));
  }
  return out;
}

// The independent reading: only called on text the loader accepted, so it
// may assume well-formed lines.
struct Reading {
  std::set<Point> points;                     // positions of v lines
  std::set<std::pair<Point, Point>> edges;    // first < second
  std::size_t faces = 0;
};

Reading read_independently(const std::string& text) {
  Reading r;
  std::vector<Point> v;
  // Polygons and polylines as vertex numbers (0-based): a positive OBJ
  // index may refer to a vertex defined further down, so they are resolved
  // once every vertex is known; a negative one counts back from its line.
  std::vector<std::pair<bool, std::vector<std::size_t>>> elements;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::vector<std::string> t = tokens(line);
    if (t.empty()) continue;
    if (t[0] == "v") {
      Point p;
      for (int i = 0; i < 3; ++i) p[i] = key_of(static_cast<float>(std::strtod(t[1 + i].c_str(), nullptr)));
      v.push_back(p);
      r.points.insert(p);
    } else if (t[0] == "f" || t[0] == "l") {
      std::vector<std::size_t> corner;
      for (std::size_t i = 1; i < t.size(); ++i) {
        const long long k = std::stoll(t[i].substr(0, t[i].find('/')));
        corner.push_back(static_cast<std::size_t>(k < 0 ? static_cast<long long>(v.size()) + k : k - 1));
      }
      elements.push_back({t[0] == "f", corner});
    }
  }
  for (const auto& [face, corner] : elements) {
    r.faces += face;
    const std::size_t sides = face ? corner.size() : corner.size() - 1;
    for (std::size_t i = 0; i < sides; ++i) {
      Point a = v.at(corner[i]), b = v.at(corner[(i + 1) % corner.size()]);
      if (a == b) continue;
      if (b < a) std::swap(a, b);
      r.edges.insert({a, b});
    }
  }
  return r;
}

void check_error(const InputError& e, const std::string& text) {
  const std::string what = e.what();
  FUZZ_CHECK(what.find('\n') == std::string::npos, "error is not one line: {}", what);
  FUZZ_CHECK(e.file == kFile && e.key.empty() && !e.message.empty(), "error does not name the OBJ: {}", what);
  long long lines = 1;
  for (char c : text) lines += c == '\n';
  FUZZ_CHECK(e.line >= 0 && e.line <= lines, "line {} outside the {} lines: {}", e.line, lines, what);
  FUZZ_CHECK(e.message.find("read inconsistently") == std::string::npos &&
                 e.message.find("tinyobjloader cannot read it") == std::string::npos,
             "the line check and tinyobjloader disagree: {}", what);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  gfx::scene::Mesh m;
  try {
    m = gfx::scene::parse_obj(text, kFile);
  } catch (const InputError& e) {
    check_error(e, text);
    return 0;
  } catch (const std::exception& e) {
    FUZZ_CHECK(false, "bad input threw something other than InputError: {}", e.what());
  }

  FUZZ_CHECK(!m.edges.empty(), "a mesh with no edges loaded");
  std::vector<bool> used(m.positions.size(), false);
  for (std::size_t i = 0; i < m.edges.size(); ++i) {
    const auto& e = m.edges[i];
    FUZZ_CHECK(e[0] < e[1] && e[1] < m.positions.size(), "edge {} = ({}, {}) of {} positions", i, e[0], e[1],
               m.positions.size());
    FUZZ_CHECK(i == 0 || m.edges[i - 1] < e, "edge {} not sorted or not unique", i);
    used[e[0]] = used[e[1]] = true;
  }
  for (std::size_t i = 0; i < used.size(); ++i) FUZZ_CHECK(used[i], "position {} is used by no edge", i);

  const Reading r = read_independently(text);
  FUZZ_CHECK(m.faces == r.faces, "{} faces loaded, {} in the text", m.faces, r.faces);
  std::set<std::pair<Point, Point>> got;
  for (const auto& e : m.edges) {
    const glm::vec3 &p = m.positions[e[0]], &q = m.positions[e[1]];
    Point a = {key_of(p.x), key_of(p.y), key_of(p.z)}, b = {key_of(q.x), key_of(q.y), key_of(q.z)};
    FUZZ_CHECK(r.points.count(a) && r.points.count(b),
               "a position ({}, {}, {}) or ({}, {}, {}) is not what any v line says (strtod, float32)", p.x,
               p.y, p.z, q.x, q.y, q.z);
    if (b < a) std::swap(a, b);
    got.insert({a, b});
  }
  FUZZ_CHECK(got == r.edges, "{} edges loaded, {} in an independent reading", got.size(), r.edges.size());
  return 0;
}
