# SPDX-License-Identifier: Apache-2.0
# `vp`: the platform's command line. Every *_command.cpp here is a
# sub-command (registered in main.cpp), so adding one needs no edit here.
file(GLOB VP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vp ${VP_SOURCES})
target_include_directories(vp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vp PRIVATE CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json gfx_config gfx_scene gfx_program
                      gfx_reference gfx_output gfx_top)

# build_info.cpp alone is compiled with vp's version and GFX_SOURCE_DIR (where
# vp finds the repository's files it defaults to when run from elsewhere): a
# path on every file's compile line would make each clone miss the compiler
# cache for all of vp.
set_source_files_properties(build_info.cpp PROPERTIES COMPILE_DEFINITIONS
                            "GFX_VERSION=\"${PROJECT_VERSION}\";GFX_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
set_target_properties(vp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_subdirectory(softpipe)
