#!/usr/bin/env bash
# Formats every C++ source of the tree with clang-format-14 and the root .clang-format.
#   scripts/format.sh          rewrite the files in place
#   scripts/format.sh --check  change nothing; list the files that are not formatted and fail
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
format=$(command -v clang-format-14 || true)
[ -n "$format" ] || { echo "error: clang-format-14 is not installed (scripts/install-deps.sh)" >&2; exit 2; }

# the sources: what git tracks or would track (new files too), or every source below the root
# outside a checkout
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files --cached --others --exclude-standard -- '*.cpp' '*.hpp' '*.h' '*.cc')
else
  mapfile -t files < <(find . -path ./build -prune -o -path './build-*' -prune -o -path ./out -prune -o \
    \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' -o -name '*.cc' \) -print | sed 's|^\./||' | sort)
fi

if [ "${1:-}" = "--check" ]; then
  bad=()
  for f in "${files[@]}"; do
    [ -f "$f" ] || continue
    "$format" --dry-run --Werror "$f" >/dev/null 2>&1 || bad+=("$f")
  done
  if [ ${#bad[@]} -gt 0 ]; then
    echo "error: ${#bad[@]} file(s) not formatted (run scripts/format.sh): ${bad[*]}" >&2
    exit 1
  fi
  echo "format: all ${#files[@]} sources formatted"
else
  "$format" -i "${files[@]}"
fi
