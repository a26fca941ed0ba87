# SPDX-License-Identifier: Apache-2.0
# Clipper tests: outcodes, edge intersection, 3D and 2D clipping, each typed
# over float18, float32 and double.
gfx_add_test(gfx_clipper_tests
  SOURCES outcode_test.cpp outcode_float18_test.cpp edge_intersection_test.cpp clip_line_test.cpp
          clip_line_property_test.cpp clip_line_2d_test.cpp
  LIBS gfx_clipper)

# The clipper's SystemC stage in the shared stage test bench (ip/pipeline/tests).
gfx_add_test(clipper_module_test SYSTEMC SOURCES clipper_module_test.cpp
  LIBS gfx_clipper_module gfx_stage_bench)
