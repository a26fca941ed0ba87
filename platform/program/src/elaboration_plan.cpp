// SPDX-License-Identifier: Apache-2.0
#include "gfx/program/elaboration_plan.h"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "gfx/config/config.h"

namespace gfx::program {

namespace {

glm::dmat4 to_dmat(const FloatRows& r) {
  glm::dmat4 m(0.0);
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) m[col][row] = static_cast<double>(r[row][col]);
  return m;
}

glm::dmat4 abs_of(const glm::dmat4& m) {
  glm::dmat4 a;
  for (int c = 0; c < 4; ++c) a[c] = glm::abs(m[c]);
  return a;
}

bool affine(const glm::dmat4& m) { return m[0][3] == 0.0 && m[1][3] == 0.0 && m[2][3] == 0.0 && m[3][3] == 1.0; }

bool is_identity(const FloatRows& r) {
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col)
      if (r[row][col] != (row == col ? 1.0f : 0.0f)) return false;
  return true;
}

constexpr double kMargin = 1.0 / 64.0;  // 2^-6 of the absolute terms

}  // namespace

std::vector<std::string> ElaborationPlan::stages() const {
  std::vector<std::string> s{"input"};
  if (world) s.push_back("world");
  if (view) s.push_back("view");
  if (clipper) s.push_back("clipper");
  if (projection) s.push_back("projection");
  if (screen) s.push_back("screen");
  s.insert(s.end(), {"float_to_int", "rasterizer"});
  return s;
}

bool ElaborationPlan::has(const std::string& stage) const {
  const auto s = stages();
  return std::find(s.begin(), s.end(), stage) != s.end();
}

bool geometry_inside_volume(const SceneProgram& p) {
  for (const Line2d& l : p.lines_2d) {
    for (float x : {l.x0, l.x1})
      if (!(x >= 0.0f && x <= static_cast<float>(p.width))) return false;
    for (float y : {l.y0, l.y1})
      if (!(y >= 0.0f && y <= static_cast<float>(p.height))) return false;
  }
  if (!p.has_3d()) return true;
  if (p.clip == ClipKind::homogeneous) return false;
  // Each object's bounding box, through its world matrix of every frame.
  for (std::size_t o = 0; o < p.objects.size(); ++o) {
    const SceneObject& ob = p.objects[o];
    if (ob.edges.empty()) continue;
    glm::dvec3 lo(INFINITY), hi(-INFINITY);
    for (const auto& e : ob.edges)
      for (std::uint32_t i : e) {
        const glm::dvec3 v(ob.positions[i]);
        if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) return false;
        lo = glm::min(lo, v);
        hi = glm::max(hi, v);
      }
    const glm::dvec4 vabs(glm::max(glm::abs(lo), glm::abs(hi)), 1.0);
    const double z_min = static_cast<double>(p.z_min);
    for (const FrameSetup& f : p.frames) {
      const glm::dmat4 w = to_dmat(f.objects[o].world), v = to_dmat(f.view);
      if (!affine(w) || !affine(v)) return false;
      const glm::dvec4 err = kMargin * (abs_of(v) * (abs_of(w) * vabs)) + glm::dvec4(1e-6);
      for (int c = 0; c < 8; ++c) {
        const glm::dvec4 corner((c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z, 1.0);
        const glm::dvec4 q = v * (w * corner);
        if (p.clip == ClipKind::parallel) {
          if (std::abs(q.x) + err.x > 1.0 || std::abs(q.y) + err.y > 1.0) return false;
          if (q.z - err.z < -1.0 || q.z + err.z > 0.0) return false;
        } else {  // perspective: |x| <= -z, |y| <= -z, -1 <= z <= z_min
          const double bound = -(q.z + err.z);
          if (std::abs(q.x) + err.x > bound || std::abs(q.y) + err.y > bound) return false;
          if (q.z - err.z < -1.0 || q.z + err.z > z_min - kMargin * std::abs(z_min)) return false;
        }
      }
    }
  }
  return true;
}

ElaborationPlan plan_elaboration(const config::Config& cfg, const SceneProgram& p) {
  ElaborationPlan plan;
  if (cfg.platform.elaborate == config::Elaborate::all) return plan;
  if (!p.has_3d()) {
    plan.world = plan.view = plan.projection = plan.screen = false;
    plan.left_out = {"world: no 3D geometry", "view: no 3D geometry", "projection: no 3D geometry",
                     "screen: no 3D geometry"};
  } else if (!p.normalize_projection &&
             std::all_of(p.frames.begin(), p.frames.end(), [](const FrameSetup& f) { return is_identity(f.projection); })) {
    plan.projection = false;
    plan.left_out.push_back("projection: parallel projection (identity, no divide by w)");
  }
  // Line strips are assembled into lines in the clipper (its LineAssembler,
  // with the STRIP_RESTART markers), so a strip scene keeps it.
  if (cfg.platform.elaborate == config::Elaborate::minimal && p.primitive == Primitive::line_list &&
      geometry_inside_volume(p)) {
    plan.clipper = false;
    plan.left_out.push_back("clipper: no line can leave the clip volume");
  }
  return plan;
}

}  // namespace gfx::program
