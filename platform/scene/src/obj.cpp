// SPDX-License-Identifier: Apache-2.0
// OBJ files: a line-by-line check that names the line of any problem, then
// tinyobjloader for the reading itself, then the edge rules of mesh.h.
//
// tinyobjloader is lenient (a bad number reads as 0, a face with an index
// past the end is only a warning, lines carry no numbers in its output), so
// the check runs first and accepts exactly what tinyobjloader reads the same
// way: `v` with 3 to 7 decimal numbers, `f` with >= 3 and `l` with >= 2
// references i, i/j, i//k or i/j/k (non-zero integers; negative = relative).
// Coordinates are read here, by strtod (correctly rounded to double, then
// once to float32), not by tinyobjloader: its own number parser disagrees
// with strtod on numbers with long exponents (it read "0e522222" as NaN and
// "0222221e5222..." as some other number; both found by the OBJ fuzz
// target). tinyobjloader still reads the faces and lines, and the count of
// v lines it saw must equal the check's.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <tiny_obj_loader.h>

#include "gfx/scene/mesh.h"

namespace gfx::scene {

namespace {

// [+-] digits [. digits] [(e|E) [+-] digits], or [+-] . digits [...]: the
// decimal forms tinyobjloader parses.
bool is_decimal(const std::string& t) {
  std::size_t i = 0, n = t.size();
  if (i < n && (t[i] == '+' || t[i] == '-')) ++i;
  std::size_t digits = 0;
  while (i < n && std::isdigit(static_cast<unsigned char>(t[i]))) ++i, ++digits;
  if (i < n && t[i] == '.') {
    ++i;
    while (i < n && std::isdigit(static_cast<unsigned char>(t[i]))) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < n && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < n && (t[i] == '+' || t[i] == '-')) ++i;
    std::size_t exp_digits = 0;
    while (i < n && std::isdigit(static_cast<unsigned char>(t[i]))) ++i, ++exp_digits;
    if (exp_digits == 0) return false;
  }
  return i == n;
}

bool parse_index(const std::string& t, long long& out) {
  if (t.empty()) return false;
  std::size_t i = (t[0] == '+' || t[0] == '-') ? 1 : 0;
  if (i == t.size()) return false;
  for (std::size_t k = i; k < t.size(); ++k)
    if (!std::isdigit(static_cast<unsigned char>(t[k]))) return false;
  if (t.size() - i > 10) return false;
  out = std::stoll(t);
  return out != 0 && out >= -2147483647 && out <= 2147483647;
}

std::vector<std::string> tokens_of(const std::string& line) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

struct Counts {
  long long vertices = 0;
  std::vector<glm::vec3> positions;  // x y z of each v line, by strtod
  long long faces = 0;
  long long lines = 0;
  std::vector<std::size_t> ignored_tags;  // offsets of the tags of lines other than v, f, l
};

// The OBJ format's other statements (Wavefront's specification: texture and
// normal vertices, free-form geometry, grouping, display attributes; and
// tinyobjloader's vw and t): skipped, they draw no line. Anything else is
// not OBJ, most likely a typo or another file.
bool is_other_statement(const std::string& tag) {
  static const char* const kOther[] = {"vt",    "vn",    "vp",   "p",        "o",        "g",        "s",
                                       "mg",    "mtllib", "usemtl", "cstype", "deg",     "bmat",     "step",
                                       "curv",  "curv2", "surf", "parm",     "trim",     "hole",     "scrv",
                                       "sp",    "end",   "con",  "bevel",    "c_interp", "d_interp", "lod",
                                       "usemap", "maplib", "shadow_obj", "trace_obj", "ctech", "stech", "call",
                                       "csh",   "vw",    "t"};
  for (const char* k : kOther)
    if (tag == k) return true;
  return false;
}

// A positive reference to check once all vertices are known.
struct ForwardRef {
  int line;
  long long index;
  const char* what;  // "face" or "line"
};

// Checks every line; throws InputError naming the first bad one.
Counts check_obj(const std::string& text, const std::string& name) {
  Counts c;
  std::vector<ForwardRef> refs;
  const bool ends_with_newline = !text.empty() && text.back() == '\n';
  int line_no = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    const bool last = end == std::string::npos;
    std::string line = text.substr(pos, last ? std::string::npos : end - pos);
    const std::size_t line_start = pos;
    pos = last ? text.size() : end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();

    auto fail = [&](const std::string& message) {
      if (last && !ends_with_newline)
        throw InputError(name, line_no, "", "the file ends in the middle of this line (truncated?): " + message);
      throw InputError(name, line_no, "", message);
    };
    for (std::size_t i = 0; i < line.size(); ++i) {
      const unsigned char ch = static_cast<unsigned char>(line[i]);
      if (ch < 0x20 && ch != '\t')
        throw InputError(name, line_no, "",
                         fmt::format("binary data, not a text OBJ file (byte {:#04x} at column {})", ch, i + 1));
    }
    const std::vector<std::string> tok = tokens_of(line);
    if (tok.empty() || tok[0][0] == '#') continue;
    if (tok[0] != "v" && tok[0] != "f" && tok[0] != "l") {
      if (!is_other_statement(tok[0]))
        fail(fmt::format("unknown statement \"{}\" (an OBJ line is v, f or l, a # comment, or a statement this "
                         "reader skips: vt, vn, vp, p, o, g, s, mtllib, usemtl, ...)",
                         tok[0].size() <= 24 ? tok[0] : tok[0].substr(0, 21) + "..."));
      c.ignored_tags.push_back(line_start + line.find(tok[0]));
    }

    if (tok[0] == "v") {
      const std::size_t n = tok.size() - 1;
      if (n < 3) fail(fmt::format("vertex has {} coordinate{} (x y z needed)", n, n == 1 ? "" : "s"));
      if (n > 7) fail(fmt::format("vertex has {} numbers (x y z [w] or x y z r g b expected)", n));
      glm::vec3 p(0.0f);
      for (std::size_t i = 1; i < tok.size(); ++i) {
        if (!is_decimal(tok[i])) fail(fmt::format("vertex coordinate \"{}\" is not a number", tok[i]));
        // The host hands float32 to the accelerator: a coordinate past
        // float32's range has no value to send.
        const double d = std::strtod(tok[i].c_str(), nullptr);
        if (!(std::fabs(d) <= static_cast<double>(std::numeric_limits<float>::max())))
          fail(fmt::format("vertex coordinate \"{}\" is out of range (float32 holds magnitudes up to 3.4e38)",
                           tok[i]));
        if (i <= 3) p[static_cast<int>(i - 1)] = static_cast<float>(d);
      }
      c.positions.push_back(p);
      ++c.vertices;
    } else if (tok[0] == "f" || tok[0] == "l") {
      const bool face = tok[0] == "f";
      const char* what = face ? "face" : "line";
      const std::size_t n = tok.size() - 1;
      const std::size_t need = face ? 3 : 2;
      if (n < need)
        fail(fmt::format("{} has {} vert{} (at least {} needed)", what, n, n == 1 ? "ex" : "ices", need));
      if (face && n > 255) fail(fmt::format("face has {} vertices (at most 255)", n));
      for (std::size_t i = 1; i < tok.size(); ++i) {
        // i, i/j, i//k, i/j/k: the vertex index and the optional others.
        std::vector<std::string> parts;
        std::size_t s = 0;
        for (;;) {
          std::size_t slash = tok[i].find('/', s);
          parts.push_back(tok[i].substr(s, slash == std::string::npos ? std::string::npos : slash - s));
          if (slash == std::string::npos) break;
          s = slash + 1;
        }
        long long v = 0, other = 0;
        if (parts.size() > 3 || !parse_index(parts[0], v))
          fail(fmt::format("{} vertex \"{}\" is not a vertex reference (OBJ indices are non-zero integers)", what,
                           tok[i]));
        for (std::size_t p = 1; p < parts.size(); ++p)
          if (!(p == 1 && parts[p].empty() && parts.size() == 3) && !parse_index(parts[p], other))
            fail(fmt::format("{} vertex \"{}\" has a bad texture or normal index", what, tok[i]));
        if (v < 0 && c.vertices + v < 0)
          fail(fmt::format("{} refers to vertex {}, but only {} vert{} come before it", what, v, c.vertices,
                           c.vertices == 1 ? "ex" : "ices"));
        if (v > 0) refs.push_back({line_no, v, what});
      }
      ++(face ? c.faces : c.lines);
    }
    // The other statements (vt, vn, g, o, s, usemtl, mtllib, p, ...) are
    // skipped, and hidden from tinyobjloader (see parse_obj).
  }
  for (const ForwardRef& r : refs)
    if (r.index > c.vertices)
      throw InputError(name, r.line, "",
                       fmt::format("{} refers to vertex {}, but the file has {} vert{}", r.what, r.index, c.vertices,
                                   c.vertices == 1 ? "ex" : "ices"));
  return c;
}

}  // namespace

