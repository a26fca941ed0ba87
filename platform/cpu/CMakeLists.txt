# SPDX-License-Identifier: Apache-2.0
# The CPU models that run the firmware: the host-code CPU (C firmware through
# the virtual platform's HAL back end, linked in or a dlopen'd .so) and the
# RV32 instruction-set simulator (Unicorn; ELFs read with libelf; a GDB
# stub), behind one factory (cpu_system.h).
pkg_check_modules(UNICORN REQUIRED IMPORTED_TARGET unicorn)
pkg_check_modules(LIBELF REQUIRED IMPORTED_TARGET libelf)

add_library(gfx_cpu src/cpu.cpp src/elf_image.cpp src/scene_image.cpp src/rv32_iss.cpp src/gdb_stub.cpp
            src/firmware.cpp src/cpu_system.cpp src/example_rv32_elf.c)
target_include_directories(gfx_cpu PUBLIC include)
target_link_libraries(gfx_cpu PUBLIC gfx_firmware_vp gfx_config gfx_program gfx_output gfx_register_bank
                      PkgConfig::SYSTEMC PRIVATE fmt::fmt PkgConfig::UNICORN PkgConfig::LIBELF ${CMAKE_DL_LIBS})
target_compile_definitions(gfx_cpu PRIVATE GFX_EXAMPLE_RV32_ELF="${GFX_EXAMPLE_RV32_ELF}")
# The example's RV32 ELF is linked in as bytes (.incbin): rebuild when it changes.
add_dependencies(gfx_cpu gfx_example_rv32)
set_source_files_properties(src/example_rv32_elf.c PROPERTIES OBJECT_DEPENDS ${GFX_EXAMPLE_RV32_ELF})

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()
