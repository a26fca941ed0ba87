# SPDX-License-Identifier: Apache-2.0
gfx_add_test(scene_test
  SOURCES obj_test.cpp builtins_test.cpp scene_mesh_test.cpp
  LIBS gfx_scene gfx_config)
