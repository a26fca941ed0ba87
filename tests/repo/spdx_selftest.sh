#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# spdx_test.sh can fail: sources planted without the line are named (C, C++,
# CMake, a shell script by its #! line), data files and test inputs are not,
# --add puts the line first (second after #!) without touching the rest, and
# the tree then passes.
#   spdx_selftest.sh SCRATCH_DIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
scratch=${1:?usage: spdx_selftest.sh SCRATCH_DIR}
rm -rf "$scratch" && mkdir -p "$scratch/src" "$scratch/configs" "$scratch/tests/reliability/inputs" "$scratch/build"
fail() { echo "FAIL: $*" >&2; exit 1; }
cd "$scratch"
printf '// SPDX-License-Identifier: Apache-2.0\nint ok;\n' >src/ok.cpp
printf '#!/bin/sh\n# SPDX-License-Identifier: Apache-2.0\necho ok\n' >src/ok_script
bash "$here/spdx_test.sh" . >/dev/null || fail "a tree with the line everywhere fails"

printf 'int a;\n' >src/a.cpp
printf '/* b.h */\nint b(void);\n' >src/b.h
printf 'int c;\n' >src/c.c
printf 'project(x)\n' >CMakeLists.txt
printf '#!/usr/bin/env bash\necho d\n' >src/d
printf 'not source\n' >src/notes.txt
printf 'platform: {}\n' >configs/x.yaml
printf 'int input;\n' >tests/reliability/inputs/in.c
printf 'int built;\n' >build/gen.cpp
out=$(bash "$here/spdx_test.sh" . 2>&1) && fail "planted sources without the line pass: $out"
for f in src/a.cpp src/b.h src/c.c CMakeLists.txt src/d; do
  grep -q -x -F "$f" <<<"$out" || fail "not named: $f in $out"
done
for f in notes.txt x.yaml in.c gen.cpp ok.cpp ok_script; do
  ! grep -q "$f" <<<"$out" || fail "named but not a source lacking it: $f in $out"
done

cp tests/reliability/inputs/in.c in.before
bash "$here/spdx_test.sh" . --add >/dev/null
bash "$here/spdx_test.sh" . >/dev/null || fail "--add left a source without the line"
[[ $(cat src/a.cpp) == $'// SPDX-License-Identifier: Apache-2.0\nint a;' ]] || fail "a.cpp: $(cat src/a.cpp)"
[[ $(cat src/b.h) == $'/* SPDX-License-Identifier: Apache-2.0 */\n/* b.h */\nint b(void);' ]] || fail "b.h: $(cat src/b.h)"
[[ $(cat src/d) == $'#!/usr/bin/env bash\n# SPDX-License-Identifier: Apache-2.0\necho d' ]] || fail "d: $(cat src/d)"
[[ $(cat CMakeLists.txt) == $'# SPDX-License-Identifier: Apache-2.0\nproject(x)' ]] || fail "CMakeLists.txt: $(cat CMakeLists.txt)"
cmp -s in.before tests/reliability/inputs/in.c || fail "a test input was changed"
[[ $(cat configs/x.yaml) == 'platform: {}' ]] || fail "a config was changed"
bash "$here/spdx_test.sh" . --add | grep -q . && fail "--add on a clean tree changed something"
echo "spdx_test.sh names each source planted without the line, leaves data alone, and --add fixes them"
