// SPDX-License-Identifier: Apache-2.0
#include "gfx/sweep/results.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include <fmt/format.h>

namespace gfx::sweep {

namespace fs = std::filesystem;
using nlohmann::json;

bool PointResult::matches(const SweepFile& s, const Point& p) const {
  if (id != p.id || values != p.values) return false;
  for (const std::string& m : s.metrics)
    if (!metrics.count(m)) return false;
  return true;
}

json to_json(const PointResult& r) {
  json values = json::array();
  for (const auto& [k, v] : r.values) values.push_back({k, v});
  return {{"point", r.id},   {"values", values}, {"metrics", r.metrics}, {"status", r.status},
          {"reason", r.reason}, {"wall_s", r.wall_s}, {"wall_runs", r.wall_runs}};
}

PointResult point_result_from_json(const json& j) {
  try {
    PointResult r;
    r.id = j.at("point").get<std::string>();
    for (const json& kv : j.at("values")) r.values.emplace_back(kv.at(0).get<std::string>(), kv.at(1).get<std::string>());
    r.metrics = j.at("metrics").get<std::map<std::string, std::string>>();
    r.status = j.at("status").get<std::string>();
    r.reason = j.at("reason").get<std::string>();
    r.wall_s = j.at("wall_s").get<double>();
    r.wall_runs = j.at("wall_runs").get<std::vector<double>>();
    return r;
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string("not a point result: ") + e.what());
  }
}

std::string point_dir(const std::string& out_dir, const std::string& id) {
  return (fs::path(out_dir) / "points" / id).string();
}

namespace {

void write_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) throw std::runtime_error(fmt::format("{}: cannot open for writing", tmp));
    f << text;
    if (!f) throw std::runtime_error(fmt::format("{}: write failed", tmp));
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(fmt::format("{}: cannot rename to {}: {}", tmp, path, ec.message()));
}

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

}  // namespace

void write_point_result(const std::string& path, const PointResult& r) { write_atomically(path, to_json(r).dump(2) + "\n"); }

std::optional<PointResult> read_point_result(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return std::nullopt;
  try {
    return point_result_from_json(json::parse(slurp(path)));
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false, any = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') field += '"', ++i;
      else if (c == '"') quoted = false;
      else field += c;
    } else if (c == '"') {
      quoted = any = true;
    } else if (c == ',') {
      row.push_back(std::move(field));
      field.clear();
      any = true;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      if (any || !field.empty()) {
        row.push_back(std::move(field));
        rows.push_back(std::move(row));
      }
      row.clear();
      field.clear();
      any = false;
    } else {
      field += c;
      any = true;
    }
  }
  if (any || !field.empty()) {
    row.push_back(std::move(field));
    rows.push_back(std::move(row));
  }
  return rows;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string results_csv(const SweepFile& s, const std::vector<Point>& points,
                        const std::map<std::string, PointResult>& results) {
  std::vector<std::string> header = {"point"};
  for (const std::string& k : s.swept_keys()) header.push_back(k);
  for (const std::string& m : s.metrics) header.push_back(m);
  for (const char* c : {"status", "reason", "point_wall_s"}) header.emplace_back(c);
  auto line = [](const std::vector<std::string>& fields) {
    std::string l;
    for (std::size_t i = 0; i < fields.size(); ++i) l += (i ? "," : "") + csv_field(fields[i]);
    return l + "\n";
  };
  std::string text = line(header);
  for (const Point& p : points) {
    auto it = results.find(p.id);
    if (it == results.end()) continue;
    const PointResult& r = it->second;
    std::vector<std::string> row = {p.id};
    for (const auto& kv : p.values) row.push_back(kv.second);
    for (const std::string& m : s.metrics) {
      auto mv = r.metrics.find(m);
      row.push_back(mv == r.metrics.end() ? "" : mv->second);
    }
    row.push_back(r.status);
    row.push_back(r.reason);
    row.push_back(fmt::format("{:.3f}", r.wall_s));
    text += line(row);
  }
  return text;
}

void write_results_csv(const std::string& path, const SweepFile& s, const std::vector<Point>& points,
                       const std::map<std::string, PointResult>& results) {
  write_atomically(path, results_csv(s, points, results));
}

std::map<std::string, PointResult> read_results_csv(const std::string& path, const SweepFile& s) {
  std::map<std::string, PointResult> out;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return out;
  const auto rows = parse_csv(slurp(path));
  if (rows.empty()) return out;
  const std::vector<std::string>& header = rows.front();
  auto column = [&](const std::string& name) -> int {
    auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  };
  const int id_col = column("point"), status_col = column("status"), reason_col = column("reason"),
            wall_col = column("point_wall_s");
  if (id_col < 0 || status_col < 0) return out;
  const std::vector<std::string> keys = s.swept_keys();
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const auto& row = rows[r];
    if (row.size() != header.size()) continue;
    PointResult pr;
    pr.id = row[id_col];
    bool fits = true;
    for (const std::string& k : keys) {
      const int c = column(k);
      if (c < 0) fits = false;
      else pr.values.emplace_back(k, row[c]);
    }
    if (!fits) continue;
    for (const std::string& m : s.metrics)
      if (const int c = column(m); c >= 0) pr.metrics[m] = row[c];
    pr.status = row[status_col];
    if (reason_col >= 0) pr.reason = row[reason_col];
    if (wall_col >= 0) {
      try {
        pr.wall_s = std::stod(row[wall_col]);
      } catch (const std::exception&) {
        pr.wall_s = 0.0;
      }
    }
    out[pr.id] = std::move(pr);
  }
  return out;
}

}  // namespace gfx::sweep
