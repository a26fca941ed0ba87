// SPDX-License-Identifier: Apache-2.0
// The elaboration plan: which pipeline units a run builds, decided in this
// one place from the scene program and the config (platform.elaborate), and
// followed by the accelerator (fidelity lt, at, cycle) and by the reference.
//
//   all      every unit.
//   scene    (default) no unit the scene never uses: a scene without 3D
//            geometry (only 2D lines) has no world, view, projection or
//            screen unit; a parallel projection (identity projection matrix,
//            no divide by w in any frame) has no projection unit.
//   minimal  scene, and no clipper where no line can need clipping: every
//            2D line inside the screen window, and the scene's bounding box,
//            transformed by each frame's world and view matrices in double,
//            inside the clip volume with a margin of 2^-6 times the sum of
//            the absolute terms (float18 rounds each of the about 20
//            operations on the way by at most 2^-13 of those terms). The
//            clipper returns an accepted line bit for bit, so the frames are
//            those of `all` (the tests check it). Opt-in, because leaving
//            the clipper out models hardware without one: the simulated
//            time changes (the clipper bounds the standard scenes).
// Left-out units are not elaborated at all: no module, no FIFO traffic, no
// entry in stats.json's stages and modules_elaborated.
#pragma once

#include <string>
#include <vector>

#include "gfx/program/scene_program.h"

namespace gfx::config {
struct Config;
}

namespace gfx::program {

struct ElaborationPlan {
  bool world = true, view = true, clipper = true, projection = true, screen = true;
  std::vector<std::string> left_out;  // "unit: why", for the log and stats.json

  // The pipeline stages elaborated, in pipeline order (input, float_to_int
  // and the rasterizer always).
  std::vector<std::string> stages() const;
  bool has(const std::string& stage) const;
};

ElaborationPlan plan_elaboration(const config::Config& config, const SceneProgram& program);

// True when no line of the program can leave the clip volume (3D) or the
// screen window (2D) in any frame, conservatively (see above).
bool geometry_inside_volume(const SceneProgram& program);

}  // namespace gfx::program
