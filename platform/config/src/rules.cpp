// SPDX-License-Identifier: Apache-2.0
// The rules between keys: what no one key's range can say.
#include <algorithm>
#include <functional>
#include <optional>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "gfx/config/processor_keys.h"
#include "gfx/config/schema.h"
#include "load_parts.h"

namespace gfx::config::detail {

namespace {

struct Rule {
  std::vector<std::string> keys;  // the error is reported at the first one that was set
  std::function<std::optional<std::string>(const Config&)> violated;
};

std::string vec_text(const glm::dvec3& v) { return fmt::format("[{}, {}, {}]", v.x, v.y, v.z); }

std::vector<Rule> rules() {
  std::vector<Rule> r;
  for (const std::string& s : stage_names()) {
    const std::string af = "ip." + s + ".almost_full", depth = "ip." + s + ".fifo_depth";
    r.push_back({{af, depth}, [s, af, depth](const Config& c) -> std::optional<std::string> {
                   const StageConfig& t = c.ip.stage(s);
                   if (t.almost_full <= t.fifo_depth) return std::nullopt;
                   std::string m = fmt::format("{} ({}) must not exceed {} ({})", af, t.almost_full, depth, t.fifo_depth);
                   if (!c.origins.count(af))  // the depth was lowered below the default threshold
                     m += fmt::format("; {} is at its default: set it too (for example {}={})", af, af,
                                      std::max(1, t.fifo_depth - 2));
                   return m;
                 }});
  }
  // A coordinate 0 .. size-1 must fit the rasterizer's unsigned port.
  for (const char* axis : {"x", "y"}) {
    const bool x = axis[0] == 'x';
    const std::string size = x ? "platform.resolution.width" : "platform.resolution.height";
    const std::string bits = std::string("platform.ports.") + axis + "_bits";
    r.push_back({{size, bits}, [x, axis, size, bits](const Config& c) -> std::optional<std::string> {
                   const int n = x ? c.platform.resolution.width : c.platform.resolution.height;
                   const int b = x ? c.platform.ports.x_bits : c.platform.ports.y_bits;
                   if (n <= (1 << b)) return std::nullopt;
                   return fmt::format("{} ({}) does not fit the rasterizer's {}-bit {} port ({} = {}: at most {}); "
                                      "widen the port or lower the resolution",
                                      size, n, b, axis, bits, b, 1 << b);
                 }});
  }
  // The frame buffer(s) live in the ZBT, two pixels a word (at every level:
  // the reference level has no ZBT but must not draw a frame that cannot fit).
  // The one check of it: the accelerator top relies on it.
  r.push_back({{"ip.zbt.words", "platform.resolution.width", "platform.resolution.height", "display.double_buffer"},
               [](const Config& c) -> std::optional<std::string> {
                 const Resolution& res = c.platform.resolution;
                 const long long buffers = c.display.double_buffer ? 2 : 1;
                 const long long need = buffers * ((static_cast<long long>(res.width) * res.height + 1) / 2);
                 if (need <= static_cast<long long>(c.ip.zbt.words)) return std::nullopt;
                 return fmt::format("{} frame buffer{} of {} x {} need {} words (two pixels a word), more than "
                                    "ip.zbt.words ({})",
                                    buffers == 2 ? "two" : "one", buffers == 2 ? "s" : "", res.width, res.height, need,
                                    c.ip.zbt.words);
               }});
  r.push_back({{"scene.camera.far", "scene.camera.near"}, [](const Config& c) -> std::optional<std::string> {
                 const Camera& cam = c.scene.camera;
                 if (cam.far > cam.near) return std::nullopt;
                 return fmt::format("scene.camera.far ({}) must be greater than scene.camera.near ({})", cam.far,
                                    cam.near);
               }});
  r.push_back({{"scene.camera.eye", "scene.camera.target"}, [](const Config& c) -> std::optional<std::string> {
                 const Camera& cam = c.scene.camera;
                 if (cam.eye != cam.target) return std::nullopt;
                 return "scene.camera.eye and scene.camera.target are the same point " + vec_text(cam.eye) +
                        ": the view has no direction";
               }});
  r.push_back({{"scene.camera.up", "scene.camera.eye", "scene.camera.target"},
               [](const Config& c) -> std::optional<std::string> {
                 const Camera& cam = c.scene.camera;
                 const glm::dvec3 dir = cam.target - cam.eye;
                 const double sin_angle = glm::length(glm::cross(dir, cam.up)) / (glm::length(dir) * glm::length(cam.up));
                 if (glm::length(cam.up) > 0 && sin_angle > 1e-9) return std::nullopt;
                 return "scene.camera.up " + vec_text(cam.up) + " must not be zero or along the view direction " +
                        vec_text(dir);
               }});
  // scene.objects replaces the short form of a one-object scene.
  r.push_back({short_form_object_keys(), [](const Config& c) -> std::optional<std::string> {
                 if (c.scene.object_list.empty()) return std::nullopt;
                 for (const std::string& k : short_form_object_keys())
                   if (c.origins.count(k))
                     return k + " is the short form of a one-object scene: with scene.objects, give it in each "
                                "object instead";
                 return std::nullopt;
               }});
  return r;
}

// The camera path's keys: frames strictly increasing, eye != target.
void check_camera_path(const Config& c) {
  const auto& path = c.scene.camera.path;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const std::string item = fmt::format("scene.camera.path[{}]", i);
    if (i > 0 && path[i].frame <= path[i - 1].frame)
      throw c.error_at(item + ".frame", fmt::format("frames must increase along the path (key {} is at frame {}, "
                                                    "this one at {})",
                                                    i - 1, path[i - 1].frame, path[i].frame));
    if (path[i].eye == path[i].target)
      throw c.error_at(item + ".target", "eye and target are the same point " + vec_text(path[i].eye) +
                                             ": the view has no direction");
    const glm::dvec3 dir = path[i].target - path[i].eye;
    const glm::dvec3& up = c.scene.camera.up;
    if (glm::length(glm::cross(dir, up)) / (glm::length(dir) * glm::length(up)) <= 1e-9)
      throw c.error_at(item + ".eye", "the view direction " + vec_text(dir) + " is along scene.camera.up " +
                                          vec_text(up));
  }
}

}  // namespace

void check_rules(const Config& c) {
  for (const Rule& rule : rules()) {
    std::optional<std::string> message = rule.violated(c);
    if (!message) continue;
    std::string at = rule.keys.front();
    for (const std::string& k : rule.keys)
      if (c.origins.count(k)) {
        at = k;
        break;
      }
    throw c.error_at(at, *message);
  }
  check_camera_path(c);
  check_processor_keys(c);
}

}  // namespace gfx::config::detail
