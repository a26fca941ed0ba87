# SPDX-License-Identifier: Apache-2.0
# The platform: configuration and scenes, the scene program the firmware
# streams, the reference pipeline, outputs, the CPU model, and `vp`.
foreach(dir config scene program output reference cpu top vp sweep)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
