#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Every source file of the project (C, C++, assembly, linker scripts, CMake,
# shell, Python) names its licence in its first line (its second after a
# #! line): "SPDX-License-Identifier: Apache-2.0" (LICENSE). Data is not
# source and keeps its bytes: configs/, test inputs, fuzz corpora, OBJ
# models and other data files are not read. Checks the files of a git
# checkout (tracked, and untracked but not ignored), or every file under ROOT
# but build trees when ROOT is not the top of one.
#   spdx_test.sh ROOT          exit 0 when every source has it; 1 naming each that does not
#   spdx_test.sh ROOT --add    adds the line where it is missing (and says which files)
set -euo pipefail
root=${1:?usage: spdx_test.sh ROOT [--add]}
mode=${2:-check}
cd "$root"
tag='SPDX-License-Identifier: Apache-2.0'

if [[ $(git rev-parse --show-toplevel 2>/dev/null) == "$(pwd -P)" ]]; then
  list() { git ls-files -z --cached --others --exclude-standard; }
else
  list() { find . \( -name '.git' -o -name 'build*' \) -prune -o -type f -print0 | sed -z 's|^\./||'; }
fi

# The first two lines of file $f, read with the shell's own read (no process
# a file: the check stays quick on a tree of a thousand files).
read_head() {
  first='' second=''
  { IFS= read -r first || true; IFS= read -r second || true; } <"$f"
}

# The comment a source's line takes: "//", "/*", "#", or nothing (not a
# source), into s; needs read_head for headers and files without a suffix.
shebang='^#!.*\b(ba|z|da)?sh\b|^#!.*python'
style() {
  s=''
  case $f in
    *.c | *.S | *.ld | *.map) s='/*' ;;
    *.h) if [[ ${first:0:2} == '/*' ]]; then s='/*'; else s='//'; fi ;;
    *.cpp | *.cc | *.hpp) s='//' ;;
    CMakeLists.txt | */CMakeLists.txt | *.cmake | *.sh | *.py | scripts/*) s='#' ;;
    *) if [[ $first =~ $shebang ]]; then s='#'; fi ;;
  esac
}

has_tag() {  # line 1, or line 2 after #!
  if [[ $first == '#!'* ]]; then [[ $second == *"$tag"* ]]; else [[ $first == *"$tag"* ]]; fi
}

add_tag() {
  local f=$1 s=$2 line
  case $s in
    '/*') line="/* $tag */" ;;
    *) line="$s $tag" ;;
  esac
  if [[ $(head -n 1 -- "$f") == '#!'* ]]; then
    sed -i "1a\\$line" -- "$f"
  else
    sed -i "1i\\$line" -- "$f"
  fi
}

missing=()
while IFS= read -r -d '' f; do
  [[ -f $f && ! -L $f ]] || continue
  case $f in
    configs/* | */inputs/* | tests/fuzz/corpus/* | */tests/data/*) continue ;;  # data, not read
  esac
  read_head
  style
  [[ -n $s ]] || continue
  has_tag && continue
  if [[ $mode == --add ]]; then
    add_tag "$f" "$s"
    echo "added: $f"
  else
    missing+=("$f")
  fi
done < <(list)

if ((${#missing[@]})); then
  echo "source files without '$tag' in their first line (second after #!); tests/repo/spdx_test.sh ROOT --add adds it:" >&2
  printf '%s\n' "${missing[@]}" >&2
  exit 1
fi
[[ $mode == --add ]] || echo "every source file names its licence ($tag)"
