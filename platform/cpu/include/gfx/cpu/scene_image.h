// SPDX-License-Identifier: Apache-2.0
// The scene image the firmware draws (firmware_stubs/include/gfx3d_scene.h),
// built from a scene program: for host firmware with host pointers, for the
// RV32 instruction-set simulator serialised in the target's layout (ILP32:
// 4-byte pointers, every field 4-byte aligned) at the address it is placed
// at, behind a gfx3d_scene_header.
#pragma once

#include <cstdint>
#include <vector>

#include "gfx/program/scene_program.h"
#include "gfx3d_scene.h"

namespace gfx::cpu {

// Host layout: the structs of gfx3d_scene.h over vectors this object owns.
class HostSceneImage {
 public:
  explicit HostSceneImage(const program::SceneProgram& p);
  HostSceneImage(const HostSceneImage&) = delete;
  HostSceneImage& operator=(const HostSceneImage&) = delete;

  const gfx3d_scene_image* image() const { return &image_; }

 private:
  struct ObjectData {
    std::vector<float> positions;
    std::vector<std::uint32_t> edges, strip_starts, strip_indices;
  };
  std::vector<ObjectData> data_;
  std::vector<gfx3d_object> objects_;
  std::vector<std::vector<gfx3d_object_params>> object_params_;  // per frame
  std::vector<gfx3d_frame_params> frames_;
  std::vector<float> lines_2d_;
  gfx3d_scene_image image_{};
};

// RV32 layout: the bytes of the region at `base` (header, image, arrays);
// its size is a multiple of 4.
std::vector<std::uint8_t> rv32_scene_image(const program::SceneProgram& p, std::uint32_t base);

}  // namespace gfx::cpu
