// TraceRecorder: events in memory, written as Chrome trace-event JSON.
#include "gfx/pipeline/trace_recorder.h"

#include <algorithm>
#include <fstream>
#include <numeric>

#include <nlohmann/json.hpp>

namespace gfx::pipeline {

namespace {
constexpr int kPid = 1;
}

int TraceRecorder::add_stage_track(const std::string& name) {
  const int tid = static_cast<int>(tracks_.size()) + 1;
  tracks_.push_back({tid, name, false});
  return tid;
}

int TraceRecorder::add_fifo_track(const std::string& name) {
  const int tid = static_cast<int>(tracks_.size()) + 1;
  tracks_.push_back({tid, name, true});
  return tid;
}

bool TraceRecorder::room(double ts_us) {
  if (events_.size() < max_events_) return true;
  if (dropped_ == 0) first_dropped_ts_ = ts_us;
  ++dropped_;
  return false;
}

void TraceRecorder::busy(int tid, const char* what, double ts_us, double dur_us, std::uint64_t cycles) {
  if (room(ts_us)) events_.push_back({Kind::busy, tid, what, ts_us, dur_us, cycles});
}

void TraceRecorder::stall_out(int tid, double ts_us, double dur_us, std::uint64_t cycles) {
  if (room(ts_us)) events_.push_back({Kind::stall_out, tid, "stall_out", ts_us, dur_us, cycles});
}

void TraceRecorder::fifo_level(int tid, double ts_us, std::uint64_t level) {
  if (room(ts_us)) events_.push_back({Kind::counter, tid, nullptr, ts_us, 0, level});
}

void TraceRecorder::note(const std::string& key, const std::string& value) { notes_.emplace_back(key, value); }

std::string TraceRecorder::to_json_text() const {
  using nlohmann::json;
  json events = json::array();
  events.push_back({{"name", "process_name"}, {"ph", "M"}, {"pid", kPid}, {"tid", 0},
                    {"args", {{"name", "gfx3d accelerator"}}}});
  for (const Track& t : tracks_) {
    const std::string label = t.fifo ? t.name + " fifo" : t.name;
    events.push_back({{"name", "thread_name"}, {"ph", "M"}, {"pid", kPid}, {"tid", t.tid}, {"args", {{"name", label}}}});
    events.push_back(
        {{"name", "thread_sort_index"}, {"ph", "M"}, {"pid", kPid}, {"tid", t.tid}, {"args", {{"sort_index", t.tid}}}});
  }
  std::vector<std::size_t> order(events_.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return events_[a].ts < events_[b].ts; });
  for (std::size_t i : order) {
    const Event& e = events_[i];
    switch (e.kind) {
      case Kind::busy:
        events.push_back({{"name", e.what}, {"cat", "busy"}, {"ph", "X"}, {"pid", kPid}, {"tid", e.tid},
                          {"ts", e.ts}, {"dur", e.dur}, {"args", {{"cycles", e.value}}}});
        break;
      case Kind::stall_out:
        events.push_back({{"name", e.what}, {"cat", "stall"}, {"ph", "X"}, {"pid", kPid}, {"tid", e.tid},
                          {"ts", e.ts}, {"dur", e.dur}, {"args", {{"cycles", e.value}}}});
        break;
      case Kind::counter:
        events.push_back({{"name", tracks_[static_cast<std::size_t>(e.tid - 1)].name + " fifo"},
                          {"ph", "C"},
                          {"pid", kPid},
                          {"tid", e.tid},
                          {"ts", e.ts},
                          {"args", {{"level", e.value}}}});
        break;
    }
  }
  json other = json::object();
  for (const auto& [k, v] : notes_) other[k] = v;
  other["max_events"] = max_events_;
  other["truncated"] = truncated();
  other["events_dropped"] = dropped_;
  if (truncated()) {
    other["note"] = "recording stopped after max_events events (vp run --trace-max-events); later activity is missing";
    // Last, so the events stay ordered: no later than the last one kept.
    const double last = order.empty() ? first_dropped_ts_ : events_[order.back()].ts;
    events.push_back({{"name", "trace truncated"}, {"ph", "i"}, {"s", "g"}, {"pid", kPid}, {"tid", 0},
                      {"ts", std::max(first_dropped_ts_, last)}});
  }
  json doc = {{"traceEvents", std::move(events)}, {"displayTimeUnit", "ns"}, {"otherData", std::move(other)}};
  return doc.dump();
}

bool TraceRecorder::write(const std::string& path) const {
  std::ofstream out(path, std::ios::binary);
  if (!out) return false;
  out << to_json_text() << '\n';
  return static_cast<bool>(out);
}

}  // namespace gfx::pipeline
