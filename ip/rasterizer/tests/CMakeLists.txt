# SPDX-License-Identifier: Apache-2.0
gfx_add_test(rasterizer_test SOURCES line_drawer_test.cpp line_properties_test.cpp line_interior_test.cpp
  line_indices_test.cpp
  LIBS gfx_rasterizer)
# The SystemC stage with a ZBT, in the shared stage test bench (ip/pipeline/tests).
gfx_add_test(rasterizer_module_test SYSTEMC SOURCES rasterizer_module_test.cpp
  LIBS gfx_rasterizer_module gfx_stage_bench)
