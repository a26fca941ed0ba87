// SPDX-License-Identifier: Apache-2.0
// The scene image in the host's layout and in the RV32 target's.
#include "gfx/cpu/scene_image.h"

#include <cstring>
#include <stdexcept>

#include "gfx3d_regs.h"

namespace gfx::cpu {

namespace {

std::uint32_t clip_volume(program::ClipKind k) {
  switch (k) {
    case program::ClipKind::parallel: return GFX3D_CLIP_PARALLEL;
    case program::ClipKind::perspective: return GFX3D_CLIP_PERSPECTIVE;
    case program::ClipKind::homogeneous: return GFX3D_CLIP_HOMOGENEOUS;
  }
  return GFX3D_CLIP_PERSPECTIVE;
}

void copy(float (&dst)[4][4], const program::FloatRows& src) {
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) dst[r][c] = src[r][c];
}

std::vector<std::uint32_t> strip_starts(const program::SceneObject& so) {
  std::vector<std::uint32_t> starts{0};
  std::uint32_t n = 0;
  for (const auto& strip : so.strips) starts.push_back(n += static_cast<std::uint32_t>(strip.size()));
  return starts;
}

}  // namespace

HostSceneImage::HostSceneImage(const program::SceneProgram& p) {
  data_.resize(p.objects.size());
  for (std::size_t o = 0; o < p.objects.size(); ++o) {
    const program::SceneObject& so = p.objects[o];
    ObjectData& d = data_[o];
    // Written in place (an insert a vertex or an edge was most of the
    // image's build: 105,000 edges in the sphere).
    d.positions.resize(3 * so.positions.size());
    for (std::size_t k = 0; k < so.positions.size(); ++k) {
      d.positions[3 * k] = so.positions[k].x;
      d.positions[3 * k + 1] = so.positions[k].y;
      d.positions[3 * k + 2] = so.positions[k].z;
    }
    d.edges.resize(2 * so.edges.size());
    for (std::size_t k = 0; k < so.edges.size(); ++k) {
      d.edges[2 * k] = so.edges[k][0];
      d.edges[2 * k + 1] = so.edges[k][1];
    }
    d.strip_starts = strip_starts(so);
    for (const auto& strip : so.strips) d.strip_indices.insert(d.strip_indices.end(), strip.begin(), strip.end());
    gfx3d_object ob{};
    ob.vertex_count = static_cast<std::uint32_t>(so.positions.size());
    ob.edge_count = static_cast<std::uint32_t>(so.edges.size());
    ob.positions = d.positions.data();
    ob.edges = d.edges.data();
    ob.strip_count = static_cast<std::uint32_t>(so.strips.size());
    ob.strip_starts = d.strip_starts.data();
    ob.strip_indices = d.strip_indices.data();
    objects_.push_back(ob);
  }
  object_params_.resize(p.frames.size());
  for (std::size_t k = 0; k < p.frames.size(); ++k) {
    const program::FrameSetup& f = p.frames[k];
    for (const program::ObjectSetup& os : f.objects) {
      gfx3d_object_params op{};
      copy(op.world, os.world);
      op.color = os.color;
      object_params_[k].push_back(op);
    }
    gfx3d_frame_params fp{};
    if (!f.objects.empty()) {
      copy(fp.world, f.objects.front().world);
      fp.color = f.objects.front().color;
    }
    copy(fp.view, f.view);
    copy(fp.projection, f.projection);
    copy(fp.screen, f.screen);
    fp.background = f.background;
    fp.clip_volume = clip_volume(p.clip);
    fp.clip_zmin = p.z_min;
    fp.color_2d = f.color_2d;
    fp.objects = object_params_[k].data();
    frames_.push_back(fp);
  }
  for (const auto& l : p.lines_2d) lines_2d_.insert(lines_2d_.end(), {l.x0, l.y0, l.x1, l.y1});
  image_.line2d_count = static_cast<std::uint32_t>(p.lines_2d.size());
  image_.lines_2d = lines_2d_.data();
  image_.frame_count = static_cast<std::uint32_t>(frames_.size());
  image_.normalize = p.normalize_projection ? GFX3D_CONTROL_NORM_PROJECTION : 0u;
  image_.frames = frames_.data();
  image_.object_count = static_cast<std::uint32_t>(objects_.size());
  image_.objects = objects_.data();
  image_.line_strip = p.primitive == program::Primitive::line_strip ? 1u : 0u;
}

