// Per-stage activity in the Chrome trace-event JSON format (chrome://tracing,
// Perfetto's viewer): one track (tid) per stage with "X" complete events for
// its busy and stalled intervals, one counter ("C") per FIFO for its level,
// and thread_name metadata naming every track. Plain C++ (no SystemC): the
// caller gives times in microseconds. Fed by the stage shell at fidelity
// `at` and by the clocked driver at `cycle`; written by `vp run --trace`.
//
// Size is bounded: after max_events events the recorder stops recording,
// and the file says so in "otherData" (truncated, max_events,
// events_dropped) and with an instant event "trace truncated" at the time
// of the first event dropped. About 100 bytes of JSON an event.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace gfx::pipeline {

class TraceRecorder {
 public:
  static constexpr std::size_t kDefaultMaxEvents = 1'000'000;

  explicit TraceRecorder(std::size_t max_events = kDefaultMaxEvents) : max_events_(max_events) {}

  // A track: a stage (busy / stall intervals) or a FIFO (its level). Tracks
  // show in the order they were added. Returns the track's tid.
  int add_stage_track(const std::string& name);
  int add_fifo_track(const std::string& name);

  // A busy interval of a stage: `what` the token was ("item",
  // "frame_start", "frame_end"); `cycles` of the stage's clock.
  void busy(int tid, const char* what, double ts_us, double dur_us, std::uint64_t cycles);
  // The stage held a result the next stage had no room for.
  void stall_out(int tid, double ts_us, double dur_us, std::uint64_t cycles);
  // A FIFO's level from ts_us on (recorded when it changes).
  void fifo_level(int tid, double ts_us, std::uint64_t level);

  // Free-form facts for "otherData" (fidelity, clock periods, ...).
  void note(const std::string& key, const std::string& value);

  std::size_t events() const { return events_.size(); }
  std::size_t dropped() const { return dropped_; }
  bool truncated() const { return dropped_ > 0; }

  // The trace as JSON text, events ordered by time (stable: same-time events
  // keep the order they were recorded in). Returns false if the file could
  // not be written.
  std::string to_json_text() const;
  bool write(const std::string& path) const;

 private:
  enum class Kind : std::uint8_t { busy, stall_out, counter };
  struct Event {
    Kind kind;
    int tid;
    const char* what;  // static strings only
    double ts, dur;
    std::uint64_t value;  // cycles (busy, stall_out) or level (counter)
  };
  struct Track {
    int tid;
    std::string name;
    bool fifo;
  };
  bool room(double ts_us);

  std::size_t max_events_;
  std::vector<Event> events_;
  std::vector<Track> tracks_;
  std::vector<std::pair<std::string, std::string>> notes_;
  std::size_t dropped_ = 0;
  double first_dropped_ts_ = 0;
};

}  // namespace gfx::pipeline
