# SPDX-License-Identifier: Apache-2.0
# `vp`: the platform's command line. Every *_command.cpp here is a
# sub-command (registered in main.cpp), so adding one needs no edit here.
#
# The files are compiled as one translation unit (vp_unity.cpp, written into
# the build folder, one #include per file): each of them includes CLI11, a
# header-only library whose code every file that includes it compiles again
# (about 5 s of CPU a file at -O2), and most include SystemC and the
# platform's top too. A file with a using-directive at namespace scope
# (`using namespace` at the start of a line) is compiled alone, so the names
# it brings in reach no other file. The #include lines name the files
# relative to this folder (found through its include path), not by their
# absolute paths as CMake's UNITY_BUILD writes them, so the unity file is the
# same in every clone and hits the shared compiler cache. Names at namespace
# scope, in anonymous namespaces too, must differ from file to file.
# GFX_VP_UNITY=OFF compiles every file alone (quicker after an edit to one).
option(GFX_VP_UNITY "Compile vp's files as one translation unit" ON)
file(GLOB VP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# build_info.cpp alone is compiled with vp's version and GFX_SOURCE_DIR (where
# vp finds the repository's files it defaults to when run from elsewhere): a
# path on every file's compile line would make each clone miss the compiler
# cache for all of vp.
list(REMOVE_ITEM VP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/build_info.cpp)
if(GFX_VP_UNITY)
  set(unity "// The files of vp as one translation unit (platform/vp/CMakeLists.txt).\n")
  set(alone)
  foreach(src ${VP_SOURCES})
    file(STRINGS ${src} directives REGEX "^using namespace ")
    get_filename_component(name ${src} NAME)
    if(directives)
      list(APPEND alone ${src})
    else()
      string(APPEND unity "#include \"${name}\"\n")
    endif()
  endforeach()
  file(CONFIGURE OUTPUT vp_unity.cpp CONTENT "${unity}")
  set(VP_SOURCES ${CMAKE_CURRENT_BINARY_DIR}/vp_unity.cpp ${alone})
endif()
add_executable(vp ${VP_SOURCES} build_info.cpp)
target_include_directories(vp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gfx_no_fuzz_coverage(vp)
target_link_libraries(vp PRIVATE CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json gfx_config gfx_scene gfx_program
                      gfx_reference gfx_output gfx_top)
set_source_files_properties(build_info.cpp PROPERTIES COMPILE_DEFINITIONS
                            "GFX_VERSION=\"${PROJECT_VERSION}\";GFX_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
set_target_properties(vp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_subdirectory(softpipe)
