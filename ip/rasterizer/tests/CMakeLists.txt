gfx_add_test(rasterizer_test SOURCES line_drawer_test.cpp line_properties_test.cpp
  LIBS gfx_rasterizer)
