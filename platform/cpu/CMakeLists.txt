# The MicroBlaze-like CPU model: a TLM-2.0 initiator that runs C firmware
# (firmware_stubs) through the virtual platform's HAL back end.
add_library(gfx_cpu src/cpu.cpp)
target_include_directories(gfx_cpu PUBLIC include)
target_link_libraries(gfx_cpu PUBLIC gfx_firmware_vp PkgConfig::SYSTEMC PRIVATE fmt::fmt)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()
