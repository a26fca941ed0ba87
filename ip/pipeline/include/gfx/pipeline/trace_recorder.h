// SPDX-License-Identifier: Apache-2.0
// Per-stage activity in the Chrome trace-event JSON format (chrome://tracing,
// Perfetto's viewer): one track (tid) per stage with "X" complete events for
// its busy and stalled intervals, one counter ("C") per FIFO for its level,
// free tracks for other units (the CPU's bus accesses, the ZBT's grants),
// and thread_name metadata naming every track. Plain C++ (no SystemC): the
// caller gives times in microseconds. Fed by the stage shell at fidelity
// `at` and by the clocked driver at `cycle`; written by `vp run --trace`.
//
// Memory is bounded: events are kept in a buffer of a fixed size; a full
// buffer is sorted by time and spilled to a temporary file, and finish()
// merges the spilled runs into the output, so the file is ordered by time
// (same-time events in the order they were recorded) whatever its length.
//
// What is kept: events that overlap the window [window_start_us,
// window_end_us] (a FIFO's level at the window's start is given there), on
// the tracks the stage filter names (all when it is empty), up to
// max_events; after that recording stops, the file says so in "otherData"
// (truncated, max_events, events_dropped, first_dropped_us) and with an
// instant event "trace truncated", and cut_note() says it for stderr.
// About 110 bytes of JSON an event.
//
// A stage's busy intervals for items are named by what the stage works on:
// "<noun> <n>", n counting from 0 the items the stage took in the run, the
// noun "vertex" or "line" (TraceOptions::item_nouns, by track name).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace gfx::pipeline {

struct TraceOptions {
  std::size_t max_events = 10'000'000;
  double window_start_us = 0.0;
  double window_end_us = std::numeric_limits<double>::infinity();
  // Track names to keep (a FIFO's is its stage's; "zbt" keeps every "zbt
  // <port>" track); empty: every track.
  std::vector<std::string> stages;
  // The noun of a stage's items, by track name ("rasterizer": "line"); others "item".
  std::map<std::string, std::string> item_nouns;
  std::size_t buffer_events = 1 << 18;  // events in memory before a spill
};

class TraceRecorder {
 public:
  static constexpr std::size_t kDefaultMaxEvents = 10'000'000;

  explicit TraceRecorder(std::size_t max_events = kDefaultMaxEvents);
  explicit TraceRecorder(const TraceOptions& options);
  ~TraceRecorder();
  TraceRecorder(const TraceRecorder&) = delete;
  TraceRecorder& operator=(const TraceRecorder&) = delete;

  // A track: a stage (busy / stall intervals), a FIFO (its level) or a free
  // track (slices). Tracks show in the order they were added. Returns the
  // track's tid.
  int add_stage_track(const std::string& name);
  int add_fifo_track(const std::string& name);
  int add_track(const std::string& name);

  // A busy interval of a stage: `what` the token was ("item",
  // "frame_start", "frame_end", ...: static strings); `cycles` of the
  // stage's clock.
  void busy(int tid, const char* what, double ts_us, double dur_us, std::uint64_t cycles);
  // The stage held a result the next stage had no room for.
  void stall_out(int tid, double ts_us, double dur_us, std::uint64_t cycles);
  // A FIFO's level from ts_us on (recorded when it changes).
  void fifo_level(int tid, double ts_us, std::uint64_t level);
  // A slice on a free track: `category` and `name` static strings; `count`
  // (if not 0) is appended to the name ("write x38400") and `value` is the
  // slice's argument `value_name` (nullptr: none).
  void slice(int tid, const char* category, const char* name, double ts_us, double dur_us, std::uint64_t count = 0,
             const char* value_name = nullptr, std::uint64_t value = 0);

  // Free-form facts for "otherData" (fidelity, clock periods, ...).
  void note(const std::string& key, const std::string& value);

  std::size_t events() const { return kept_; }
  std::size_t dropped() const { return dropped_; }
  bool truncated() const { return dropped_ > 0; }
  double first_dropped_us() const { return first_dropped_ts_; }
  double last_kept_us() const { return last_kept_ts_; }
  // For stderr when truncated: how far the trace goes and what to do.
  std::string cut_note(double run_end_us) const;

  // The trace as JSON text, or into a file. Either ends the recording: call
  // once. write() returns false if the file could not be written.
  std::string to_json_text();
  bool write(const std::string& path);

 private:
  enum class Kind : std::uint8_t { busy, stall_out, counter, slice };
  struct Event {
    Kind kind;
    int tid;
    const char* what;  // static strings only
    const char* category;    // slices
    const char* value_name;  // slices: the argument's name, or nullptr
    double ts, dur;
    std::uint64_t value;  // cycles (busy, stall_out), level (counter), the argument (slice)
    std::uint64_t index;  // the item's number (busy items), a count (slice); ~0: none
  };
  struct Track {
    int tid;
    std::string name;
    enum class Type : std::uint8_t { stage, fifo, free } type;
    bool shown;
    std::string noun;
    std::uint64_t items = 0;
    bool has_pending_level = false;  // a level before the window starts
    std::uint64_t pending_level = 0;
  };
  int add(const std::string& name, Track::Type type);
  void record(const Event& e);
  void spill();
  void write_event(std::FILE* out, const Event& e) const;
  bool write_to(std::FILE* out);

  TraceOptions options_;
  std::vector<Event> buffer_;
  std::vector<std::FILE*> runs_;  // spilled, each sorted by time
  std::vector<Track> tracks_;
  std::vector<std::pair<std::string, std::string>> notes_;
  std::size_t kept_ = 0;
  std::size_t dropped_ = 0;
  double first_dropped_ts_ = 0;
  double last_kept_ts_ = 0;
  bool window_levels_given_ = false;
  bool spill_failed_ = false;
};

}  // namespace gfx::pipeline
