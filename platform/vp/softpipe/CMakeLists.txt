# SPDX-License-Identifier: Apache-2.0
# vp-softpipe: the scene's edges drawn by Mesa (OSMesa, GL_LINES), the
# yardstick of `vp bench`. A separate executable, so `vp` itself does not load
# Mesa at every start; built only when OSMesa (libosmesa6-dev) is found.
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
if(OSMESA_FOUND)
  add_executable(vp-softpipe softpipe_main.cpp)
  target_link_libraries(vp-softpipe PRIVATE PkgConfig::OSMESA CLI11::CLI11 nlohmann_json::nlohmann_json gfx_config
                        gfx_program gfx_frame_buffer)
  set_target_properties(vp-softpipe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
else()
  message(STATUS "OSMesa not found: vp bench runs without the softpipe comparison")
endif()
