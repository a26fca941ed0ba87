// SPDX-License-Identifier: Apache-2.0
// Test helpers for runs of vp with a firmware: one vp process a run, its
// stats.json and frames.
#pragma once

#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gfx/output/png.h"
#include "vp_runner.h"

namespace gfx::test {

struct FwRun {
  VpResult result;
  nlohmann::json stats;
  std::filesystem::path dir;  // the --out folder
};

inline std::string firmware_path(const std::string& name) { return std::string(FIRMWARE_DIR) + "/" + name; }

// vp run configs/scenes/SCENE.yaml at FIDELITY with EXTRA, out in a fresh folder.
inline FwRun run_fw(const std::string& scene, const std::string& fidelity, const std::string& extra,
                    const std::string& tag) {
  const std::filesystem::path dir = scratch_dir("fw_" + tag);
  FwRun r;
  r.dir = dir / "o";
  r.result = run_vp(fmt::format("run '{}' --set platform.fidelity={} {} --out '{}'",
                                repo_path("configs/scenes/" + scene + ".yaml"), fidelity, extra, r.dir.string()),
                    dir);
  const std::string s = slurp(r.dir / "stats.json");
  if (!s.empty()) r.stats = nlohmann::json::parse(s);
  return r;
}

inline std::vector<output::RgbImage> frames_of(const FwRun& r) {
  std::vector<output::RgbImage> v;
  const int n = r.stats.is_object() ? r.stats.value("frames", 0) : 0;
  for (int k = 0; k < n; ++k) v.push_back(output::read_png((r.dir / output::frame_file_name(k)).string()));
  return v;
}

// Byte-identical frames, as many of them.
inline void expect_same_frames(const FwRun& a, const FwRun& b, const std::string& what) {
  const auto fa = frames_of(a), fb = frames_of(b);
  ASSERT_EQ(fa.size(), fb.size()) << what;
  ASSERT_FALSE(fa.empty()) << what;
  for (std::size_t k = 0; k < fa.size(); ++k) EXPECT_TRUE(fa[k].rgb == fb[k].rgb) << what << ": frame " << k << " differs";
}

}  // namespace gfx::test
