// `vp run`: load the config and scene, build the scene program, run it at the
// configured fidelity, write one PNG per frame and stats.json.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "commands.h"
#include "progress.h"
#include "gfx/config/config.h"
#include "gfx/output/png.h"
#include "gfx/output/stats.h"
#include "gfx/program/scene_program.h"
#include "gfx/reference/reference_pipeline.h"
#include "gfx/scene/mesh.h"
#include "gfx/frame_buffer/rgb666.h"
#include "gfx/top/platform.h"

namespace gfx::vp {

namespace {

struct RunOptions {
  std::string config;
  std::vector<std::string> overrides;  // --set key=value
  std::string out_dir = "out";
  bool log_registers = false;  // --log-regs
};

output::RgbImage to_image(const frame_buffer::FrameBuffer& fb) {
  return output::RgbImage{fb.width(), fb.height(), fb.to_rgb888()};
}

output::RgbImage to_image(const top::CapturedFrame& f) {
  output::RgbImage img{f.width, f.height, {}};
  img.rgb.reserve(f.rgb666.size() * 3);
  for (std::uint32_t c : f.rgb666) {
    img.rgb.push_back(frame_buffer::expand6to8(frame_buffer::red6(c)));
    img.rgb.push_back(frame_buffer::expand6to8(frame_buffer::green6(c)));
    img.rgb.push_back(frame_buffer::expand6to8(frame_buffer::blue6(c)));
  }
  return img;
}

int run_command(const RunOptions& o) {
  config::Config cfg;
  scene::Mesh mesh;
  try {
    cfg = config::load_config(o.config, o.overrides);
    mesh = scene::load_scene_mesh(cfg);
  } catch (const config::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }

  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "vp: %s: cannot create output directory: %s\n", o.out_dir.c_str(), ec.message().c_str());
    return 1;
  }

  const program::SceneProgram prog = program::build_program(cfg, mesh);
  Progress progress(static_cast<int>(prog.frames.size()));
  auto write_frame = [&](int k, const frame_buffer::FrameBuffer& fb) {
    output::write_png((std::filesystem::path(o.out_dir) / output::frame_file_name(k)).string(), to_image(fb));
    progress.frame_done(k + 1);
  };

  const auto t0 = std::chrono::steady_clock::now();
  output::RunStats stats;
  if (cfg.platform.fidelity == config::Fidelity::reference) {
    stats = reference::run_reference(prog, cfg.platform.number_format, write_frame);
  } else if (cfg.platform.fidelity == config::Fidelity::cycle) {
    std::fprintf(stderr, "%s: platform.fidelity: cycle is not built yet (reference, lt and at are)\n",
                 o.config.c_str());
    return 2;
  } else {
    top::PlatformOptions po;
    po.log_registers = o.log_registers;
    try {
      stats = top::run_platform(cfg, prog, po, [&](int k, const top::CapturedFrame& f) {
        output::write_png((std::filesystem::path(o.out_dir) / output::frame_file_name(k)).string(), to_image(f));
        progress.frame_done(k + 1);
      });
    } catch (const config::InputError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return 2;
    }
  }
  stats.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const std::string stats_path = (std::filesystem::path(o.out_dir) / "stats.json").string();
  output::write_stats(stats_path, stats);
  std::printf("vp: %d frame(s) at %s/%s: %llu lines in, %llu drawn, %llu rejected, %llu pixels; wrote %s/frame_*.png and %s\n",
              stats.frames, stats.fidelity.c_str(), stats.number_format.c_str(),
              static_cast<unsigned long long>(stats.lines_in), static_cast<unsigned long long>(stats.lines_drawn),
              static_cast<unsigned long long>(stats.lines_rejected), static_cast<unsigned long long>(stats.pixels_written),
              o.out_dir.c_str(), stats_path.c_str());
  return 0;
}

}  // namespace

Command register_run(CLI::App& app) {
  auto opts = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run the firmware on the platform; write frame PNGs and stats.json");
  cmd->add_option("config", opts->config, "Platform config (YAML)")->required();
  cmd->add_option("--set", opts->overrides, "Override a config key: dotted.key=value (repeatable)");
  cmd->add_option("--out", opts->out_dir, "Output directory")->capture_default_str();
  cmd->add_flag("--log-regs", opts->log_registers, "Log every register access: time, register, value");
  return Command{cmd, [opts] { return run_command(*opts); }};
}

}  // namespace gfx::vp
