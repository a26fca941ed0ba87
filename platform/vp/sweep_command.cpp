// SPDX-License-Identifier: Apache-2.0
// `vp sweep SWEEP [--out DIR] [-j N] [--resume] [--list] [--merge DIR...] [--point ID]`:
// runs every point of a sweep file (platform/sweep) as its own `vp run`
// child process, N at a time, and writes DIR/results.csv (rows in point
// order) and DIR/plots/*.png. A point that crashes, exits non-zero or passes
// its time limit is recorded as failed with its reason; the others go on.
//
// Beyond one machine: --list prints one self-contained shell command per
// point (`vp sweep SWEEP --point ID --out DIR`, which runs that point and
// leaves DIR/points/ID/result.json); --merge DIR... gathers those results
// into results.csv and the plots, so GNU parallel or a Slurm job array can
// run the points.
//
// Exit status: 0 every point ok; 1 some point failed or is missing; 2 bad input.
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include "cli_checks.h"
#include "commands.h"
#include "log_option.h"
#include "gfx/config/input_error.h"
#include "gfx/output/progress_line.h"
#include "gfx/sweep/plots.h"
#include "gfx/sweep/points.h"
#include "gfx/sweep/process.h"
#include "gfx/sweep/results.h"
#include "gfx/sweep/run_point.h"
#include "gfx/sweep/sweep_file.h"

namespace gfx::vp {

namespace {

namespace fs = std::filesystem;
using namespace gfx::sweep;

struct SweepOptions {
  std::string sweep;
  std::string out_dir;  // default: out/sweeps/<sweep file stem> (--merge: the first DIR)
  int jobs = 0;         // 0: the number of cores
  bool resume = false;
  bool list = false;
  std::vector<std::string> merge;
  std::string point;
  std::vector<std::string> log;  // --log, passed to every point's vp run
};

RunContext run_context(const SweepOptions& o, const std::string& out) {
  return RunContext{self_path(), fs::absolute(out).string(), log_args(o.log)};
}

// "points done, failed, time left" on stderr, only when it is a terminal.
class SweepProgress {
 public:
  SweepProgress(std::size_t total, std::size_t skipped)
      : total_(total), skipped_(skipped), line_(stderr, isatty(fileno(stderr)) != 0), t0_(std::chrono::steady_clock::now()) {}
  // Ends the progress line (before anything else is printed).
  void end() { line_.end(); }
  void draw(std::size_t done, std::size_t failed, std::size_t running) {
    if (!line_.enabled()) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    const std::size_t ran = done - skipped_, left = total_ - done;
    const std::string eta = ran > 0 ? fmt::format("~{:.0f} s left", elapsed / static_cast<double>(ran) * static_cast<double>(left))
                                    : std::string("time left unknown");
    line_.draw(fmt::format("sweep: {}/{} points done, {} failed, {} running, {}", done, total_, failed, running, eta));
  }

