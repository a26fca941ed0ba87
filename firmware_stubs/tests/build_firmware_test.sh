#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# firmware_stubs/build-firmware and cross/rv32-toolchain.cmake, as a user
# runs them: the example both ways (an RV32 ELF with debug information and
# _exit, a host .so exporting main and the HAL binding), a compile error
# (the compiler's message, non-zero exit, no output file), bad command lines
# (exit 2, one line), and a small CMake project built with the toolchain
# file.   tests/build_firmware_test.sh OUT_DIR
set -uo pipefail
# readelf is never piped into grep -q: grep stops at the first match, readelf
# then dies of SIGPIPE and pipefail turns a found string into a failure.
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:?usage: build_firmware_test.sh OUT_DIR}"
rm -rf "$out"
mkdir -p "$out"
bf="$here/build-firmware"
failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}
ex=("$here/examples/example_main.c" "$here/examples/draw_scene.c")

"$bf" rv32 -o "$out/ex.elf" -Werror -pedantic "${ex[@]}" >"$out/rv32.log" 2>&1 || fail "rv32 build: $(cat "$out/rv32.log")"
grep -q "ELF32" <<<"$(readelf -h "$out/ex.elf" 2>/dev/null)" || fail "rv32: not ELF32"
grep -q "RISC-V" <<<"$(readelf -h "$out/ex.elf" 2>/dev/null)" || fail "rv32: not RISC-V"
grep -q "debug_info" <<<"$(readelf -S "$out/ex.elf" 2>/dev/null)" || fail "rv32: no -g debug information"
grep -q " _exit$" <<<"$(readelf -s "$out/ex.elf" 2>/dev/null)" || fail "rv32: no _exit (crt0)"

"$bf" host -o "$out/ex.so" -Werror -pedantic "${ex[@]}" >"$out/host.log" 2>&1 || fail "host build: $(cat "$out/host.log")"
grep -q "DYN" <<<"$(readelf -h "$out/ex.so" 2>/dev/null)" || fail "host: not a shared object"
for sym in main gfx_hal_vp_bind gfx_hal_vp_abi; do
  grep -q " $sym$" <<<"$(readelf --dyn-syms "$out/ex.so" 2>/dev/null)" || fail "host: $sym not exported"
done
grep -q " Xil_Out32$" <<<"$(readelf --dyn-syms "$out/ex.so" 2>/dev/null)" && fail "host: the HAL's Xil_Out32 is exported (it must stay local)"
grep -q "debug_info" <<<"$(readelf -S "$out/ex.so" 2>/dev/null)" || fail "host: no -g debug information"

# A compile error: the compiler's message (file and line), non-zero, no output.
printf 'int main(void) {\n  return undeclared_thing;\n}\n' >"$out/bad.c"
for target in rv32 host; do
  "$bf" "$target" -o "$out/bad.$target" "$out/bad.c" >"$out/bad.$target.log" 2>&1
  rc=$?
  [ "$rc" -ne 0 ] || fail "$target: a compile error exited 0"
  grep -q "bad.c:2" "$out/bad.$target.log" || fail "$target: no compiler message naming bad.c:2: $(cat "$out/bad.$target.log")"
  [ ! -e "$out/bad.$target" ] || fail "$target: a failed build left its output"
done

# Bad command lines: exit 2, one line.
check_usage() {
  local want="$1"
  shift
  "$bf" "$@" >"$out/usage.log" 2>&1
  local rc=$?
  [ "$rc" -eq 2 ] || fail "build-firmware $*: exit $rc, not 2"
  [ "$(wc -l <"$out/usage.log")" -eq 1 ] || fail "build-firmware $*: not one line: $(cat "$out/usage.log")"
  grep -q "$want" "$out/usage.log" || fail "build-firmware $*: no '$want' in: $(cat "$out/usage.log")"
}
check_usage "unknown target 'arm'" arm -o x.elf "${ex[0]}"
check_usage "no output file" rv32 "${ex[0]}"
check_usage "no source files" rv32 -o "$out/x.elf"
check_usage "no such source file" host -o "$out/x.so" "$out/missing.c"

# The toolchain file: a user's CMake project.
proj="$out/cmake_project"
mkdir -p "$proj"
cp "$here/examples/example_main.c" "$here/examples/draw_scene.c" "$proj/"
cat >"$proj/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.20)
project(user_firmware C ASM)
add_executable(user_firmware.elf example_main.c draw_scene.c ${GFX3D_FIRMWARE_SOURCES})
target_include_directories(user_firmware.elf PRIVATE ${GFX3D_FIRMWARE_INCLUDE_DIRS})
target_link_options(user_firmware.elf PRIVATE ${GFX3D_FIRMWARE_LINK_OPTIONS})
CMAKE
if cmake -S "$proj" -B "$proj/build" -DCMAKE_TOOLCHAIN_FILE="$here/cross/rv32-toolchain.cmake" \
  -DCMAKE_C_COMPILER="${RV32_CC:-riscv64-unknown-elf-gcc}" >"$out/cmake.log" 2>&1 &&
  cmake --build "$proj/build" >>"$out/cmake.log" 2>&1; then
  grep -q "RISC-V" <<<"$(readelf -h "$proj/build/user_firmware.elf" 2>/dev/null)" || fail "toolchain file: not a RISC-V ELF"
  grep -q " _exit$" <<<"$(readelf -s "$proj/build/user_firmware.elf" 2>/dev/null)" || fail "toolchain file: no crt0"
else
  fail "toolchain file: $(tail -20 "$out/cmake.log")"
fi

if [ "$failures" -ne 0 ]; then
  echo "build_firmware_test: $failures failure(s)" >&2
  exit 1
fi
echo "build_firmware_test: OK"
