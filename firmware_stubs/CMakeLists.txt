# SPDX-License-Identifier: Apache-2.0
# Firmware (C99, compiled as C): the HAL with the Xilinx standalone-BSP shape,
# the register map (include/gfx3d_regs.h, shared with ip/register_bank), the
# accelerator's driver, the example firmware, and build-firmware (a user's
# firmware as an RV32 ELF or a host .so).

# The headers alone: the register map, the scene image, the HAL interface.
add_library(gfx_firmware_headers INTERFACE)
target_include_directories(gfx_firmware_headers INTERFACE include)

# The firmware for the host, with the virtual platform's HAL back end: each
# Xil_In32/Xil_Out32 goes to the CPU model bound by gfx_hal_vp_bind.
add_library(gfx_firmware_vp STATIC
  driver/gfx3d.c
  examples/draw_scene.c
  hal/vp/xil_io_vp.c)
target_include_directories(gfx_firmware_vp PUBLIC include driver examples hal/vp)
target_link_libraries(gfx_firmware_vp PUBLIC gfx_firmware_headers)
# The firmware runs inside SystemC threads whose C++ callbacks may unwind
# (thread kill/reset): let exceptions pass through the C frames.
target_compile_options(gfx_firmware_vp PRIVATE -fexceptions -pedantic)
set_target_properties(gfx_firmware_vp PROPERTIES LINKER_LANGUAGE C)

# The example firmware built with build-firmware, as a user's would be: the
# RV32 ELF (linked into vp for platform.cpu.isa: rv32; with the scene
# layout check, which fails the build if the target's struct layout is not
# the one platform/cpu serialises) and the host .so. A missing cross
# compiler is a failure: scripts/install-deps installs gcc-riscv64-unknown-elf.
find_program(GFX_RISCV_GCC riscv64-unknown-elf-gcc)
if(NOT GFX_RISCV_GCC)
  message(FATAL_ERROR "riscv64-unknown-elf-gcc not found: run scripts/install-deps (the example firmware has an RV32 build)")
endif()
set(GFX_BUILD_FIRMWARE ${CMAKE_CURRENT_SOURCE_DIR}/build-firmware CACHE INTERNAL "")
set(GFX_FIRMWARE_DEPENDS
  ${GFX_BUILD_FIRMWARE} ${CMAKE_CURRENT_SOURCE_DIR}/cross/crt0.S ${CMAKE_CURRENT_SOURCE_DIR}/cross/link.ld
  ${CMAKE_CURRENT_SOURCE_DIR}/driver/gfx3d.c ${CMAKE_CURRENT_SOURCE_DIR}/hal/baremetal/xil_io_baremetal.c
  ${CMAKE_CURRENT_SOURCE_DIR}/hal/vp/xil_io_vp.c ${CMAKE_CURRENT_SOURCE_DIR}/hal/vp/firmware.map
  CACHE INTERNAL "")
file(GLOB GFX_FIRMWARE_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/*.h
     ${CMAKE_CURRENT_SOURCE_DIR}/driver/*.h ${CMAKE_CURRENT_SOURCE_DIR}/examples/*.h ${CMAKE_CURRENT_SOURCE_DIR}/hal/vp/*.h)

# gfx_firmware(NAME rv32|host OUT SOURCES... [FLAGS...]): OUT built by
# build-firmware from SOURCES (warnings as errors), as the custom target NAME.
function(gfx_firmware name target out)
  cmake_parse_arguments(F "" "" "SOURCES;FLAGS" ${ARGN})
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E env RV32_CC=${GFX_RISCV_GCC} CC=${CMAKE_C_COMPILER}
            ${GFX_BUILD_FIRMWARE} ${target} -o ${out} -Werror -pedantic ${F_FLAGS} ${F_SOURCES}
    DEPENDS ${F_SOURCES} ${GFX_FIRMWARE_DEPENDS} ${GFX_FIRMWARE_HEADERS}
    COMMENT "build-firmware ${target}: ${out}" VERBATIM)
  add_custom_target(${name} ALL DEPENDS ${out})
endfunction()

set(GFX_EXAMPLE_RV32_ELF ${CMAKE_CURRENT_BINARY_DIR}/draw_scene_rv32.elf CACHE INTERNAL "")
set(GFX_EXAMPLE_HOST_SO ${CMAKE_CURRENT_BINARY_DIR}/draw_scene_host.so CACHE INTERNAL "")
# -flto: the HAL's Xil_Out32 is out of line (one driver object for both back
# ends); link-time optimisation inlines it as the Xilinx BSP's static inline
# one would be: 4.8 M instead of 10.1 M instructions on the 70,000-triangle
# sphere.
gfx_firmware(gfx_example_rv32 rv32 ${GFX_EXAMPLE_RV32_ELF} SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/examples/example_main.c ${CMAKE_CURRENT_SOURCE_DIR}/examples/draw_scene.c
  ${CMAKE_CURRENT_SOURCE_DIR}/cross/scene_layout_check.c FLAGS -flto)
gfx_firmware(gfx_example_host host ${GFX_EXAMPLE_HOST_SO} SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/examples/example_main.c ${CMAKE_CURRENT_SOURCE_DIR}/examples/draw_scene.c)

# build-firmware itself (both targets, a compile error, bad command lines)
# and the RV32 CMake toolchain file (a small project built with it).
add_test(NAME firmware_cross_build
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/build_firmware_test.sh ${CMAKE_CURRENT_BINARY_DIR}/build_firmware_test)
set_tests_properties(firmware_cross_build PROPERTIES ENVIRONMENT "RV32_CC=${GFX_RISCV_GCC};CC=${CMAKE_C_COMPILER}")
