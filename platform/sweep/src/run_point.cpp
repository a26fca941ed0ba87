// SPDX-License-Identifier: Apache-2.0
#include "gfx/sweep/run_point.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

#include <fmt/format.h>

#include "gfx/config/config.h"
#include "gfx/config/processor_keys.h"
#include "gfx/output/png.h"
#include "gfx/sweep/metrics.h"
#include "gfx/sweep/process.h"

namespace gfx::sweep {

namespace fs = std::filesystem;
using nlohmann::json;

std::vector<std::string> vp_run_argv(const SweepFile& s, const Point& p, const RunContext& ctx,
                                     const std::string& out, const std::vector<std::string>& extra) {
  std::vector<std::string> argv = {ctx.vp, "run", s.base};
  for (const std::string& o : p.overrides(s)) argv.insert(argv.end(), {"--set", o});
  for (const std::string& o : extra) argv.insert(argv.end(), {"--set", o});
  argv.insert(argv.end(), ctx.vp_args.begin(), ctx.vp_args.end());
  argv.insert(argv.end(), {"--out", out});
  return argv;
}

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

// One `vp run` into `out`; "" on success, else why not.
std::string run_once(const std::vector<std::string>& argv, const fs::path& out, double time_limit_s, double& wall_s) {
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) return fmt::format("cannot create {}: {}", out.string(), ec.message());
  const fs::path so = out / "stdout.txt", se = out / "stderr.txt";
  const ProcessOutcome o = run_process(argv, so.string(), se.string(), time_limit_s);
  wall_s = o.wall_s;
  if (o.ok()) return "";
  return failure_reason(o, slurp(se), time_limit_s);
}

std::optional<json> read_stats(const fs::path& dir, std::string& why) {
  const fs::path p = dir / "stats.json";
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) {
    why = "vp run exited 0 but wrote no stats.json";
    return std::nullopt;
  }
  try {
    return json::parse(slurp(p));
  } catch (const json::exception& e) {
    why = std::string("stats.json is not JSON: ") + e.what();
    return std::nullopt;
  }
}

std::set<std::string> frame_files(const fs::path& dir) {
  std::set<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.size() > 10 && n.compare(0, 6, "frame_") == 0 && n.compare(n.size() - 4, 4, ".png") == 0) names.insert(n);
  }
  return names;
}

}  // namespace

std::uint64_t pixels_differing(const std::string& dir_a, const std::string& dir_b) {
  const std::set<std::string> a = frame_files(dir_a), b = frame_files(dir_b);
  std::set<std::string> all = a;
  all.insert(b.begin(), b.end());
  std::uint64_t differing = 0;
  for (const std::string& name : all) {
    if (!a.count(name) || !b.count(name)) {
      const output::RgbImage img = output::read_png((fs::path(a.count(name) ? dir_a : dir_b) / name).string());
      differing += static_cast<std::uint64_t>(img.width) * static_cast<std::uint64_t>(img.height);
      continue;
    }
    const output::RgbImage ia = output::read_png((fs::path(dir_a) / name).string());
    const output::RgbImage ib = output::read_png((fs::path(dir_b) / name).string());
    if (ia.width != ib.width || ia.height != ib.height) {
      differing += static_cast<std::uint64_t>(std::max(ia.width * ia.height, ib.width * ib.height));
      continue;
    }
    for (std::size_t i = 0; i + 2 < ia.rgb.size(); i += 3)
      differing += ia.rgb[i] != ib.rgb[i] || ia.rgb[i + 1] != ib.rgb[i + 1] || ia.rgb[i + 2] != ib.rgb[i + 2];
  }
  return differing;
}

PointResult run_point(const SweepFile& s, const Point& p, const RunContext& ctx) {
  PointResult r;
  r.id = p.id;
  r.values = p.values;
  for (const std::string& m : s.metrics) r.metrics[m] = "";
  const fs::path dir = point_dir(ctx.out_dir, p.id);
  std::error_code ec;
  fs::remove_all(dir, ec);  // no stale frames, stats or result from an earlier run
  fs::create_directories(dir, ec);

  auto finish = [&](std::string status, std::string reason) {
    r.status = std::move(status);
    r.reason = std::move(reason);
    r.wall_s = median(r.wall_runs);
    try {
      write_point_result((dir / "result.json").string(), r);
    } catch (const std::exception& e) {
      if (r.ok()) r.status = "failed", r.reason = e.what();
    }
    return r;
  };

  config::Config cfg;
  try {
    cfg = config::load_config(s.base, p.overrides(s));
  } catch (const config::InputError& e) {
    return finish("failed", std::string("bad input: ") + e.what());
  }

  std::optional<json> stats;
  std::vector<double> sim_walls;  // each run's own wall_s (stats.json)
  std::string why;
  for (int k = 0; k < s.repeat; ++k) {
    double wall = 0.0;
    why = run_once(vp_run_argv(s, p, ctx, dir.string()), dir, s.time_limit_s, wall);
    r.wall_runs.push_back(wall);
    if (why.empty() && !(stats = read_stats(dir, why))) why = why.empty() ? "no stats" : why;
    if (!why.empty()) return finish("failed", s.repeat > 1 ? fmt::format("run {}: {}", k + 1, why) : why);
    sim_walls.push_back(stats->value("wall_s", 0.0));
  }
  // With repeats, stats.json's wall_s (and speed_ratio from it) is their median too.
  if (s.repeat > 1) (*stats)["wall_s"] = median(sim_walls);

  MetricInputs in;
  in.stats = &*stats;
  in.config = &cfg;

  if (needs_timing_reference(s.metrics)) {
    if (config::fidelity_name(cfg.platform.fidelity) == s.timing_reference) {
      in.reference_sim_time_ns = stats->value("sim_time_ns", 0.0);
    } else {
      const fs::path ref = dir / ("timing_reference_" + s.timing_reference);
      double wall = 0.0;
      why = run_once(vp_run_argv(s, p, ctx, ref.string(), {"platform.fidelity=" + s.timing_reference}), ref,
                     s.time_limit_s, wall);
      if (!why.empty()) return finish("failed", "timing reference run (" + s.timing_reference + "): " + why);
      const std::optional<json> ref_stats = read_stats(ref, why);
      if (!ref_stats) return finish("failed", "timing reference run (" + s.timing_reference + "): " + why);
      in.reference_sim_time_ns = ref_stats->value("sim_time_ns", 0.0);
    }
  }
  if (needs_double_reference(s.metrics)) {
    if (cfg.platform.fidelity == config::Fidelity::reference && cfg.platform.number_format == numeric::Format::float64) {
      in.pixels_differing = 0;
    } else {
      const fs::path ref = dir / "reference_double";
      double wall = 0.0;
      // No processor at reference: the point's platform.cpu.* go back to
      // their defaults (the frames do not depend on them).
      std::vector<std::string> set = {"platform.fidelity=reference", "platform.number_format=double"};
      for (const std::string& d : config::processor_default_overrides()) set.push_back(d);
      why = run_once(vp_run_argv(s, p, ctx, ref.string(), set), ref, s.time_limit_s, wall);
      if (!why.empty()) return finish("failed", "reference run in double: " + why);
      try {
        in.pixels_differing = pixels_differing(dir.string(), ref.string());
      } catch (const std::exception& e) {
        return finish("failed", std::string("comparing frames with reference in double: ") + e.what());
      }
    }
  }
  for (const std::string& m : s.metrics) r.metrics[m] = evaluate_metric(m, in);
  return finish("ok", "");
}

}  // namespace gfx::sweep
