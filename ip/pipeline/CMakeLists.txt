# Pipeline items and stage kernels shared by every fidelity level.
add_library(gfx_pipeline INTERFACE)
target_include_directories(gfx_pipeline INTERFACE include)
target_link_libraries(gfx_pipeline INTERFACE gfx_numeric gfx_matrix_transform gfx_clipper gfx_float_to_int
                      gfx_rasterizer gfx_frame_buffer)
