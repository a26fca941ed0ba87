// SPDX-License-Identifier: Apache-2.0
#include "gfx/sweep/plots.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>

#include <fmt/format.h>

#include "gfx/sweep/metrics.h"
#include "gfx/sweep/process.h"

namespace gfx::sweep {

namespace fs = std::filesystem;

std::string plot_name(const std::string& metric) {
  std::string n = metric;
  for (char& c : n)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-')) c = '_';
  return n;
}

namespace {

std::optional<double> as_number(const std::string& t) {
  if (t.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (*end != '\0' || !std::isfinite(v)) return std::nullopt;
  return v;
}

// A gnuplot single-quoted string (no escapes; '' is a quote).
std::string gq(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

std::string axis_label(const std::string& name, const std::string& unit) {
  return unit.empty() ? name : name + " (" + unit + ")";
}

// Short names for the legend: a key's last part, or the whole key where two
// legend keys share their last part.
std::vector<std::string> legend_names(const std::vector<std::string>& keys) {
  std::vector<std::string> out;
  for (const std::string& k : keys) {
    const std::size_t dot = k.rfind('.');
    out.push_back(dot == std::string::npos ? k : k.substr(dot + 1));
  }
  for (std::size_t i = 0; i < out.size(); ++i)
    for (std::size_t j = 0; j < out.size(); ++j)
      if (i != j && out[i] == out[j]) out[i] = keys[i];
  return out;
}

bool power_of_two(double v) {
  if (v <= 0 || v != std::floor(v)) return false;
  const auto n = static_cast<unsigned long long>(v);
  return (n & (n - 1)) == 0;
}

}  // namespace

PlotReport write_plots(const SweepFile& s, const std::vector<Point>& points,
                       const std::map<std::string, PointResult>& results, const std::string& out_dir) {
  PlotReport report;
  if (s.dimensions.empty()) {
    report.problems.push_back("no plots: the sweep varies no key");
    return report;
  }
  const fs::path plots = fs::absolute(fs::path(out_dir) / "plots");
  std::error_code ec;
  fs::create_directories(plots, ec);
  if (ec) {
    report.problems.push_back(fmt::format("no plots: cannot create {}: {}", plots.string(), ec.message()));
    return report;
  }

  const SweptKey& xkey = s.dimensions.front().keys.front();
  std::vector<std::optional<double>> xnum;
  bool x_numeric = true;
  for (const std::string& v : xkey.values) {
    xnum.push_back(as_number(v));
    x_numeric = x_numeric && xnum.back().has_value();
  }

  // Series: one per combination of the other dimensions' values, in point order.
  std::vector<std::string> other_keys;
  for (std::size_t d = 1; d < s.dimensions.size(); ++d) other_keys.push_back(s.dimensions[d].keys.front().key);
  const std::vector<std::string> short_keys = legend_names(other_keys);
  std::map<std::vector<std::size_t>, std::size_t> series_of;
  std::vector<std::string> series_labels;
  std::vector<std::size_t> point_series(points.size());
  for (const Point& p : points) {
    const std::vector<std::size_t> rest(p.coords.begin() + 1, p.coords.end());
    auto [it, fresh] = series_of.emplace(rest, series_labels.size());
    if (fresh) {
      std::string label;
      for (std::size_t d = 1; d < s.dimensions.size(); ++d)
        label += (label.empty() ? "" : ", ") + short_keys[d - 1] + "=" + s.dimensions[d].keys.front().values[p.coords[d]];
      series_labels.push_back(label);
    }
    point_series[p.index] = it->second;
  }

  std::vector<std::string> metrics = s.metrics;
  metrics.push_back("point_wall_s");
  for (const std::string& metric : metrics) {
    // (series, x position, y text) of each point with a value.
    struct Sample {
      std::size_t series;
      std::size_t x;
      std::string y;
    };
    std::vector<Sample> samples;
    for (const Point& p : points) {
      auto it = results.find(p.id);
      if (it == results.end() || !it->second.ok()) continue;
      std::string y;
      if (metric == "point_wall_s") {
        y = fmt::format("{:.3f}", it->second.wall_s);
      } else if (auto m = it->second.metrics.find(metric); m != it->second.metrics.end()) {
        y = m->second;
      }
      if (!y.empty()) samples.push_back({point_series[p.index], p.coords.front(), y});
    }
    if (samples.empty()) {
      report.problems.push_back("no plot of " + metric + ": no point has a value");
      continue;
    }
    bool y_numeric = true;
    double y_min = HUGE_VAL;
    for (const Sample& smp : samples) {
      const auto v = as_number(smp.y);
      y_numeric = y_numeric && v.has_value();
      if (v) y_min = std::min(y_min, *v);
    }
    std::vector<std::string> categories;  // y categories, in order of first appearance
    auto category = [&](const std::string& y) {
      auto it = std::find(categories.begin(), categories.end(), y);
      if (it != categories.end()) return static_cast<std::size_t>(it - categories.begin());
      categories.push_back(y);
      return categories.size() - 1;
    };

    const std::string name = plot_name(metric);
    const fs::path dat = plots / (name + ".dat"), gp = plots / (name + ".gp"), png = plots / (name + ".png");
    std::vector<std::pair<std::size_t, std::string>> blocks;  // (index in .dat, label)
    {
      std::ofstream f(dat);
      f << "# " << metric << " against " << xkey.key << ": x\ty\tx value\n";
      std::size_t block = 0;
      for (std::size_t si = 0; si < series_labels.size(); ++si) {
        std::string rows;
        for (const Sample& smp : samples) {
          if (smp.series != si) continue;
          const std::string x = x_numeric ? format_number(*xnum[smp.x]) : std::to_string(smp.x);
          const std::string y = y_numeric ? smp.y : std::to_string(category(smp.y));
          rows += x + "\t" + y + "\t" + xkey.values[smp.x] + "\n";
        }
        if (rows.empty()) continue;
        f << "# " << (series_labels[si].empty() ? metric : series_labels[si]) << "\n" << rows << "\n\n";
        blocks.emplace_back(block++, series_labels[si]);
      }
    }

    std::string g;
    g += "set terminal pngcairo size 900,560 noenhanced font 'sans,10'\n";
    g += "set output " + gq(png.string()) + "\n";
    g += "set datafile separator \"\\t\"\n";
    g += "set title " + gq(metric + " against " + xkey.key + " (" + fs::path(s.path).filename().string() + ")") + "\n";
    g += "set xlabel " + gq(axis_label(xkey.key, key_unit(xkey.key))) + "\n";
    g += "set ylabel " + gq(axis_label(metric, metric_unit(metric))) + "\n";
    g += "set grid\nset key outside right top title " + gq(other_keys.empty() ? "" : "lines:") + "\n";
    if (x_numeric) {
      double lo = HUGE_VAL, hi = -HUGE_VAL;
      bool pow2 = true;
      for (const auto& v : xnum) lo = std::min(lo, *v), hi = std::max(hi, *v), pow2 = pow2 && power_of_two(*v);
      const bool log = lo > 0 && hi / lo >= 16;
      if (log) g += pow2 ? "set logscale x 2\n" : "set logscale x 10\n";
      // A margin either side, so the first and last points and tics stand clear of the border.
      if (log) g += fmt::format("set xrange [{}:{}]\n", lo / 1.3, hi * 1.3);
      else if (hi > lo) g += fmt::format("set xrange [{}:{}]\n", lo - 0.05 * (hi - lo), hi + 0.05 * (hi - lo));
      if (xnum.size() <= 16) {
        std::string tics;
        for (const auto& v : xnum) tics += (tics.empty() ? "" : ", ") + format_number(*v);
        g += "set xtics (" + tics + ")\n";
      }
      if (lo == hi) g += fmt::format("set xrange [{}:{}]\n", lo - 1, hi + 1);
    } else {
      std::string tics;
      for (std::size_t i = 0; i < xkey.values.size(); ++i)
        tics += (i ? ", " : "") + gq(xkey.values[i]) + " " + std::to_string(i);
      g += "set xtics (" + tics + ")\n";
      g += fmt::format("set xrange [-0.5:{}]\n", static_cast<double>(xkey.values.size()) - 0.5);
    }
    if (!y_numeric) {
      std::string tics;
      for (std::size_t i = 0; i < categories.size(); ++i) tics += (i ? ", " : "") + gq(categories[i]) + " " + std::to_string(i);
      g += "set ytics (" + tics + ")\n";
      g += fmt::format("set yrange [-0.5:{}]\n", static_cast<double>(categories.size()) - 0.5);
    } else if (y_min >= 0) {
      g += "set yrange [0:*]\n";
    }
    static const int kPointTypes[] = {7, 5, 9, 11, 13};  // filled circle, square, triangles, diamond
    std::string plot;
    for (const auto& [index, label] : blocks)
      plot += (plot.empty() ? "plot " : ", \\\n     ") + gq(dat.string()) + fmt::format(" index {} using 1:2", index) +
              fmt::format(" with linespoints lw 2 pt {} ps 1.3 title ", kPointTypes[index % 5]) + gq(label.empty() ? metric : label);
    g += plot + "\n";
    {
      std::ofstream f(gp);
      f << g;
    }
    const fs::path log = plots / (name + ".log");
    const ProcessOutcome o = run_process({"gnuplot", gp.string()}, "/dev/null", log.string(), 60.0);
    if (!o.ok()) {
      std::ifstream lf(log);
      const std::string text((std::istreambuf_iterator<char>(lf)), {});
      report.problems.push_back("no plot of " + metric + ": gnuplot " + failure_reason(o, text, 60.0));
      continue;
    }
    fs::remove(log, ec);
    report.written.push_back(png.string());
  }
  return report;
}

}  // namespace gfx::sweep