 private:
  std::size_t total_, skipped_;
  output::ProgressLine line_;
  std::chrono::steady_clock::time_point t0_;
};

// Ctrl-C (SIGINT) or SIGTERM: no new point starts, the running ones finish
// and are recorded, and vp sweep says how to go on (--resume).
std::atomic<int> g_stop_signal{0};
extern "C" void on_stop_signal(int sig) { g_stop_signal.store(sig); }

std::string default_out(const SweepOptions& o) {
  if (!o.out_dir.empty()) return o.out_dir;
  if (!o.merge.empty()) return o.merge.front();
  return (fs::path("out") / "sweeps" / fs::path(o.sweep).stem()).string();
}

// results.csv and the plots; a summary line; the exit status.
int finish(const SweepFile& s, const std::vector<Point>& points, const std::map<std::string, PointResult>& results,
           const std::string& out, const std::string& what) {
  const std::string csv = (fs::path(out) / "results.csv").string();
  write_results_csv(csv, s, points, results);
  const PlotReport plots = write_plots(s, points, results, out);
  std::size_t ok = 0, bad = 0;
  for (const Point& p : points) {
    auto it = results.find(p.id);
    if (it != results.end() && it->second.ok()) {
      ++ok;
    } else {
      ++bad;
      std::fprintf(stderr, "vp sweep: %s %s: %s\n", p.id.c_str(), it == results.end() ? "missing" : it->second.status.c_str(),
                   it == results.end() ? "no result" : it->second.reason.c_str());
    }
  }
  for (const std::string& problem : plots.problems) std::fprintf(stderr, "vp sweep: %s\n", problem.c_str());
  std::printf("vp sweep: %s: %zu point(s), %zu ok, %zu failed; wrote %s and %zu plot(s) in %s\n", what.c_str(),
              points.size(), ok, bad, csv.c_str(), plots.written.size(), (fs::path(out) / "plots").string().c_str());
  return bad == 0 ? 0 : 1;
}

int list_points(const SweepOptions& o, const SweepFile&, const std::vector<Point>& points, const std::string& out) {
  const std::string sweep = fs::absolute(o.sweep).lexically_normal().string();
  const std::string dir = fs::absolute(out).lexically_normal().string();
  for (const Point& p : points) {
    std::vector<std::string> argv = {self_path(), "sweep", sweep, "--point", p.id, "--out", dir};
    for (const std::string& a : log_args(o.log)) argv.push_back(a);
    std::printf("%s\n", shell_command(argv).c_str());
  }
  return 0;
}

int run_one(const SweepOptions& o, const SweepFile& s, const std::vector<Point>& points, const std::string& out) {
  for (const Point& p : points) {
    if (p.id != o.point) continue;
    const PointResult r = run_point(s, p, run_context(o, out));
    std::printf("vp sweep: %s %s%s (%.3f s); wrote %s\n", p.id.c_str(), r.status.c_str(),
                r.reason.empty() ? "" : (": " + r.reason).c_str(), r.wall_s,
                (fs::path(point_dir(out, p.id)) / "result.json").string().c_str());
    return r.ok() ? 0 : 1;
  }
  std::fprintf(stderr, "vp sweep: --point %s: no such point in %s (it has %s to %s)\n", o.point.c_str(), s.path.c_str(),
               points.front().id.c_str(), points.back().id.c_str());
  return 2;
}

int merge(const SweepOptions& o, const SweepFile& s, const std::vector<Point>& points, const std::string& out) {
  std::map<std::string, PointResult> results;
  for (const Point& p : points) {
    for (const std::string& d : o.merge) {
      for (const fs::path& candidate : {fs::path(point_dir(d, p.id)), fs::path(d) / p.id}) {
        const auto r = read_point_result((candidate / "result.json").string());
        if (r && r->matches(s, p)) {
          results[p.id] = *r;
          break;
        }
      }
      if (results.count(p.id)) break;
    }
    if (!results.count(p.id)) {
      PointResult missing;
      missing.id = p.id;
      missing.values = p.values;
      missing.status = "missing";
      missing.reason = "no result.json for this point in the merged folders";
      results[p.id] = missing;
    }
  }
  std::error_code ec;
  fs::create_directories(out, ec);
  return finish(s, points, results, out, "merged");
}

int run_all(const SweepOptions& o, const SweepFile& s, const std::vector<Point>& points, const std::string& out) {
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) {
    std::fprintf(stderr, "vp sweep: %s: cannot create output directory: %s\n", out.c_str(), ec.message().c_str());
    return 1;
  }
  const std::string csv = (fs::path(out) / "results.csv").string();
  std::map<std::string, PointResult> results;
  std::vector<const Point*> todo;
  if (o.resume) {
    const auto earlier = read_results_csv(csv, s);
    for (const Point& p : points) {
      auto it = earlier.find(p.id);
      if (it != earlier.end() && it->second.ok() && it->second.matches(s, p)) results[p.id] = it->second;
      else todo.push_back(&p);
    }
  } else {
    for (const Point& p : points) todo.push_back(&p);
  }
  const std::size_t skipped = results.size();

  const RunContext ctx = run_context(o, out);
  unsigned jobs = o.jobs > 0 ? static_cast<unsigned>(o.jobs) : std::max(1u, std::thread::hardware_concurrency());
  jobs = static_cast<unsigned>(std::min<std::size_t>(jobs, std::max<std::size_t>(todo.size(), 1)));

  std::mutex m;
  std::condition_variable cv;
  std::size_t next = 0, finished = 0, failed = 0, running = 0;
  write_results_csv(csv, s, points, results);
  auto worker = [&] {
    for (;;) {
      const Point* p = nullptr;
      {
        std::lock_guard<std::mutex> lock(m);
        if (next == todo.size() || g_stop_signal.load() != 0) return;
        p = todo[next++];
        ++running;
      }
      PointResult r = run_point(s, *p, ctx);
      std::lock_guard<std::mutex> lock(m);
      --running;
      // A point the interrupt ended (the terminal's Ctrl-C reaches the
      // children too) is not a result: --resume runs it again.
      if (g_stop_signal.load() == 0 || r.ok()) {
        ++finished;
        failed += !r.ok();
        results[p->id] = std::move(r);
        write_results_csv(csv, s, points, results);  // resumable at any time
      }
      cv.notify_all();
    }
  };

