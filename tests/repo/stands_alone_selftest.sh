#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# stands_alone_test.sh can fail: planted mentions are found in a git checkout
# (tracked and untracked files, not ignored ones) and in a plain directory
# (not in build trees), and a clean tree passes.
#   stands_alone_selftest.sh SCRATCH_DIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
scratch=${1:?usage: stands_alone_selftest.sh SCRATCH_DIR}
rm -rf "$scratch" && mkdir -p "$scratch"
fail() { echo "FAIL: $*" >&2; exit 1; }

plant() {  # DIR: one offending line per pattern, each in its own file
  mkdir -p "$1/src" "$1/build"
  printf '%s\n' '// see DESIGN''.md section 3' >"$1/src/a.h"
  printf '%s\n' 'the goals of issue'' 4' >"$1/b.md"
  printf '%s\n' '# from ../sha''red/seed' >"$1/src/c.yaml"
  printf '%s\n' 'Convention (foundation'' issue): y down' >"$1/src/d.cpp"
  printf '%s\n' 'issue'' 9' >"$1/build/ignored.txt"
}

# A git checkout: tracked and untracked files are read, ignored ones are not.
git_dir="$scratch/git"
mkdir -p "$git_dir" && git -C "$git_dir" init -q
printf 'build/\n' >"$git_dir/.gitignore"
printf 'clean\n' >"$git_dir/ok.txt"
bash "$here/stands_alone_test.sh" "$git_dir" >/dev/null || fail "a clean checkout fails"
plant "$git_dir"
git -C "$git_dir" add src/a.h
out=$(bash "$here/stands_alone_test.sh" "$git_dir" 2>&1) && fail "planted mentions not found: $out"
for f in src/a.h:1 b.md:1 src/c.yaml:1 src/d.cpp:1; do
  grep -q "^$f:" <<<"$out" || fail "not reported: $f in $out"
done
! grep -q ignored.txt <<<"$out" || fail "an ignored file was read: $out"

# A plain directory (a release tarball): every file but build trees.
plain="$scratch/plain"
mkdir -p "$plain" && printf 'clean\n' >"$plain/ok.txt"
bash "$here/stands_alone_test.sh" "$plain" >/dev/null || fail "a clean directory fails"
plant "$plain"
out=$(bash "$here/stands_alone_test.sh" "$plain" 2>&1) && fail "planted mentions not found: $out"
[[ $(grep -c '^\./' <<<"$out") == 4 ]] || fail "want the four planted files: $out"
echo "stands_alone_test.sh finds each planted mention and passes clean trees"
