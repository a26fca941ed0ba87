// SPDX-License-Identifier: Apache-2.0
// vp-softpipe CONFIG [--set key=value]... [--repeat N] [--driver NAME]: the
// 3D edges of the config's first frame drawn by Mesa's software renderer
// through OSMesa (GL_LINES from a vertex array, one draw per object), the
// yardstick `vp bench` measures the reference level against. Prints one JSON
// object: the renderer GL names, the frame's wall time (median of N timed
// frames after one untimed one: clear, draw, glFinish), the lines drawn.
//
// The transform is the platform's own (the scene program's float32 world,
// view and projection matrices, multiplied in double), followed by the map
// from the canonical parallel volume (z in [-1, 0] after the divide) to GL's
// clip space (z in [-1, 1]): z_gl = 2 z + w. GL clips the lines, rasterizes
// them one pixel wide (no smoothing, no depth test) into an RGBA buffer of
// the configured resolution. `--driver` sets GALLIUM_DRIVER (default
// softpipe; llvmpipe is Mesa's faster JIT renderer).
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "gfx/config/config.h"
#include "gfx/frame_buffer/rgb666.h"
#include "gfx/program/scene_program.h"

namespace {

using Mat = std::array<std::array<double, 4>, 4>;  // row-major

Mat rows(const gfx::program::FloatRows& r) {
  Mat m{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) m[i][j] = r[i][j];
  return m;
}

Mat mul(const Mat& a, const Mat& b) {
  Mat m{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) m[i][j] += a[i][k] * b[k][j];
  return m;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The config's 3D edges drawn by Mesa (OSMesa, GL_LINES), timed"};
  std::string config_path, driver = "softpipe";
  std::vector<std::string> overrides;
  int repeat = 5;
  app.add_option("config", config_path, "Platform config (YAML)")->required();
  app.add_option("--set", overrides, "Override a config key: dotted.key=value (repeatable)");
  app.add_option("--repeat", repeat, "Timed frames (median)")->capture_default_str();
  app.add_option("--driver", driver, "GALLIUM_DRIVER: softpipe or llvmpipe")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  if (repeat < 1) repeat = 1;

  gfx::program::SceneProgram prog;
  try {
    prog = gfx::program::build_scene_program(gfx::config::load_config(config_path, overrides));
  } catch (const gfx::config::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  if (prog.frames.empty() || !prog.has_3d()) {
    std::fprintf(stderr, "vp-softpipe: %s has no 3D edges to draw\n", config_path.c_str());
    return 2;
  }

  setenv("GALLIUM_DRIVER", driver.c_str(), 1);  // read when OSMesa creates its screen
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  if (!ctx) {
    std::fprintf(stderr, "vp-softpipe: OSMesaCreateContextExt failed\n");
    return 1;
  }
  const int w = prog.width, h = prog.height;
  std::vector<unsigned char> buffer(static_cast<std::size_t>(w) * h * 4);
  if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, w, h)) {
    std::fprintf(stderr, "vp-softpipe: OSMesaMakeCurrent failed\n");
    OSMesaDestroyContext(ctx);
    return 1;
  }
  const std::string renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));

  const gfx::program::FrameSetup& f = prog.frames[0];
  // Canonical parallel volume (after the divide: z in [-1, 0]) to GL clip space.
  const Mat to_gl = {{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 2, 1}, {0, 0, 0, 1}}};
  const Mat pv = mul(to_gl, mul(rows(f.projection), rows(f.view)));
  std::vector<std::array<float, 16>> matrices;  // column-major, per object
  std::uint64_t lines = 0;
  for (std::size_t o = 0; o < prog.objects.size(); ++o) {
    Mat c = mul(pv, rows(f.objects[o].world));
    // GL keeps the half space w > 0: if the camera's view has w < 0 in front,
    // negate the matrix (the same point after the divide).
    const auto& p0 = prog.objects[o].positions.empty() ? glm::vec3(0.0f) : prog.objects[o].positions[0];
    const double w0 = c[3][0] * p0.x + c[3][1] * p0.y + c[3][2] * p0.z + c[3][3];
    if (w0 < 0)
      for (auto& r : c)
        for (double& e : r) e = -e;
    std::array<float, 16> m{};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) m[j * 4 + i] = static_cast<float>(c[i][j]);
    matrices.push_back(m);
    lines += prog.objects[o].edges.size();
  }

  namespace fb = gfx::frame_buffer;
  auto channel = [](std::uint32_t c, int k) {
    const std::uint32_t six = k == 0 ? fb::red6(c) : k == 1 ? fb::green6(c) : fb::blue6(c);
    return fb::expand6to8(six);
  };
  glViewport(0, 0, w, h);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LINE_SMOOTH);
  glLineWidth(1.0f);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnableClientState(GL_VERTEX_ARRAY);
  glClearColor(channel(f.background, 0) / 255.0f, channel(f.background, 1) / 255.0f, channel(f.background, 2) / 255.0f,
               1.0f);
  auto frame = [&] {
    const auto t0 = std::chrono::steady_clock::now();
    glClear(GL_COLOR_BUFFER_BIT);
    for (std::size_t o = 0; o < prog.objects.size(); ++o) {
      const auto& ob = prog.objects[o];
      glMatrixMode(GL_PROJECTION);
      glLoadMatrixf(matrices[o].data());
      glColor3ub(channel(f.objects[o].color, 0), channel(f.objects[o].color, 1), channel(f.objects[o].color, 2));
      glVertexPointer(3, GL_FLOAT, 0, ob.positions.data());
      glDrawElements(GL_LINES, static_cast<GLsizei>(ob.edges.size() * 2), GL_UNSIGNED_INT, ob.edges.data());
    }
    glFinish();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  frame();  // untimed: state validation, first-use allocations
  std::vector<double> runs;
  for (int r = 0; r < repeat; ++r) runs.push_back(frame());
  std::uint64_t lit = 0;  // pixels that are not the background
  for (std::size_t i = 0; i < buffer.size(); i += 4)
    lit += buffer[i] != channel(f.background, 0) || buffer[i + 1] != channel(f.background, 1) ||
           buffer[i + 2] != channel(f.background, 2);
  OSMesaDestroyContext(ctx);

  nlohmann::ordered_json j;
  j["renderer"] = renderer;
  j["driver"] = driver;
  j["frame_s"] = median(runs);
  j["frame_s_runs"] = runs;
  j["lines"] = lines;
  j["pixels_lit"] = lit;
  j["width"] = w;
  j["height"] = h;
  std::printf("%s\n", j.dump().c_str());
  return renderer.find(driver) == std::string::npos ? 1 : 0;  // another renderer than asked for
}
