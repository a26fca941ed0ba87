#!/usr/bin/env bash
# Cross-compiles the driver, the example firmware and the bare-metal HAL for
# a 32-bit bare-metal RISC-V target (MicroBlaze V is RISC-V) with warnings as
# errors, then links them with a tiny crt0 into an ELF image.
#   firmware_stubs/cross/build.sh [OUT_DIR]     (default: a temporary dir)
# Exit status 0 only if every step passes. CC may override the compiler.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
fw="$(dirname "$here")"
out="${1:-$(mktemp -d)}"
mkdir -p "$out"
cc="${CC:-riscv64-unknown-elf-gcc}"

if ! command -v "$cc" >/dev/null 2>&1; then
  echo "cross/build.sh: $cc not found (install gcc-riscv64-unknown-elf: scripts/install-deps)" >&2
  exit 1
fi

arch=(-march=rv32imc -mabi=ilp32)
cflags=("${arch[@]}" -ffreestanding -nostdlib -std=c99 -Wall -Wextra -Werror -pedantic -Os
        -ffunction-sections -fdata-sections
        -I"$fw/include" -I"$fw/driver" -I"$fw/examples")

sources=(
  "$fw/driver/gfx3d.c"
  "$fw/examples/draw_scene.c"
  "$fw/hal/baremetal/xil_io_baremetal.c"
  "$here/baremetal_main.c"
)
objects=()
for src in "${sources[@]}"; do
  obj="$out/$(basename "${src%.c}").o"
  "$cc" "${cflags[@]}" -c "$src" -o "$obj"
  objects+=("$obj")
done
"$cc" "${arch[@]}" -c "$here/crt0.S" -o "$out/crt0.o"

# No libc: the link fails if the firmware calls anything outside itself
# (libgcc only for compiler helpers).
"$cc" "${arch[@]}" -nostdlib -nostartfiles -static -T "$here/link.ld" -Wl,--gc-sections \
  "$out/crt0.o" "${objects[@]}" -lgcc -o "$out/gfx3d_firmware.elf"

size="$(command -v riscv64-unknown-elf-size || true)"
if [ -n "$size" ]; then "$size" "$out/gfx3d_firmware.elf"; fi
echo "cross/build.sh: OK: $out/gfx3d_firmware.elf"
