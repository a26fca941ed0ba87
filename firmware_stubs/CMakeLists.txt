# Firmware (C99, compiled as C): the HAL with the Xilinx standalone-BSP shape,
# the register map (include/gfx3d_regs.h, shared with ip/register_bank), the
# accelerator's driver and the example firmware.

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

# The bare-metal cross-compile (driver + example + baremetal HAL, RV32,
# -Werror). A missing cross compiler is a failure, not a skip:
# scripts/install-deps installs gcc-riscv64-unknown-elf.
find_program(GFX_RISCV_GCC riscv64-unknown-elf-gcc)
if(GFX_RISCV_GCC)
  add_test(NAME firmware_cross_build
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cross/build.sh ${CMAKE_CURRENT_BINARY_DIR}/cross)
  set_tests_properties(firmware_cross_build PROPERTIES ENVIRONMENT "CC=${GFX_RISCV_GCC}")
else()
  add_test(NAME firmware_cross_build
    COMMAND sh -c "echo 'riscv64-unknown-elf-gcc not found: run scripts/install-deps' >&2; exit 1")
endif()
