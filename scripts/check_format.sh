#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Checks, without changing any file, that every C++ file tracked by git
# (*.h, *.cpp) is laid out as .clang-format says: prints each file that
# differs with the number of places, and exits with status 1 if any does
# (2 if clang-format itself fails). `clang-format -i FILE` reformats one.
# Usage: scripts/check_format.sh; CLANG_FORMAT=<binary> picks clang-format
# (.clang-format is written for clang-format 14).
set -euo pipefail
cd "$(dirname "$0")/.."
clang_format=${CLANG_FORMAT:-clang-format}
if ! command -v "$clang_format" >/dev/null; then
  echo "check_format.sh: $clang_format not found (Debian: apt-get install clang-format)" >&2
  exit 2
fi
version=$("$clang_format" --version)
case $version in
  *" 14."*) ;;
  *) echo "check_format.sh: warning: .clang-format is written for clang-format 14, not: $version" >&2 ;;
esac

checked=0
differing=0
while IFS= read -r -d '' file; do
  [ -f "$file" ] || continue # deleted in the working tree, not yet in the index
  checked=$((checked + 1))
  if report=$("$clang_format" --dry-run --Werror --style=file "$file" 2>&1); then
    continue
  fi
  places=$(grep -c -- '-Wclang-format-violations' <<<"$report" || true)
  if [ "$places" -eq 0 ]; then
    echo "check_format.sh: clang-format failed on $file:" >&2
    echo "$report" >&2
    exit 2
  fi
  echo "$file: $places differing places"
  differing=$((differing + 1))
done < <(git ls-files -z -- '*.h' '*.cpp')

if [ "$differing" -gt 0 ]; then
  echo "check_format.sh: $differing of $checked files differ from .clang-format (clang-format -i FILE...)" >&2
  exit 1
fi
echo "check_format.sh: the $checked files follow .clang-format"
