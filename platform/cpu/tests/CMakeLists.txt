# SPDX-License-Identifier: Apache-2.0
# One SystemC elaboration per executable; tests/support/sc_gtest_main.cpp explains.
# The firmware programs are C files compiled as C (with -fexceptions, as the
# firmware library is, so unwinding may cross them).
add_library(gfx_cpu_test_firmware STATIC hal_test_firmware.c)
target_link_libraries(gfx_cpu_test_firmware PUBLIC gfx_firmware_vp)
target_include_directories(gfx_cpu_test_firmware PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(gfx_cpu_test_firmware PRIVATE -fexceptions -pedantic)

gfx_add_test(cpu_hal_test SYSTEMC
  SOURCES cpu_hal_test.cpp
  LIBS gfx_cpu gfx_cpu_test_firmware)

gfx_add_test(draw_scene_test SYSTEMC
  SOURCES draw_scene_test.cpp
  LIBS gfx_cpu gfx_register_bank)

# Firmware misuse: one C program per misuse, run by the CPU model
# through the HAL against the register bank and a fake accelerator.
add_library(gfx_cpu_misuse_firmware STATIC misuse_firmware.c)
target_link_libraries(gfx_cpu_misuse_firmware PUBLIC gfx_firmware_vp)
target_include_directories(gfx_cpu_misuse_firmware PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(gfx_cpu_misuse_firmware PRIVATE -fexceptions -pedantic)

gfx_add_test(firmware_misuse_test SYSTEMC
  SOURCES firmware_misuse_test.cpp
  LIBS gfx_cpu gfx_register_bank gfx_cpu_misuse_firmware)

# The RV32 simulator's parts without a simulation: decoding, the ELF reader,
# the scene image in the target's layout.
# SYSTEMC: gfx_cpu pulls in libsystemc.so, which needs an sc_main where the
# linker keeps every library (the sanitizer build).
gfx_add_test(rv32_parts_test SYSTEMC SOURCES rv32_parts_test.cpp LIBS gfx_cpu)

# Unicorn is loaded when the simulator is first made, not at start: its own
# executable, so no earlier test in the process has loaded it.
gfx_add_test(unicorn_load_test SYSTEMC SOURCES unicorn_load_test.cpp LIBS gfx_cpu)
