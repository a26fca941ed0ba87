// SPDX-License-Identifier: Apache-2.0
// TraceRecorder: a bounded buffer, sorted runs spilled to temporary files,
// merged by time into Chrome trace-event JSON.
#include "gfx/pipeline/trace_recorder.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <queue>

#include <fmt/format.h>

namespace gfx::pipeline {

namespace {

constexpr int kPid = 1;
constexpr std::uint64_t kNoIndex = ~std::uint64_t{0};

std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\u{:04x}", static_cast<unsigned>(c));
      continue;
    }
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

TraceRecorder::TraceRecorder(std::size_t max_events) { options_.max_events = max_events; }

TraceRecorder::TraceRecorder(const TraceOptions& options) : options_(options) {
  options_.buffer_events = std::max<std::size_t>(options_.buffer_events, 16);
}

TraceRecorder::~TraceRecorder() {
  for (std::FILE* f : runs_) std::fclose(f);
}

int TraceRecorder::add(const std::string& name, Track::Type type) {
  Track t;
  t.tid = static_cast<int>(tracks_.size()) + 1;
  t.name = name;
  t.type = type;
  t.shown = options_.stages.empty();
  for (const std::string& s : options_.stages)  // "zbt" keeps "zbt rasterizer", "zbt dvi", ...
    t.shown = t.shown || name == s || name.compare(0, s.size() + 1, s + " ") == 0;
  auto noun = options_.item_nouns.find(name);
  t.noun = noun == options_.item_nouns.end() ? "item" : noun->second;
  tracks_.push_back(t);
  return t.tid;
}

int TraceRecorder::add_stage_track(const std::string& name) { return add(name, Track::Type::stage); }
int TraceRecorder::add_fifo_track(const std::string& name) { return add(name, Track::Type::fifo); }
int TraceRecorder::add_track(const std::string& name) { return add(name, Track::Type::free); }

void TraceRecorder::record(const Event& in) {
  if (in.tid < 1 || static_cast<std::size_t>(in.tid) > tracks_.size()) return;
  Track& track = tracks_[static_cast<std::size_t>(in.tid - 1)];
  Event e = in;
  if (e.kind == Kind::busy && std::strcmp(e.what, "item") == 0) e.index = track.items++;
  if (!track.shown) return;
  if (e.kind == Kind::counter) {
    if (e.ts < options_.window_start_us) {
      track.has_pending_level = true;
      track.pending_level = e.value;
      return;
    }
    if (e.ts > options_.window_end_us) return;
    if (!window_levels_given_ && options_.window_start_us > 0) {
      // The FIFOs' levels as they were when the window opened.
      window_levels_given_ = true;
      for (const Track& t : tracks_)
        if (t.has_pending_level)
          record({Kind::counter, t.tid, nullptr, nullptr, nullptr, options_.window_start_us, 0, t.pending_level,
                  kNoIndex});
    }
  } else if (e.ts + e.dur < options_.window_start_us || e.ts > options_.window_end_us) {
    return;
  }
  if (kept_ >= options_.max_events) {
    if (dropped_ == 0 || e.ts < first_dropped_ts_) first_dropped_ts_ = e.ts;
    ++dropped_;
    return;
  }
  ++kept_;
  last_kept_ts_ = std::max(last_kept_ts_, e.ts + e.dur);
  buffer_.push_back(e);
  if (buffer_.size() >= options_.buffer_events && !spill_failed_) spill();
}

void TraceRecorder::busy(int tid, const char* what, double ts_us, double dur_us, std::uint64_t cycles) {
  record({Kind::busy, tid, what, "busy", nullptr, ts_us, dur_us, cycles, kNoIndex});
}

void TraceRecorder::stall_out(int tid, double ts_us, double dur_us, std::uint64_t cycles) {
  record({Kind::stall_out, tid, "stall_out", "stall", nullptr, ts_us, dur_us, cycles, kNoIndex});
}

void TraceRecorder::fifo_level(int tid, double ts_us, std::uint64_t level) {
  record({Kind::counter, tid, nullptr, nullptr, nullptr, ts_us, 0, level, kNoIndex});
}

void TraceRecorder::slice(int tid, const char* category, const char* name, double ts_us, double dur_us,
                          std::uint64_t count, const char* value_name, std::uint64_t value) {
  record({Kind::slice, tid, name, category, value_name, ts_us, dur_us, value, count == 0 ? kNoIndex : count});
}

void TraceRecorder::note(const std::string& key, const std::string& value) { notes_.emplace_back(key, value); }

void TraceRecorder::spill() {
  std::stable_sort(buffer_.begin(), buffer_.end(), [](const Event& a, const Event& b) { return a.ts < b.ts; });
  std::FILE* f = std::tmpfile();
  if (!f || std::fwrite(buffer_.data(), sizeof(Event), buffer_.size(), f) != buffer_.size()) {
    if (f) std::fclose(f);
    spill_failed_ = true;  // no temporary space: keep the events in memory
    return;
  }
  runs_.push_back(f);
  buffer_.clear();
}

void TraceRecorder::write_event(std::FILE* out, const Event& e) const {
  const Track& t = tracks_[static_cast<std::size_t>(e.tid - 1)];
  switch (e.kind) {
    case Kind::counter:
      fmt::print(out, ",\n{{\"name\":\"{} fifo\",\"ph\":\"C\",\"pid\":{},\"tid\":{},\"ts\":{},\"args\":{{\"level\":{}}}}}",
                 escaped(t.name), kPid, e.tid, e.ts, e.value);
      return;
    case Kind::busy:
    case Kind::stall_out: {
      const std::string name = e.index == kNoIndex ? std::string(e.what) : fmt::format("{} {}", t.noun, e.index);
      fmt::print(out,
                 ",\n{{\"name\":\"{}\",\"cat\":\"{}\",\"ph\":\"X\",\"pid\":{},\"tid\":{},\"ts\":{},\"dur\":{},"
                 "\"args\":{{\"cycles\":{}}}}}",
                 escaped(name), e.category, kPid, e.tid, e.ts, e.dur, e.value);
      return;
    }
    case Kind::slice: {
      const std::string name = e.index == kNoIndex ? std::string(e.what) : fmt::format("{} x{}", e.what, e.index);
      const std::string args = e.value_name ? fmt::format(",\"args\":{{\"{}\":{}}}", e.value_name, e.value) : "";
      fmt::print(out, ",\n{{\"name\":\"{}\",\"cat\":\"{}\",\"ph\":\"X\",\"pid\":{},\"tid\":{},\"ts\":{},\"dur\":{}{}}}",
                 escaped(name), e.category, kPid, e.tid, e.ts, e.dur, args);
      return;
    }
  }
}

bool TraceRecorder::write_to(std::FILE* out) {
  fmt::print(out, "{{\"traceEvents\":[\n{{\"name\":\"process_name\",\"ph\":\"M\",\"pid\":{},\"tid\":0,"
                  "\"args\":{{\"name\":\"gfx3d accelerator\"}}}}",
             kPid);
  for (const Track& t : tracks_) {
    if (!t.shown) continue;
    const std::string label = t.type == Track::Type::fifo ? t.name + " fifo" : t.name;
    fmt::print(out, ",\n{{\"name\":\"thread_name\",\"ph\":\"M\",\"pid\":{},\"tid\":{},\"args\":{{\"name\":\"{}\"}}}}",
               kPid, t.tid, escaped(label));
    fmt::print(out,
               ",\n{{\"name\":\"thread_sort_index\",\"ph\":\"M\",\"pid\":{},\"tid\":{},\"args\":{{\"sort_index\":{}}}}}",
               kPid, t.tid, t.tid);
  }

  // A window in which no FIFO changed still opens with their levels.
  if (!window_levels_given_ && options_.window_start_us > 0 && kept_ > 0) {
    window_levels_given_ = true;
    for (const Track& t : tracks_)
      if (t.has_pending_level)
        buffer_.push_back({Kind::counter, t.tid, nullptr, nullptr, nullptr, options_.window_start_us, 0,
                           t.pending_level, kNoIndex});
  }

  // Merge the sorted runs and the buffer by time; a tie goes to the earlier
  // run (recorded first), so the order is that of one stable sort.
  std::stable_sort(buffer_.begin(), buffer_.end(), [](const Event& a, const Event& b) { return a.ts < b.ts; });
  struct Source {
    std::FILE* file = nullptr;  // null: the buffer
    std::vector<Event> chunk;
    std::size_t at = 0;
  };
  std::vector<Source> sources(runs_.size() + 1);
  constexpr std::size_t kChunk = 4096;
  auto refill = [&](Source& s) {
    if (!s.file) return;
    s.chunk.resize(kChunk);
    s.chunk.resize(std::fread(s.chunk.data(), sizeof(Event), kChunk, s.file));
    s.at = 0;
  };
  for (std::size_t i = 0; i < runs_.size(); ++i) {
    sources[i].file = runs_[i];
    std::rewind(runs_[i]);
    refill(sources[i]);
  }
  sources.back().chunk = std::move(buffer_);
  buffer_.clear();
  using Head = std::pair<double, std::size_t>;  // (ts, source)
  auto later = [](const Head& a, const Head& b) { return a.first > b.first || (a.first == b.first && a.second > b.second); };
  std::priority_queue<Head, std::vector<Head>, decltype(later)> heads(later);
  for (std::size_t i = 0; i < sources.size(); ++i)
    if (!sources[i].chunk.empty()) heads.push({sources[i].chunk[0].ts, i});
  while (!heads.empty()) {
    const std::size_t i = heads.top().second;
    heads.pop();
    Source& s = sources[i];
    write_event(out, s.chunk[s.at]);
    if (++s.at == s.chunk.size()) refill(s);
    if (s.at < s.chunk.size()) heads.push({s.chunk[s.at].ts, i});
  }
  for (std::FILE* f : runs_) std::fclose(f);
  runs_.clear();

  if (truncated())  // last, so the events stay ordered: no earlier than the last one kept
    fmt::print(out, ",\n{{\"name\":\"trace truncated\",\"ph\":\"i\",\"s\":\"g\",\"pid\":{},\"tid\":0,\"ts\":{}}}", kPid,
               std::max(first_dropped_ts_, last_kept_ts_));
  fmt::print(out, "\n],\"displayTimeUnit\":\"ns\",\"otherData\":{{");
  for (const auto& [k, v] : notes_) fmt::print(out, "\"{}\":\"{}\",", escaped(k), escaped(v));
  if (options_.window_start_us > 0) fmt::print(out, "\"window_start_us\":{},", options_.window_start_us);
  if (std::isfinite(options_.window_end_us)) fmt::print(out, "\"window_end_us\":{},", options_.window_end_us);
  if (!options_.stages.empty()) {
    std::string list;
    for (const std::string& st : options_.stages) list += (list.empty() ? "\"" : ",\"") + escaped(st) + "\"";
    fmt::print(out, "\"stages\":[{}],", list);
  }
  fmt::print(out, "\"max_events\":{},\"truncated\":{},\"events_dropped\":{}", options_.max_events,
             truncated() ? "true" : "false", dropped_);
  if (truncated())
    fmt::print(out,
               ",\"first_dropped_us\":{},\"note\":\"recording stopped after max_events events (vp run "
               "--trace-max-events); later activity is missing\"",
               first_dropped_ts_);
  fmt::print(out, "}}}}\n");
  return std::ferror(out) == 0;
}

std::string TraceRecorder::cut_note(double run_end_us) const {
  return fmt::format("cut after {} events (--trace-max-events): it covers {:.3f} of {:.3f} ms simulated; "
                     "--trace-window START_US:END_US or --trace-stages LIST keep less, a larger --trace-max-events "
                     "more",
                     kept_, first_dropped_ts_ * 1e-3, run_end_us * 1e-3);
}

std::string TraceRecorder::to_json_text() {
  char* data = nullptr;
  std::size_t size = 0;
  std::FILE* f = open_memstream(&data, &size);
  if (!f) return {};
  write_to(f);
  std::fclose(f);
  std::string text(data, size);
  std::free(data);
  return text;
}

bool TraceRecorder::write(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  std::setvbuf(f, nullptr, _IOFBF, 1 << 20);
  const bool ok = write_to(f);
  return std::fclose(f) == 0 && ok;
}

}  // namespace gfx::pipeline
