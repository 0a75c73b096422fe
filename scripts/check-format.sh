#!/usr/bin/env bash
# Fails when a C++ file of the repository differs from what clang-format (Debian's, with the
# committed .clang-format) makes of it; lists the files. Fix with: scripts/check-format.sh --fix
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.cc' '*.h')
if [ "${1:-}" = "--fix" ]; then
  clang-format -i "${files[@]}"
  exit 0
fi
# One clang-format per batch of files, two at a time; each unformatted file is named in its
# warnings.
mapfile -t bad < <(printf '%s\0' "${files[@]}" |
  xargs -0 -n 50 -P 2 clang-format --dry-run -Werror 2>&1 |
  sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/\1/p' | sort -u)
if [ ${#bad[@]} -gt 0 ]; then
  echo "check-format: ${#bad[@]} of ${#files[@]} files are not clang-formatted:" >&2
  printf '  %s\n' "${bad[@]}" >&2
  echo "run scripts/check-format.sh --fix" >&2
  exit 1
fi
echo "check-format: all ${#files[@]} C++ files clang-formatted ($(clang-format --version))"
