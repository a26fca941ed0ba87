// SPDX-License-Identifier: Apache-2.0
// OBJ loading: the vendored models against an independent count, the edge
// rules on small files, and every error with its file and line.
#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "gfx/scene/mesh.h"
#include "mesh_checks.h"
#include "gfx/testing/source_dir.h"

namespace gfx::scene {
namespace {

using testing::euler;
using testing::expect_well_formed;

const std::string kSource = gfx::testing::source_dir();
const std::string kData = kSource + "/platform/scene/tests/data/";
const std::string kModels = kSource + "/configs/models/";

// An independent reading of a triangle/polygon OBJ with plain `v x y z` and
// `f a b c` lines: the set of edges as pairs of positions (so no index
// bookkeeping is shared with the loader).
using Point = std::array<float, 3>;
using Segment = std::pair<Point, Point>;

Point canonical(float x, float y, float z) {
  return {x == 0.0f ? 0.0f : x, y == 0.0f ? 0.0f : y, z == 0.0f ? 0.0f : z};
}

std::set<Segment> brute_force_edges(const std::string& path, std::size_t& faces, std::set<Point>& points) {
  std::ifstream in(path);
  std::vector<Point> v;
  std::set<Segment> edges;
  faces = 0;
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v") {
      double x, y, z;
      ls >> x >> y >> z;
      v.push_back(canonical(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)));
    } else if (tag == "f") {
      std::vector<int> f;
      for (int i; ls >> i;) f.push_back(i - 1);
      ++faces;
      for (std::size_t k = 0; k < f.size(); ++k) {
        Point a = v[f[k]], b = v[f[(k + 1) % f.size()]];
        if (a == b) continue;
        if (b < a) std::swap(a, b);
        edges.insert({a, b});
        points.insert(a);
        points.insert(b);
      }
    }
  }
  return edges;
}

void expect_matches_brute_force(const Mesh& m, const std::string& path) {
  std::size_t faces = 0;
  std::set<Point> points;
  const std::set<Segment> expected = brute_force_edges(path, faces, points);
  EXPECT_EQ(m.faces, faces);
  EXPECT_EQ(m.positions.size(), points.size());
  ASSERT_EQ(m.edges.size(), expected.size());
  std::set<Segment> got;
  for (const auto& e : m.edges) {
    const glm::vec3 &p = m.positions[e[0]], &q = m.positions[e[1]];
    Point a = canonical(p.x, p.y, p.z), b = canonical(q.x, q.y, q.z);
    if (b < a) std::swap(a, b);
    got.insert({a, b});
  }
  EXPECT_EQ(got, expected);
}

TEST(Obj, BunnyIsClosedWithUniqueEdges) {
  const Mesh m = load_obj(kModels + "bunny.obj");
  expect_well_formed(m);
  EXPECT_EQ(m.positions.size(), 1839u);
  EXPECT_EQ(m.faces, 3674u);
  EXPECT_EQ(m.edges.size(), 5511u);
  EXPECT_EQ(euler(m), 2) << "a closed surface of genus 0";
  EXPECT_EQ(2 * m.edges.size(), 3 * m.faces) << "closed triangle mesh: every edge in two faces";
  EXPECT_EQ(m.merged_vertices, 0u);
  EXPECT_EQ(m.degenerate_edges, 0u);
  EXPECT_EQ(m.source, kModels + "bunny.obj");
  expect_matches_brute_force(m, kModels + "bunny.obj");
}

TEST(Obj, TeapotSeamsAreMerged) {
  const Mesh m = load_obj(kModels + "teapot.obj");
  expect_well_formed(m);
  EXPECT_EQ(m.faces, 992u);
  EXPECT_EQ(m.positions.size(), 529u);
  EXPECT_EQ(m.merged_vertices, 792u - 529u);
  EXPECT_EQ(m.edges.size(), 1520u);
  EXPECT_EQ(euler(m), 1);
  expect_matches_brute_force(m, kModels + "teapot.obj");
}

