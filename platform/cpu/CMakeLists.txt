# SPDX-License-Identifier: Apache-2.0
# The CPU models that run the firmware: the host-code CPU (C firmware through
# the virtual platform's HAL back end, linked in or a dlopen'd .so) and the
# RV32 instruction-set simulator (Unicorn; ELFs read with libelf; a GDB
# stub), behind one factory (cpu_system.h). Unicorn is not linked: the
# simulator opens it when it is first made (src/unicorn_api.h), by its
# soname, libunicorn.so.<major version>.
pkg_check_modules(UNICORN REQUIRED unicorn)
string(REGEX MATCH "^[0-9]+" GFX_UNICORN_MAJOR "${UNICORN_VERSION}")
pkg_check_modules(LIBELF REQUIRED IMPORTED_TARGET libelf)

add_library(gfx_cpu src/cpu.cpp src/elf_image.cpp src/scene_image.cpp src/rv32_iss.cpp src/unicorn_api.cpp src/gdb_stub.cpp
            src/firmware.cpp src/cpu_system.cpp src/example_rv32_elf.c)
target_include_directories(gfx_cpu PUBLIC include)
target_link_libraries(gfx_cpu PUBLIC gfx_firmware_vp gfx_config gfx_program gfx_output gfx_register_bank
                      PkgConfig::SYSTEMC PRIVATE fmt::fmt PkgConfig::LIBELF ${CMAKE_DL_LIBS})
target_include_directories(gfx_cpu PRIVATE ${UNICORN_INCLUDE_DIRS})
# Each definition on the files that use it: a build path on every file's
# compile line would make each clone miss the compiler cache for all of them.
set_source_files_properties(src/example_rv32_elf.c src/cpu_system.cpp PROPERTIES COMPILE_DEFINITIONS
                            "GFX_EXAMPLE_RV32_ELF=\"${GFX_EXAMPLE_RV32_ELF}\"")
set_source_files_properties(src/unicorn_api.cpp PROPERTIES COMPILE_DEFINITIONS
                            "GFX_UNICORN_LIBRARY=\"libunicorn.so.${GFX_UNICORN_MAJOR}\"")
# The example's RV32 ELF is linked in as bytes (.incbin): rebuild when it changes.
add_dependencies(gfx_cpu gfx_example_rv32)
set_source_files_properties(src/example_rv32_elf.c PROPERTIES OBJECT_DEPENDS ${GFX_EXAMPLE_RV32_ELF})

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()
