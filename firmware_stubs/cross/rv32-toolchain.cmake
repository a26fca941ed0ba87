# SPDX-License-Identifier: Apache-2.0
# CMake toolchain file for firmware of the gfx3d platform on RV32 (MicroBlaze
# V is RISC-V), for users whose firmware has a CMake build:
#
#   cmake -S my_firmware -B build-rv32 -DCMAKE_TOOLCHAIN_FILE=<gfx3d-vp>/firmware_stubs/cross/rv32-toolchain.cmake
#
# and in my_firmware/CMakeLists.txt:
#
#   add_executable(my_firmware.elf main.c ${GFX3D_FIRMWARE_SOURCES})
#   target_include_directories(my_firmware.elf PRIVATE ${GFX3D_FIRMWARE_INCLUDE_DIRS})
#   target_link_options(my_firmware.elf PRIVATE ${GFX3D_FIRMWARE_LINK_OPTIONS})
#
# which builds what `firmware_stubs/build-firmware rv32` builds: the sources
# with the driver, the bare-metal HAL, crt0 and the linker script, -g.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR riscv32)
if(NOT CMAKE_C_COMPILER)
  set(CMAKE_C_COMPILER riscv64-unknown-elf-gcc)
endif()
if(NOT CMAKE_ASM_COMPILER)
  set(CMAKE_ASM_COMPILER ${CMAKE_C_COMPILER})
endif()
# No C library on the target: try-compiles build a static library.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(CMAKE_C_FLAGS_INIT "-march=rv32imc -mabi=ilp32 -std=c99 -g -ffreestanding -ffunction-sections -fdata-sections")
set(CMAKE_ASM_FLAGS_INIT "-march=rv32imc -mabi=ilp32 -g")
set(CMAKE_EXE_LINKER_FLAGS_INIT "-march=rv32imc -mabi=ilp32 -nostdlib -nostartfiles -static")

get_filename_component(GFX3D_FIRMWARE_DIR "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
set(GFX3D_FIRMWARE_INCLUDE_DIRS ${GFX3D_FIRMWARE_DIR}/include ${GFX3D_FIRMWARE_DIR}/driver ${GFX3D_FIRMWARE_DIR}/examples)
set(GFX3D_FIRMWARE_SOURCES ${GFX3D_FIRMWARE_DIR}/cross/crt0.S ${GFX3D_FIRMWARE_DIR}/driver/gfx3d.c
    ${GFX3D_FIRMWARE_DIR}/hal/baremetal/xil_io_baremetal.c)
set(GFX3D_FIRMWARE_LINK_OPTIONS -T ${GFX3D_FIRMWARE_DIR}/cross/link.ld -Wl,--gc-sections -Wl,--no-warn-rwx-segments
    -lgcc)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
