// SPDX-License-Identifier: Apache-2.0
// The accelerator top (thesis Fig. 4.1 and 4.14): the ten blocks elaborated
// from the config and joined by TLM FIFOs, behind the AcceleratorPort that the
// register bank drives. Host vertices enter the input converter's FIFO; frame
// start and end travel in band as marker tokens; the rasterizer writes the
// ZBT; a finished frame is captured from the ZBT and reported to the bank.
//
// The modules are the same at every fidelity level; what links them (FIFOs,
// threads or clocked drivers, the CPU's writes into the input FIFO) is the
// level's fabric (gfx/pipeline/fabric.h), made once. A clocked fabric
// (cycle) also evaluates the ZBT monitor at the ZBT clock.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <systemc>

#include "gfx/clipper/clipper_module.h"
#include "gfx/config/config.h"
#include "gfx/dvi/dvi_controller.h"
#include "gfx/float_to_int/float_to_int_module.h"
#include "gfx/input_converter/input_converter_module.h"
#include "gfx/matrix_transform/matrix_unit_module.h"
#include "gfx/output/stats.h"
#include "gfx/pipeline/fabric.h"
#include "gfx/pipeline/stage_timing.h"
#include "gfx/pipeline/trace_recorder.h"
#include "gfx/program/elaboration_plan.h"
#include "gfx/rasterizer/rasterizer_module.h"
#include "gfx/register_bank/accelerator_port.h"
#include "gfx/top/zbt_monitor.h"
#include "gfx/zbt/zbt.h"

namespace gfx::top {

// A frame the pipeline drew, read from its ZBT frame buffer when the
// rasterizer finished it: RGB 6:6:6, row-major (what frame_NNNN.png shows).
// What the display scanned out is a dvi::CapturedFrame (scanout_NNNN.png).
struct DrawnFrame {
  int width = 0, height = 0;
  std::vector<std::uint32_t> rgb666;
};

struct AcceleratorOptions {
  // vp run --trace: per-stage activity (fidelity at and cycle).
  pipeline::TraceRecorder* trace = nullptr;
  // Fidelity cycle: skip edges where nothing can change (platform.cycle_skip_idle).
  bool cycle_skip_idle = true;
  // The units to elaborate (gfx/program/elaboration_plan.h); default: all.
  program::ElaborationPlan plan;
  // display.mode timed: each frame the DVI scanned out, as it was on the
  // wire (rows read at their fetch times: a single buffer shows tearing).
  std::function<void(const dvi::CapturedFrame&)> on_scan_out;
};

template <class T>
class Accelerator : public sc_core::sc_module, public register_bank::AcceleratorPort {
 public:
  using Vtx = pipeline::Vertex<T>;

  SC_HAS_PROCESS(Accelerator);
  Accelerator(sc_core::sc_module_name name, const config::Config& cfg, pipeline::TimingLevel level,
              const AcceleratorOptions& options = {});
  ~Accelerator() override;

  // Frame done (after capture): the platform passes it to the register bank.
  std::function<void()> on_frame_done;
  std::function<void(const DrawnFrame&)> on_frame_drawn;

  // AcceleratorPort
  void soft_reset() override;
  void load_matrix_row(register_bank::MatrixSel matrix, unsigned row, const std::array<float, 4>& values) override;
  void frame_start(const register_bank::FrameConfig& config) override;
  void push_vertex(const register_bank::HostVertex& vertex, sc_core::sc_time& delay) override;
  void frame_end(sc_core::sc_time& delay) override;
  register_bank::Status status() const override;
  void check_idle(sc_core::sc_time& delay) override;
  void set_frame_mode(const register_bank::FrameConfig& config) override;
  void set_matrix_unit_modes(const register_bank::FrameConfig& config);
  void strip_restart(sc_core::sc_time& delay) override;
  register_bank::Counters counters() const override;
  std::uint32_t zbt_words() const override;
  std::uint64_t zbt_read(std::uint32_t addr, sc_core::sc_time& delay) override;
  void zbt_write(std::uint32_t addr, std::uint64_t data, unsigned lanes, sc_core::sc_time& delay) override;

