// SPDX-License-Identifier: Apache-2.0
// The trace writer alone: with a buffer of a few events it spills sorted
// runs and merges them, and the file is still one stable sort by time; the
// window, the track filter and the event cap keep what they say; items are
// named by what the stage works on.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include <nlohmann/json.hpp>

#include "gfx/pipeline/trace_recorder.h"

namespace gfx::pipeline {
namespace {

using nlohmann::json;

std::vector<json> timed_events(const json& t) {
  std::vector<json> out;
  for (const json& e : t.at("traceEvents"))
    if (e.at("ph") != "M") out.push_back(e);
  return out;
}

TEST(TraceRecorder, SpilledRunsMergeIntoOneStableSortByTime) {
  TraceOptions o;
  o.buffer_events = 16;  // 1,000 events: 62 spilled runs and a rest
  TraceRecorder r(o);
  const int a = r.add_stage_track("world"), b = r.add_fifo_track("world");
  std::mt19937 rng(7);
  std::vector<std::pair<double, int>> recorded;  // (ts, order) of the counters
  for (int i = 0; i < 1000; ++i) {
    const double ts = static_cast<double>(rng() % 200) * 0.5;  // many equal times, any order
    if (i % 2) {
      r.fifo_level(b, ts, static_cast<std::uint64_t>(i));  // the level says the order it was recorded in
      recorded.emplace_back(ts, i);
    } else {
      r.busy(a, "item", ts, 0.25, 1);
    }
  }
  const json t = json::parse(r.to_json_text());
  const std::vector<json> ev = timed_events(t);
  ASSERT_EQ(ev.size(), 1000u);
  std::stable_sort(recorded.begin(), recorded.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::size_t k = 0;
  for (std::size_t i = 0; i < ev.size(); ++i) {
    if (i > 0) {
      EXPECT_LE(ev[i - 1].at("ts").get<double>(), ev[i].at("ts").get<double>());
    }
    if (ev[i].at("ph") == "C") {
      EXPECT_EQ(ev[i].at("args").at("level").get<int>(), recorded[k].second) << "same-time events keep their order";
      ++k;
    }
  }
  EXPECT_EQ(k, recorded.size());
}

TEST(TraceRecorder, ItemsAreNamedByTheirNounAndNumber) {
  TraceOptions o;
  o.item_nouns = {{"rasterizer", "line"}};
  TraceRecorder r(o);
  const int clip = r.add_stage_track("clipper"), rast = r.add_stage_track("rasterizer");
  r.busy(rast, "frame_start", 0, 5, 10);
  r.busy(rast, "item", 5, 1, 2);
  r.busy(rast, "item", 6, 1, 2);
  r.busy(clip, "item", 1, 1, 2);
  std::vector<std::string> names;
  for (const json& e : timed_events(json::parse(r.to_json_text()))) names.push_back(e.at("name"));
  EXPECT_EQ(names, (std::vector<std::string>{"frame_start", "item 0", "line 0", "line 1"}));
}

TEST(TraceRecorder, WindowKeepsWhatOverlapsItAndTheLevelsItOpensWith) {
  TraceOptions o;
  o.window_start_us = 10;
  o.window_end_us = 20;
  TraceRecorder r(o);
  const int s = r.add_stage_track("view"), f = r.add_fifo_track("view"), g = r.add_fifo_track("screen");
  r.fifo_level(f, 1, 3);
  r.fifo_level(g, 2, 5);
  r.fifo_level(g, 4, 6);
  r.busy(s, "item", 0, 5, 1);    // ends before: out
  r.busy(s, "item", 8, 4, 1);    // overlaps the start: in
  r.fifo_level(f, 12, 2);        // in; the levels at 10 come with it
  r.busy(s, "item", 19, 4, 1);   // overlaps the end: in
  r.busy(s, "item", 21, 1, 1);   // after: out
  r.fifo_level(f, 25, 0);        // after: out
  std::vector<std::string> got;
  for (const json& e : timed_events(json::parse(r.to_json_text())))
    got.push_back(e.at("ph").get<std::string>() + "@" + std::to_string(e.at("ts").get<int>()) +
                  (e.at("ph") == "C" ? "=" + std::to_string(e.at("args").at("level").get<int>()) : ""));
  EXPECT_EQ(got, (std::vector<std::string>{"X@8", "C@10=3", "C@10=6", "C@12=2", "X@19"}));
}

TEST(TraceRecorder, TrackFilterAndCap) {
  TraceOptions o;
  o.stages = {"clipper", "zbt"};
  o.max_events = 3;
  TraceRecorder r(o);
  const int world = r.add_stage_track("world"), clip = r.add_stage_track("clipper");
  const int zr = r.add_track("zbt rasterizer"), cpu = r.add_track("cpu");
  for (int i = 0; i < 3; ++i) {
    r.busy(world, "item", i, 1, 1);
    r.slice(cpu, "bus write", "VERTEX_X", i, 1);
    r.busy(clip, "item", i, 1, 1);
    r.slice(zr, "zbt", "write", i + 0.5, 1, 4, "conflict_cycles", 0);
  }
  EXPECT_EQ(r.events(), 3u);
  EXPECT_EQ(r.dropped(), 3u);
  EXPECT_TRUE(r.truncated());
  EXPECT_DOUBLE_EQ(r.first_dropped_us(), 1.5);
  EXPECT_EQ(r.cut_note(40).rfind("cut after 3 events (--trace-max-events): it covers 0.002 of 0.040 ms", 0), 0u)
      << r.cut_note(40);
  const json t = json::parse(r.to_json_text());
  std::set<std::string> tracks;
  for (const json& e : t.at("traceEvents"))
    if (e.at("name") == "thread_name") tracks.insert(e.at("args").at("name").get<std::string>());
  EXPECT_EQ(tracks, (std::set<std::string>{"clipper", "zbt rasterizer"}));
  std::vector<std::string> names;
  for (const json& e : timed_events(t)) names.push_back(e.at("name"));
  EXPECT_EQ(names, (std::vector<std::string>{"item 0", "write x4", "item 1", "trace truncated"}));
  EXPECT_TRUE(t.at("otherData").at("truncated").get<bool>());
  EXPECT_EQ(t.at("otherData").at("events_dropped"), 3);
}

}  // namespace
}  // namespace gfx::pipeline
