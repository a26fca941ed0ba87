# SPDX-License-Identifier: Apache-2.0
gfx_add_test(program_test
  SOURCES elaboration_plan_test.cpp program_test.cpp
  LIBS gfx_program gfx_scene gfx_config gfx_reference glm::glm)
