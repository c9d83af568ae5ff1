#!/usr/bin/env bash
# Checks that the C++ sources are formatted as .clang-format says (clang-format 14, the
# version of Debian 12: another version may format differently). Lists the files that
# are not and fails; `clang-format-14 -i FILE` formats one.
#   bash scripts/check-format.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh --format
mapfile -t files < <(find src apps tests bench examples python/src -type f \
  \( -name '*.h' -o -name '*.cc' \) | sort)
bad=()
for f in "${files[@]}"; do
  clang-format-14 --dry-run -Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done
if [ ${#bad[@]} -gt 0 ]; then
  echo "check-format: ${#bad[@]} of ${#files[@]} files not formatted (clang-format-14 -i FILE):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "check-format: ${#files[@]} files formatted"
