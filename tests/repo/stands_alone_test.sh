#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The repository stands alone: no file refers to design notes that are not in
# it, to a directory outside it, or to a tracker's issue numbers (users have
# no tracker). Checks the files of a git checkout (tracked, and untracked
# but not ignored), or every file under ROOT but build trees when ROOT is
# not the top of one.
#   stands_alone_test.sh ROOT
# Exit 0 when clean; 1 with each offending line (file:line: text) on stderr.
set -euo pipefail
root=${1:?usage: stands_alone_test.sh ROOT}
cd "$root"

# The patterns are written so that this file does not match them.
patterns=(
  -e 'DESIGN[.]md'
  -e '[.][.]/shared\b'
  -e '/work[/]shared'
  -e '\b[Ii]ssues?[ -]#?[0-9]'
  -e '\bfoundation issue'
)

# ROOT is a checkout when it is the top of a git work tree (a folder inside
# another checkout's ignored build tree is not).
if [[ $(git rev-parse --show-toplevel 2>/dev/null) == "$(pwd -P)" ]]; then
  list() { git ls-files -z --cached --others --exclude-standard; }
else
  list() { find . \( -name '.git' -o -name 'build*' \) -prune -o -type f -print0; }
fi

hits=$(list | xargs -0 -r grep -n -I -E "${patterns[@]}" -- 2>/dev/null || true)
if [[ -n $hits ]]; then
  echo "files refer to what is not in the repository (design notes outside it, issue numbers):" >&2
  echo "$hits" >&2
  exit 1
fi
echo "no file refers to outside design notes or issue numbers"