Mesh parse_obj(const std::string& text, const std::string& name) {
  const Counts counts = check_obj(text, name);

  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  // tinyobjloader reads only the v, f and l lines the check accepted: every
  // other line is turned into a comment (same lines, same numbering). The
  // lines the check ignores still have effects in tinyobjloader 2.0.0rc10:
  // a group of lines without faces is dropped at the next `g`; a `p` line
  // with a zero index or a `vw` line with a negative joint fails the whole
  // file; a `t` line allocates up to 3 x 8192 tag values.
  std::string reader_text;
  if (!counts.ignored_tags.empty()) {
    reader_text = text;
    for (std::size_t at : counts.ignored_tags) reader_text[at] = '#';
  }
  std::istringstream in(counts.ignored_tags.empty() ? text : reader_text);
  if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, /*readMatFn=*/nullptr,
                        /*triangulate=*/false)) {
    std::string first = err.substr(0, err.find('\n'));
    throw InputError(name, 0, "", "tinyobjloader cannot read it: " + first);
  }

  // Positions as the check read them (see the top of this file); the
  // number of v lines tinyobjloader saw is checked against them below.
  const std::size_t reader_vertices = attrib.vertices.size() / 3;
  const std::vector<glm::vec3>& positions = counts.positions;
  std::vector<std::uint32_t> face_sizes, face_indices;
  std::vector<std::array<std::uint32_t, 2>> segments;
  long long lines = 0;
  for (const tinyobj::shape_t& s : shapes) {
    for (unsigned char n : s.mesh.num_face_vertices) face_sizes.push_back(n);
    for (const tinyobj::index_t& i : s.mesh.indices) face_indices.push_back(static_cast<std::uint32_t>(i.vertex_index));
    std::size_t at = 0;
    for (int n : s.lines.num_line_vertices) {
      for (int k = 0; k + 1 < n; ++k)
        segments.push_back({static_cast<std::uint32_t>(s.lines.indices[at + k].vertex_index),
                            static_cast<std::uint32_t>(s.lines.indices[at + k + 1].vertex_index)});
      at += static_cast<std::size_t>(n);
      ++lines;
    }
  }
  // The check and tinyobjloader must agree on what the file holds.
  if (static_cast<long long>(reader_vertices) != counts.vertices ||
      static_cast<long long>(face_sizes.size()) != counts.faces || lines != counts.lines)
    throw InputError(name, 0, "",
                     fmt::format("read inconsistently: {} vertices, {} faces, {} lines by line, {}, {}, {} by "
                                 "tinyobjloader",
                                 counts.vertices, counts.faces, counts.lines, reader_vertices, face_sizes.size(),
                                 lines));

  Mesh m = mesh_from_polygons(positions, face_sizes, face_indices, segments, name);
  if (m.edges.empty()) {
    if (m.degenerate_edges > 0)
      throw InputError(name, 0, "",
                       fmt::format("no edges: all {} face sides join a vertex to itself", m.degenerate_edges));
    throw InputError(name, 0, "",
                     fmt::format("no edges: {} vertices, {} faces, {} lines (a mesh needs f or l lines)",
                                 counts.vertices, counts.faces, counts.lines));
  }
  return m;
}

Mesh load_obj(const std::string& path) {
  return parse_obj(config::read_input_file(path, "OBJ file"), path);
}

}  // namespace gfx::scene
