// SPDX-License-Identifier: Apache-2.0
// docs/stats.md names every field of stats.json, and every field is in every
// stats.json: `vp run` at each fidelity level (and with a timed display, a
// 2D scene and a line-strip scene) gives the same set of keys, each of them
// a row of the page, and every row of the page is a key of those runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "gfx/clipper/clip_status.h"
#include "gfx/output/stats.h"
#include "vp_runner.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Dotted paths of every field: objects open up, a list of objects is
// `name[]` followed by its items' keys, anything else is a field.
void walk(const json& j, const std::string& prefix, std::set<std::string>& out) {
  if (j.is_object() && !j.empty()) {
    for (auto it = j.begin(); it != j.end(); ++it) walk(it.value(), prefix.empty() ? it.key() : prefix + "." + it.key(), out);
  } else if (j.is_array() && !j.empty() && j.front().is_object()) {
    for (const json& e : j) walk(e, prefix + "[]", out);
  } else {
    out.insert(prefix);
  }
}

// The first cell of each table row of docs/stats.md that is one code span.
std::set<std::string> documented_fields() {
  std::ifstream in(gfx::test::repo_path("docs/stats.md"));
  std::set<std::string> names;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| `", 0) != 0) continue;
    const std::size_t end = line.find('`', 3);
    if (end == std::string::npos) continue;
    names.insert(line.substr(3, end - 3));
  }
  return names;
}

struct Scenario {
  std::string name, args;
};

class StatsDoc : public ::testing::Test {
 protected:
  static std::set<std::string> fields_of(const Scenario& r, const fs::path& root) {
    const fs::path dir = root / r.name;
    fs::create_directories(dir);
    const gfx::test::VpResult v =
        gfx::test::run_vp(fmt::format("run {} --out '{}'", r.args, (dir / "o").string()), dir);
    EXPECT_EQ(v.status, 0) << r.name << ": " << v.err;
    std::set<std::string> f;
    if (v.status == 0) walk(json::parse(gfx::test::slurp(dir / "o" / "stats.json")), "", f);
    return f;
  }
};

TEST_F(StatsDoc, EveryFieldIsNamedAndPresentAtEveryLevel) {
  const std::string cube = "'" + gfx::test::repo_path("configs/scenes/cube.yaml") + "'";
  const std::vector<Scenario> runs = {
      {"reference", cube},
      {"lt", cube + " --set platform.fidelity=lt"},
      {"at", cube + " --set platform.fidelity=at"},
      {"cycle", cube + " --set platform.fidelity=cycle"},
      {"timed", cube + " --set platform.fidelity=at --set display.mode=timed"},
      {"lines_2d", "'" + gfx::test::repo_path("configs/scenes/lines_2d.yaml") + "' --set platform.fidelity=lt"},
      {"strips", cube + " --set platform.fidelity=cycle --set scene.primitive=line_strip"},
      {"lines_2d_reference", "'" + gfx::test::repo_path("configs/scenes/lines_2d.yaml") + "'"},
  };
  const fs::path root = gfx::test::scratch_dir("stats_doc");
  const std::set<std::string> doc = documented_fields();
  ASSERT_GE(doc.size(), 40u) << "docs/stats.md lost its tables?";
  std::set<std::string> seen;
  std::set<std::string> first;
  for (const Scenario& r : runs) {
    const std::set<std::string> f = fields_of(r, root);
    if (f.empty()) continue;
    for (const std::string& k : f) EXPECT_TRUE(doc.count(k)) << r.name << ": stats.json has " << k << ", docs/stats.md does not name it";
    if (first.empty()) {
      first = f;
    } else {
      std::vector<std::string> differ;
      std::set_symmetric_difference(first.begin(), first.end(), f.begin(), f.end(), std::back_inserter(differ));
      for (const std::string& k : differ)
        ADD_FAILURE() << k << " is in the stats.json of " << (f.count(k) ? r.name : runs.front().name) << " but not of "
                      << (f.count(k) ? runs.front().name : r.name) << ": every key belongs in every stats.json";
    }
    seen.insert(f.begin(), f.end());
  }
  for (const std::string& k : doc) EXPECT_TRUE(seen.count(k)) << "docs/stats.md names " << k << ", no stats.json has it";
}

// lines_rejected_by_reason lists every reason the clipper can give.
TEST(StatsFields, RejectionReasonsAreTheClippers) {
  std::set<std::string> clipper, stats;
  for (gfx::clipper::ClipStatus s : gfx::clipper::kAllClipStatuses)
    if (!gfx::clipper::is_drawn(s)) clipper.insert(std::string(gfx::clipper::reason_name(s)));
  for (const char* r : gfx::output::kRejectionReasons) stats.insert(r);
  EXPECT_EQ(clipper, stats);
}

}  // namespace