  const auto t0 = std::chrono::steady_clock::now();
  struct sigaction stop {}, old_int{}, old_term{};
  stop.sa_handler = on_stop_signal;
  sigemptyset(&stop.sa_mask);
  sigaction(SIGINT, &stop, &old_int);
  sigaction(SIGTERM, &stop, &old_term);
  SweepProgress progress(points.size(), skipped);
  std::vector<std::thread> pool;
  for (unsigned i = 0; i < jobs && !todo.empty(); ++i) pool.emplace_back(worker);
  {
    std::unique_lock<std::mutex> lock(m);
    while (finished < todo.size() && !(g_stop_signal.load() != 0 && running == 0)) {
      progress.draw(skipped + finished, failed, running);
      cv.wait_for(lock, std::chrono::milliseconds(200));
    }
    progress.draw(skipped + finished, failed, running);
  }
  for (auto& t : pool) t.join();
  progress.end();
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
  if (const int sig = g_stop_signal.load(); sig != 0 && finished < todo.size()) {
    write_results_csv(csv, s, points, results);
    std::size_t ok = 0;
    for (const auto& [id, r] : results) ok += r.ok();
    std::fprintf(stderr,
                 "vp sweep: interrupted (%s) with %zu of %zu points done; %s has them. To run the rest: %s --resume\n",
                 sig == SIGINT ? "Ctrl-C" : "SIGTERM", ok, points.size(), csv.c_str(),
                 shell_command({"vp", "sweep", o.sweep, "--out", out}).c_str());
    return 128 + sig;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return finish(s, points, results, out,
                fmt::format("{} run, {} resumed, {} job(s), {:.1f} s", todo.size(), skipped, jobs, wall));
}

int sweep_command(const SweepOptions& o) {
  const int modes = static_cast<int>(o.list) + static_cast<int>(!o.merge.empty()) + static_cast<int>(!o.point.empty());
  if (modes > 1 || (o.resume && modes > 0)) {
    std::fprintf(stderr, "vp sweep: command line: --list, --merge, --point and --resume exclude each other\n");
    return 2;
  }
  if (!apply_log(o.log, "sweep")) return 2;  // checked here, applied in each point's vp run
  SweepFile s;
  try {
    s = load_sweep(o.sweep);
  } catch (const config::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  const std::vector<Point> points = expand_points(s);
  const std::string out = default_out(o);
  if (o.list) return list_points(o, s, points, out);
  if (!o.point.empty()) return run_one(o, s, points, out);
  if (!o.merge.empty()) return merge(o, s, points, out);
  return run_all(o, s, points, out);
}

}  // namespace

Command register_sweep(CLI::App& app) {
  auto opts = std::make_shared<SweepOptions>();
  CLI::App* cmd = app.add_subcommand("sweep", "Run a sweep file's points in parallel; write results.csv and plots");
  cmd->add_option("sweep", opts->sweep, "Sweep file (YAML: base, grid, zip, metrics, ...)")->required();
  cmd->add_option("--out", opts->out_dir, "Output directory (default: out/sweeps/<sweep name>; --merge: the first DIR)");
  cmd->add_option("-j,--jobs", opts->jobs, "Points run at once (default: the number of cores)")
      ->check(count_at_least(1));
  cmd->add_flag("--resume", opts->resume, "Skip the points that results.csv already has with status ok");
  cmd->add_flag("--list", opts->list, "Print one self-contained shell command per point (for GNU parallel, Slurm)");
  cmd->add_option("--merge", opts->merge, "Gather the points' results found in these folders into results.csv")
      ->expected(1, -1);
  cmd->add_option("--point", opts->point, "Run only this point (what --list prints); leaves points/ID/result.json");
  add_log_option(cmd, opts->log, "given to every point's vp run, whose log lines are in its points/ID/stderr.txt");
  cmd->footer(
      "Examples:\n"
      "  vp sweep configs/sweeps/clipper_pipelining.yaml -j 2\n"
      "  vp sweep configs/sweeps/sys_clock.yaml --list | parallel     (then: vp sweep ... --merge DIR)\n"
      "A sweep file sets config keys (vp keys [PATTERN]; '*' for one part of a path) and names stats.json\n"
      "fields as metrics (docs/stats.md, docs/sweeps.md).");
  return Command{cmd, [opts] { return sweep_command(*opts); }};
}

}  // namespace gfx::vp
