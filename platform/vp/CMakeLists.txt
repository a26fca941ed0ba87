# `vp`: the platform's command line.
add_executable(vp main.cpp run_command.cpp)
target_link_libraries(vp PRIVATE CLI11::CLI11 fmt::fmt gfx_config gfx_scene gfx_program gfx_reference gfx_output gfx_top)
set_target_properties(vp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
