// SPDX-License-Identifier: Apache-2.0
// What Accelerator<T> shows of a run: the Chrome trace's tracks (vp run
// --trace), the VCD signals (--vcd, fidelity cycle), the end-of-run
// accounting and the stats.json counters, all read off the stage table
// (stages_) and the fabric. Included after accelerator_impl.h by the one
// .cpp per number format (accelerator_<format>.cpp).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "gfx/top/accelerator.h"

namespace gfx::top {

template <class T>
void Accelerator<T>::setup_trace() {
  if (const char* why = fabric_->no_timeline()) throw cfg_.error_at("platform.fidelity", why);
  pipeline::TraceRecorder& r = *options_.trace;
  std::vector<int> stage_tids, fifo_tids;
  for (const StageRow& s : stages_) stage_tids.push_back(r.add_stage_track(s.name));
  for (const StageRow& s : stages_) fifo_tids.push_back(r.add_fifo_track(s.name));
  r.note("fidelity", std::string(config::fidelity_name(cfg_.platform.fidelity)));
  for (const StageRow& s : stages_)
    r.note(s.name + "_clock_mhz", std::to_string(cfg_.platform.clocks.mhz(cfg_.ip.stage(s.name).clock)));
  fabric_->trace_to(r, stage_tids, fifo_tids);
}

template <class T>
void Accelerator<T>::end_of_run() {
  fabric_->end_of_run();
}

template <class T>
void Accelerator<T>::trace_vcd(sc_core::sc_trace_file* tf) {
  if (!fabric_->clocked()) throw std::logic_error("VCD tracing needs fidelity cycle");
  fabric_->trace_vcd(tf);
  sc_core::sc_trace(tf, zbt_monitor_->granted(), "zbt.granted");
  for (zbt::Port p : zbt::kAllPorts)
    sc_core::sc_trace(tf, zbt_monitor_->accesses()[static_cast<std::size_t>(p)],
                      std::string("zbt.") + zbt::to_string(p) + "_accesses");
  if (dvi_) {
    sc_core::sc_trace(tf, dvi_->hsync_n, "dvi.hsync_n");
    sc_core::sc_trace(tf, dvi_->vsync_n, "dvi.vsync_n");
    sc_core::sc_trace(tf, dvi_->data_en, "dvi.data_en");
  }
}

template <class T>
std::vector<std::string> Accelerator<T>::modules() const {
  std::vector<std::string> m = chain_.names();
  m.push_back("zbt");
  if (dvi_) m.push_back("dvi");
  return m;
}

template <class T>
void Accelerator<T>::fill_stats(output::RunStats& s) const {
  for (const StageRow& row : stages_) {
    const pipeline::StageCounters& c = *row.counters;
    output::StageStats& st = s.stage(row.name);
    st.items_in = c.items_in;
    st.items_out = c.items_out;
    st.busy_cycles = c.busy_cycles;
    st.stall_in_cycles = c.stall_in_cycles;
    st.stall_out_cycles = c.stall_out_cycles;
    st.max_fifo_occupancy = c.max_fifo_occupancy;
    st.float_exceptions = row.float_exceptions();
  }
  s.vertices_in = vertices_in_;
  const clipper::ClipperCounters l = line_counts();
  s.lines_in = l.lines_in;
  s.lines_drawn = l.lines_drawn;
  s.lines_clipped = l.lines_clipped;
  for (const auto& [reason, n] : l.rejected_by_reason) s.count_rejection(reason, n);
  s.pixels_written = rasterizer_.stats().pixels_written;
  s.coordinates_saturated = float_to_int_.stats().saturation.total();
  if (l.vertices_unpaired) s.extra["vertices_unpaired"] = l.vertices_unpaired;
  if (fences_) s.extra["drain_checks"] = fences_;
  if (strip_restarts_) s.extra["strip_restarts"] = strip_restarts_;
  s.float_exceptions = {};
  for (const auto& st : s.stages) s.float_exceptions += st.float_exceptions;
  const zbt::ZbtStats z = zbt_.stats();
  s.zbt = output::ZbtStats{z.reads, z.writes, z.conflict_cycles};
  // Storage is allocated on first touch (ip/zbt): what the run used of the
  // modelled SRAM.
  const zbt::ZbtStorage& st = zbt_.storage();
  s.extra["zbt_storage"] = {{"words", st.words()},
                            {"page_words", st.page_words()},
                            {"pages_allocated", st.pages_allocated()},
                            {"bytes_allocated", st.bytes_allocated()},
                            {"bytes_if_allocated_whole", st.words() * sizeof(std::uint64_t)}};
  s.modules_elaborated = modules();
  if (dvi_) {
    const dvi::DviStats d = dvi_->stats();
    s.dvi = output::DviStats{d.frames, d.underruns};
  }
  if (zbt_monitor_) {
    s.extra["cycle"] = {{"zbt_granted_cycles", zbt_monitor_->busy_cycles()},
                        {"cpu_write_stall_cycles", fabric_->cpu_write_stall_cycles()}};
  }
}

}  // namespace gfx::top
