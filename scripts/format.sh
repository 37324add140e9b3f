#!/usr/bin/env bash
# Formats the project's C++ sources with clang-format and the repository's .clang-format.
#   scripts/format.sh          rewrite every source file in place
#   scripts/format.sh --check  change nothing; list the files that differ and exit 1 if any do
# The build's checks run the second form (CTest's `format` test, so CI refuses unformatted code).
set -euo pipefail
cd "$(dirname "$0")/.."

# Git's list when this is a clone, so build trees and untracked files are skipped; otherwise every
# source under the project's own folders.
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files --cached --others --exclude-standard -- '*.cpp' '*.hpp')
else
  mapfile -t files < <(find sdk framework plugins tests examples cmake -name '*.cpp' -o -name '*.hpp')
fi

if [ "${1:-}" = "--check" ]; then
  clang-format --dry-run --Werror "${files[@]}" 2>&1 | grep -o '^[^:]*\.[ch]pp' | sort -u |
    sed 's/^/needs formatting (scripts\/format.sh): /' || true
  clang-format --dry-run --Werror "${files[@]}" >/dev/null 2>&1
else
  clang-format -i "${files[@]}"
fi