  // After sc_start: the cycle model accounts its cycles up to the end of
  // the run, open trace intervals are closed. Before fill_stats.
  void end_of_run();
  // The run's counters in stats.json form (fills stages, lines, pixels, zbt).
  void fill_stats(output::RunStats& stats) const;
  std::vector<std::string> modules() const;
  zbt::Zbt& zbt() { return zbt_; }  // its arbiter's grants for vp run --trace
  // What links the stages at this level (its capabilities: temporally
  // decoupled CPU, clocked signals).
  const pipeline::Fabric<T>& fabric() const { return *fabric_; }
  // Fidelity cycle: handshakes (valid/ready), FIFO levels, busy/stall per
  // stage, the CPU's pending write, ZBT grants and port accesses, the DVI's
  // syncs; before sc_start. Runs every clock edge (no idle skip) from then on.
  void trace_vcd(sc_core::sc_trace_file* tf);

 private:
  // One elaborated stage as stats, the trace and the STATUS counters read
  // it: its name, its counters, the float flags it raises (the input's
  // include the matrix rows' 32-to-18-bit converters; none for the
  // rasterizer). stages_ holds them in pipeline order.
  struct StageRow {
    std::string name;
    const pipeline::StageCounters* counters = nullptr;
    std::vector<const numeric::FloatFlags*> flags;
    numeric::FloatFlags float_exceptions() const {
      numeric::FloatFlags f;
      for (const numeric::FloatFlags* x : flags) f += *x;
      return f;
    }
  };
  template <class In, class Out>
  void add_stage(const pipeline::StageModule<In, Out>& m, std::vector<const numeric::FloatFlags*> flags) {
    stages_.push_back(StageRow{m.basename(), &m.counters(), std::move(flags)});
  }

  std::unique_ptr<pipeline::StageTiming> timing(pipeline::TimingLevel level, const std::string& stage) const;
  // A token written by the CPU (a bus access that may wait for the FIFO).
  // Moved, not copied: every vertex comes this way.
  void cpu_write(pipeline::Token<pipeline::HostVertex>&& token, bool end_transfer, sc_core::sc_time& delay);
  void put_marker(pipeline::TokenKind kind, bool end_transfer, sc_core::sc_time& delay);
  void frame_finished();
  void setup_trace();

  const config::Config& cfg_;
  numeric::FloatFlags matrix_conversion_flags_;

  zbt::Zbt zbt_;
  input_converter::InputConverterModule<T> input_;
  // world, view, projection, screen (by register_bank::MatrixSel) and the
  // clipper; null when the plan leaves the unit out.
  std::array<std::unique_ptr<matrix_transform::MatrixUnitModule<T>>, 4> matrix_;
  std::unique_ptr<clipper::ClipperModule<T>> clipper_;
  float_to_int::FloatToIntModule<T> float_to_int_;
  rasterizer::RasterizerModule rasterizer_;
  pipeline::StageChain<T> chain_;  // the elaborated modules, in pipeline order
  std::vector<StageRow> stages_;   // the same, as they are observed
  // What links them at the level (gfx/pipeline/fabric.h).
  std::unique_ptr<pipeline::Fabric<T>> fabric_;
  std::unique_ptr<ZbtMonitor> zbt_monitor_;  // clocked fabrics only
  std::unique_ptr<dvi::DviSink> dvi_sink_;   // display.mode: timed, with on_scan_out
  std::unique_ptr<dvi::DviController> dvi_;  // display.mode: timed only
  AcceleratorOptions options_;
  std::vector<matrix_transform::MatrixUnitModule<T>*> matrix_units() const;
  clipper::ClipperCounters line_counts() const;  // from the clipper, or counted after it

  bool frame_open_ = false;
  bool drawing_ = false;
  std::uint64_t vertices_in_ = 0;
  // STATUS.IDLE: vertices_in_ when the last fence was sent / came out of
  // the rasterizer; idle while drained_at_ == vertices_in_ in an open frame.
  std::uint64_t fence_at_ = 0;
  std::uint64_t drained_at_ = 0;
  bool fence_pending_ = false;
  std::uint64_t fences_ = 0;
  std::uint64_t strip_restarts_ = 0;
  std::uint64_t frames_done_ = 0;
  std::uint32_t background_ = 0;
};

}  // namespace gfx::top
