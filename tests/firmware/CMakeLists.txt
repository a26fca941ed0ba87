# SPDX-License-Identifier: Apache-2.0
# Firmware that users bring, built by build-firmware both ways (RV32 ELF and
# host .so) by the normal build, and the tests that run them with `vp run`
# (each run its own vp process): the example's RV32 build against its host
# build, a user's firmware both ways, hangs (deadlock, time limit, SIGINT),
# faults, exit codes, the scene image in both layouts, and a gdb-multiarch
# session.
set(FW ${CMAKE_CURRENT_BINARY_DIR})
set(SRC ${CMAKE_CURRENT_SOURCE_DIR})
set(GFX_TEST_FIRMWARE)
foreach(t rv32 host)
  if(t STREQUAL rv32)
    set(ext elf)
  else()
    set(ext so)
  endif()
  gfx_firmware(fw_user_lines_${t} ${t} ${FW}/user_lines.${ext} SOURCES ${SRC}/user_lines.c)
  gfx_firmware(fw_hang_irq_${t} ${t} ${FW}/hang_irq.${ext} SOURCES ${SRC}/hang.c)
  gfx_firmware(fw_hang_poll_${t} ${t} ${FW}/hang_poll.${ext} SOURCES ${SRC}/hang.c FLAGS -DHANG_POLL=1)
  gfx_firmware(fw_exit3_${t} ${t} ${FW}/exit3.${ext} SOURCES ${SRC}/faults.c)
  gfx_firmware(fw_scene_probe_${t} ${t} ${FW}/scene_probe.${ext} SOURCES ${SRC}/scene_probe.c)
  list(APPEND GFX_TEST_FIRMWARE fw_user_lines_${t} fw_hang_irq_${t} fw_hang_poll_${t} fw_exit3_${t}
       fw_scene_probe_${t})
endforeach()
gfx_firmware(fw_bus_error_rv32 rv32 ${FW}/bus_error.elf SOURCES ${SRC}/faults.c FLAGS -DFAULT_BUS_ERROR)
gfx_firmware(fw_illegal_rv32 rv32 ${FW}/illegal.elf SOURCES ${SRC}/faults.c FLAGS -DFAULT_ILLEGAL)
list(APPEND GFX_TEST_FIRMWARE fw_bus_error_rv32 fw_illegal_rv32)

set(FW_DEFS VP_BINARY="$<TARGET_FILE:vp>" FIRMWARE_DIR="${FW}" EXAMPLE_RV32_ELF="${GFX_EXAMPLE_RV32_ELF}" EXAMPLE_HOST_SO="${GFX_EXAMPLE_HOST_SO}")
gfx_add_test(firmware_run_test SOURCES firmware_run_test.cpp
  LIBS gfx_vp_runner gfx_output nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(firmware_run_test PRIVATE ${FW_DEFS})
add_dependencies(firmware_run_test ${GFX_TEST_FIRMWARE} gfx_example_host)
gfx_add_test(firmware_hang_test SOURCES firmware_hang_test.cpp
  LIBS gfx_vp_runner gfx_output nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(firmware_hang_test PRIVATE ${FW_DEFS})
add_dependencies(firmware_hang_test ${GFX_TEST_FIRMWARE})

find_program(GFX_GDB_MULTIARCH gdb-multiarch)
gfx_add_test(firmware_gdb_test SOURCES firmware_gdb_test.cpp
  LIBS gfx_vp_runner gfx_output nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(firmware_gdb_test PRIVATE ${FW_DEFS} GDB_MULTIARCH="${GFX_GDB_MULTIARCH}")
add_dependencies(firmware_gdb_test vp gfx_example_rv32)