TEST(Obj, SharedEdgeIsDrawnOnce) {
  const Mesh m = load_obj(kData + "two_triangles.obj");
  expect_well_formed(m);
  EXPECT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.faces, 2u);
  const std::vector<std::array<std::uint32_t, 2>> expected = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {2, 3}};
  EXPECT_EQ(m.edges, expected);  // 6 face sides, the diagonal 0-2 once
}

TEST(Obj, SeamDuplicatesAreMergedFirst) {
  const Mesh m = load_obj(kData + "seam.obj");
  expect_well_formed(m);
  EXPECT_EQ(m.merged_vertices, 2u);  // -0 equals 0
  EXPECT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.edges, load_obj(kData + "two_triangles.obj").edges);
}

TEST(Obj, RelativeIndices) {
  EXPECT_EQ(load_obj(kData + "relative.obj").edges, load_obj(kData + "two_triangles.obj").edges);
}

TEST(Obj, PolygonsAndPolylines) {
  const Mesh m = load_obj(kData + "quad_and_line.obj");
  expect_well_formed(m);
  EXPECT_EQ(m.faces, 1u);
  // The quad's four sides (no diagonal), then the polyline 2-5-3 adds 1-4 and 2-4.
  const std::vector<std::array<std::uint32_t, 2>> expected = {{0, 1}, {0, 3}, {1, 2}, {1, 4}, {2, 3}, {2, 4}};
  EXPECT_EQ(m.edges, expected);
}

// Found by tests/fuzz/fuzz_obj: tinyobjloader dropped the lines of a group
// without faces at the next `g`, and the loader then refused the file as
// "read inconsistently".
TEST(Obj, GroupsOfLinesOnlyKeepTheirEdges) {
  const Mesh m = parse_obj("v 0 0 0\nv 1 0 0\nv 1 1 0\ng first\nl 1 2\ng second\nl 2 3\ng\n", "groups.obj");
  expect_well_formed(m);
  const std::vector<std::array<std::uint32_t, 2>> expected = {{0, 1}, {1, 2}};
  EXPECT_EQ(m.edges, expected);
  EXPECT_EQ(m.faces, 0u);
  const Mesh mixed = parse_obj("v 0 0 0\nv 1 0 0\nv 1 1 0\n  g lines\nl 1 2\ng tri\nf 1 2 3\n", "mixed.obj");
  EXPECT_EQ(mixed.edges.size(), 3u);
  EXPECT_EQ(mixed.faces, 1u);
}

// Also found by fuzz_obj: a `p` (points) line with a zero index, which the
// loader ignores, made tinyobjloader refuse the whole file. Lines other than
// v, f and l no longer reach it.
TEST(Obj, IgnoredLinesCannotFailTheFile) {
  const Mesh m = parse_obj("v 0 0 0\nv 1 0 0\nv 1 1 0\np 0\nvw 0 -1 0.5\nt crease 2/0/0 1 2\nf 1 2 3\n", "p.obj");
  EXPECT_EQ(m.edges.size(), 3u);
}

// Coordinates are what strtod reads, to float32: numbers with long
// exponents included (tinyobjloader's own parser read "0e522222" as NaN;
// found by the OBJ fuzz target), and numbers that underflow float32.
TEST(Obj, CoordinatesAreReadAsStrtodReadsThem) {
  const Mesh m = parse_obj("v 1 1 0e522222\nv 0 0 0\nl 1 2\n", "exp.obj");
  ASSERT_EQ(m.positions.size(), 2u);
  EXPECT_EQ(m.positions[0], glm::vec3(1.0f, 1.0f, 0.0f));
  EXPECT_EQ(m.positions[1], glm::vec3(0.0f, 0.0f, 0.0f));
  ASSERT_EQ(m.edges.size(), 1u);

  const Mesh n = parse_obj("v 25e-1 -0.000000000000000000000000000000000000000000001 1e-400\n"
                           "v 1.00000001 +.5 -7E+2\nl 1 2\n",
                           "forms.obj");
  ASSERT_EQ(n.positions.size(), 2u);
  EXPECT_EQ(n.positions[0], glm::vec3(2.5f, static_cast<float>(std::strtod("-1e-45", nullptr)), 0.0f));
  EXPECT_EQ(n.positions[1], glm::vec3(static_cast<float>(1.00000001), 0.5f, -700.0f));
}

