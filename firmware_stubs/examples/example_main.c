/* SPDX-License-Identifier: Apache-2.0 */
/* example_main.c: the example firmware as a program of its own, for the
 * RV32 build (the instruction-set simulator's, platform.cpu.isa: rv32) and a
 * host shared object: it draws the scene the platform placed for it. */
#include "draw_scene.h"

int main(void) { return draw_scene_firmware(); }
