# SPDX-License-Identifier: Apache-2.0
# Register bank: the accelerator's memory-mapped registers as a TLM-2.0
# target, on the reusable target base Peripheral (src/peripheral.cpp). Its
# register map is firmware_stubs/include/gfx3d_regs.h (target
# gfx_firmware_headers), shared with the C driver.
add_library(gfx_register_bank src/peripheral.cpp src/register.cpp src/register_bank.cpp src/zbt_window.cpp
            src/access_log.cpp)
target_include_directories(gfx_register_bank PUBLIC include)
target_link_libraries(gfx_register_bank PUBLIC gfx_firmware_headers PkgConfig::SYSTEMC gfx_log
                      PRIVATE fmt::fmt)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()