namespace {

// The target's layout of gfx3d_scene.h under ILP32 (every member 4 bytes,
// so no padding): sizes in bytes. firmware_stubs/cross/scene_layout_check.c
// checks the same numbers against the cross compiler's sizeof/offsetof.
constexpr std::uint32_t kHeaderSize = 8;        // magic, bytes
constexpr std::uint32_t kImageSize = 12 * 4;    // struct gfx3d_scene_image
constexpr std::uint32_t kObjectSize = 7 * 4;    // struct gfx3d_object
constexpr std::uint32_t kParamsSize = 17 * 4;   // struct gfx3d_object_params
constexpr std::uint32_t kFrameSize = 70 * 4;    // struct gfx3d_frame_params

// Little-endian words at target addresses base + offset.
class Region {
 public:
  explicit Region(std::uint32_t base) : base_(base) {}
  // Reserves n bytes (zero) and returns their target address (0 for n = 0: NULL).
  std::uint32_t alloc(std::size_t n) {
    if (n == 0) return 0;
    const std::size_t at = bytes_.size();
    if (base_ + at + n > 0x100000000ull) throw std::length_error("the scene image does not fit a 32-bit address space");
    bytes_.resize(at + (n + 3) / 4 * 4);
    return base_ + static_cast<std::uint32_t>(at);
  }
  void u32(std::uint32_t addr, std::uint32_t v) {
    const std::size_t at = addr - base_;
    for (int b = 0; b < 4; ++b) bytes_[at + b] = static_cast<std::uint8_t>(v >> (8 * b));
  }
  void f32(std::uint32_t addr, float v) {
    std::uint32_t u;
    std::memcpy(&u, &v, 4);
    u32(addr, u);
  }
  void matrix(std::uint32_t addr, const program::FloatRows& m) {
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) f32(addr + 4 * (4 * r + c), m[r][c]);
  }
  std::uint32_t words(const std::vector<std::uint32_t>& v) {
    const std::uint32_t a = alloc(4 * v.size());
    for (std::size_t i = 0; i < v.size(); ++i) u32(a + 4 * static_cast<std::uint32_t>(i), v[i]);
    return a;
  }
  std::uint32_t floats(const std::vector<float>& v) {
    const std::uint32_t a = alloc(4 * v.size());
    for (std::size_t i = 0; i < v.size(); ++i) f32(a + 4 * static_cast<std::uint32_t>(i), v[i]);
    return a;
  }
  std::vector<std::uint8_t> take() { return std::move(bytes_); }

 private:
  std::uint32_t base_;
  std::vector<std::uint8_t> bytes_;
};

}  // namespace

std::vector<std::uint8_t> rv32_scene_image(const program::SceneProgram& p, std::uint32_t base) {
  Region r(base);
  const std::uint32_t header = r.alloc(kHeaderSize);
  const std::uint32_t image = r.alloc(kImageSize);
  const std::uint32_t objects = r.alloc(kObjectSize * p.objects.size());
  const std::uint32_t frames = r.alloc(kFrameSize * p.frames.size());
  for (std::size_t o = 0; o < p.objects.size(); ++o) {
    const program::SceneObject& so = p.objects[o];
    std::vector<float> pos;
    for (const auto& v : so.positions) pos.insert(pos.end(), {v.x, v.y, v.z});
    std::vector<std::uint32_t> edges, indices;
    for (const auto& e : so.edges) edges.insert(edges.end(), {e[0], e[1]});
    for (const auto& strip : so.strips) indices.insert(indices.end(), strip.begin(), strip.end());
    const std::uint32_t ob = objects + kObjectSize * static_cast<std::uint32_t>(o);
    r.u32(ob + 0, static_cast<std::uint32_t>(so.positions.size()));
    r.u32(ob + 4, static_cast<std::uint32_t>(so.edges.size()));
    r.u32(ob + 8, r.floats(pos));
    r.u32(ob + 12, r.words(edges));
    r.u32(ob + 16, static_cast<std::uint32_t>(so.strips.size()));
    r.u32(ob + 20, r.words(strip_starts(so)));
    r.u32(ob + 24, r.words(indices));
  }
  for (std::size_t k = 0; k < p.frames.size(); ++k) {
    const program::FrameSetup& f = p.frames[k];
    const std::uint32_t params = r.alloc(kParamsSize * f.objects.size());
    for (std::size_t o = 0; o < f.objects.size(); ++o) {
      const std::uint32_t op = params + kParamsSize * static_cast<std::uint32_t>(o);
      r.matrix(op, f.objects[o].world);
      r.u32(op + 64, f.objects[o].color);
    }
    const std::uint32_t fp = frames + kFrameSize * static_cast<std::uint32_t>(k);
    if (!f.objects.empty()) {
      r.matrix(fp, f.objects.front().world);
      r.u32(fp + 256, f.objects.front().color);
    }
    r.matrix(fp + 64, f.view);
    r.matrix(fp + 128, f.projection);
    r.matrix(fp + 192, f.screen);
    r.u32(fp + 260, f.background);
    r.u32(fp + 264, clip_volume(p.clip));
    r.f32(fp + 268, p.z_min);
    r.u32(fp + 272, f.color_2d);
    r.u32(fp + 276, params);
  }
  std::vector<float> lines;
  for (const auto& l : p.lines_2d) lines.insert(lines.end(), {l.x0, l.y0, l.x1, l.y1});
  const std::uint32_t lines_at = r.floats(lines);
  // struct gfx3d_scene_image, member by member.
  r.u32(image + 0, static_cast<std::uint32_t>(p.frames.size()));
  r.u32(image + 4, 0);   // vertex_count: the objects below carry the geometry
  r.u32(image + 8, 0);   // edge_count
  r.u32(image + 12, p.normalize_projection ? GFX3D_CONTROL_NORM_PROJECTION : 0u);
  r.u32(image + 16, 0);  // positions
  r.u32(image + 20, 0);  // edges
  r.u32(image + 24, frames);
  r.u32(image + 28, static_cast<std::uint32_t>(p.lines_2d.size()));
  r.u32(image + 32, lines_at);
  r.u32(image + 36, static_cast<std::uint32_t>(p.objects.size()));
  r.u32(image + 40, objects);
  r.u32(image + 44, p.primitive == program::Primitive::line_strip ? 1u : 0u);
  std::vector<std::uint8_t> bytes = r.take();
  const std::uint32_t total = static_cast<std::uint32_t>(bytes.size());
  for (int b = 0; b < 4; ++b) {
    bytes[header - base + b] = static_cast<std::uint8_t>(GFX3D_SCENE_MAGIC >> (8 * b));
    bytes[header - base + 4 + b] = static_cast<std::uint8_t>(total >> (8 * b));
  }
  return bytes;
}

}  // namespace gfx::cpu