TEST(Obj, DegenerateSidesAreDroppedAndCounted) {
  const Mesh m = load_obj(kData + "degenerate.obj");
  expect_well_formed(m);
  EXPECT_EQ(m.merged_vertices, 1u);
  EXPECT_EQ(m.degenerate_edges, 1u);  // the first triangle's side 2-3 joins a vertex to itself
  EXPECT_EQ(m.positions.size(), 3u);
  const std::vector<std::array<std::uint32_t, 2>> expected = {{0, 1}, {0, 2}, {1, 2}};
  EXPECT_EQ(m.edges, expected);
}

std::string error_of_file(const std::string& path) {
  try {
    load_obj(path);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file, path);
    EXPECT_TRUE(e.key.empty());
    return e.what();
  }
  return "(no error)";
}

std::string error_of_text(const std::string& text) {
  try {
    parse_obj(text, "m.obj");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ObjErrors, FaceReferencingAMissingVertexNamesItsLine) {
  const std::string p = kData + "missing_vertex.obj";
  EXPECT_EQ(error_of_file(p), p + ":7: face refers to vertex 9, but the file has 4 vertices");
  EXPECT_EQ(error_of_text("v 0 0 0\nv 1 0 0\nf 1 2 -3\n"),
            "m.obj:3: face refers to vertex -3, but only 2 vertices come before it");
  EXPECT_EQ(error_of_text("v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 0\n"),
            "m.obj:4: face vertex \"0\" is not a vertex reference (OBJ indices are non-zero integers)");
  EXPECT_EQ(error_of_text("v 0 0 0\nv 1 0 0\nl 1 3\n"), "m.obj:3: line refers to vertex 3, but the file has 2 vertices");
}

TEST(ObjErrors, NoEdges) {
  const std::string p = kData + "no_edges.obj";
  EXPECT_EQ(error_of_file(p), p + ": no edges: 3 vertices, 0 faces, 0 lines (a mesh needs f or l lines)");
  EXPECT_EQ(error_of_text(""), "m.obj: no edges: 0 vertices, 0 faces, 0 lines (a mesh needs f or l lines)");
  EXPECT_EQ(error_of_text("v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n"),
            "m.obj: no edges: all 3 face sides join a vertex to itself");
}

TEST(ObjErrors, TruncatedFile) {
  const std::string f = kData + "truncated.obj", v = kData + "truncated_vertex.obj";
  EXPECT_EQ(error_of_file(f),
            f + ":7: the file ends in the middle of this line (truncated?): face has 2 vertices (at least 3 needed)");
  EXPECT_EQ(error_of_file(v),
            v + ":4: the file ends in the middle of this line (truncated?): vertex has 2 coordinates (x y z needed)");
  // The vendored bunny cut at every 997th byte: each cut loads cleanly
  // (cut at a line end) or fails with an InputError, never anything else.
  std::ifstream in(kModels + "bunny.obj", std::ios::binary);
  const std::string bunny((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  int errors = 0;
  for (std::size_t cut = 1; cut < bunny.size(); cut += 997) {
    try {
      const Mesh m = parse_obj(bunny.substr(0, cut), "cut.obj");
      expect_well_formed(m);
    } catch (const InputError&) {
      ++errors;
    }
  }
  EXPECT_GT(errors, 0);
}

TEST(ObjErrors, BinaryFile) {
  const std::string text("v 0 0 0\n\x7f" "ELF\x02\x01\x01\0\0\0", 18);
  EXPECT_EQ(error_of_text(text), "m.obj:2: binary data, not a text OBJ file (byte 0x02 at column 5)");
  const std::filesystem::path p = std::filesystem::path(::testing::TempDir()) / "gfx_scene_binary.obj";
  {
    std::ofstream out(p, std::ios::binary);
    out.write("\0\0\0\x01", 4);
  }
  EXPECT_EQ(error_of_file(p.string()), p.string() + ":1: binary data, not a text OBJ file (byte 0x00 at column 1)");
  std::filesystem::remove(p);
}

TEST(ObjErrors, MalformedLines) {
  const std::string p = kData + "bad_number.obj";
  EXPECT_EQ(error_of_file(p), p + ":3: vertex coordinate \"zero\" is not a number");
  EXPECT_EQ(error_of_text("v 0 0 0 1 1 1 1 1\n"), "m.obj:1: vertex has 8 numbers (x y z [w] or x y z r g b expected)");
  EXPECT_EQ(error_of_text("v nan 0 0\n"), "m.obj:1: vertex coordinate \"nan\" is not a number");
  EXPECT_EQ(error_of_text("v 0 0 0\nv 1 1 2e39\n"),
            "m.obj:2: vertex coordinate \"2e39\" is out of range (float32 holds magnitudes up to 3.4e38)");
  EXPECT_EQ(error_of_text("v -1e400 0 0\n"),
            "m.obj:1: vertex coordinate \"-1e400\" is out of range (float32 holds magnitudes up to 3.4e38)");
  EXPECT_EQ(error_of_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/ 2 3\n"),
            "m.obj:4: face vertex \"1/\" has a bad texture or normal index");
  EXPECT_EQ(error_of_text("v 0 0 0\nv 1 0 0\nf 1 2\n"), "m.obj:3: face has 2 vertices (at least 3 needed)");
  EXPECT_EQ(error_of_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 # comment\n"),
            "m.obj:4: face vertex \"#\" is not a vertex reference (OBJ indices are non-zero integers)");
}

// A line that is no OBJ statement is an error, not skipped: "vertex 1 1 1"
// would otherwise lose a vertex and shift every later index.
TEST(ObjErrors, UnknownStatementNamesItsLine) {
  const std::string why =
      " (an OBJ line is v, f or l, a # comment, or a statement this reader skips: vt, vn, vp, p, o, g, s, mtllib, "
      "usemtl, ...)";
  EXPECT_EQ(error_of_text("v 0 0 0\nv 1 0 0\nvertex 0 1 0\nf 1 2 3\n"), "m.obj:3: unknown statement \"vertex\"" + why);
  EXPECT_EQ(error_of_text("v 0 0 0\nV 1 0 0\n"), "m.obj:2: unknown statement \"V\"" + why) << "statements are lower case";
  EXPECT_EQ(error_of_text("<html>\n"), "m.obj:1: unknown statement \"<html>\"" + why) << "not an OBJ file";
  // The format's other statements are skipped.
  EXPECT_EQ(parse_obj("mtllib a.mtl\no x\ng y\nusemtl m\ns 1\nv 0 0 0\nvt 0 0\nvn 0 0 1\nv 1 0 0\nv 0 1 0\n"
                      "cstype bspline\ndeg 3\nf 1 2 3\nend\n",
                      "ok.obj")
                .edges.size(),
            3u);
}

TEST(ObjErrors, MissingFileOrDirectory) {
  EXPECT_EQ(error_of_file("/nonexistent/x.obj"), "/nonexistent/x.obj: cannot open OBJ file: No such file or directory");
  EXPECT_EQ(error_of_file(kData), kData + ": cannot read OBJ file: is a directory");
  // It opens, and a read at offset 0 fails (EIO): an error, not an empty OBJ.
  EXPECT_EQ(error_of_file("/proc/self/mem"), "/proc/self/mem: cannot read OBJ file: Input/output error");
}

TEST(ObjErrors, CrLfLineEndingsAreText) {
  const Mesh m = parse_obj("v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3\r\n", "crlf.obj");
  EXPECT_EQ(m.edges.size(), 3u);
}

TEST(MeshFromPolygons, RejectsIndicesOutOfRange) {
  EXPECT_THROW(mesh_from_polygons({{0, 0, 0}, {1, 0, 0}}, {3}, {0, 1, 2}, {}, "x"), std::out_of_range);
  EXPECT_THROW(mesh_from_polygons({{0, 0, 0}, {1, 0, 0}}, {3}, {0, 1}, {}, "x"), std::out_of_range);
}

}  // namespace
}  // namespace gfx::scene
