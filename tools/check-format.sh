#!/usr/bin/env bash
# Checks that every C++ source is formatted as .clang-format says, with the
# clang-format that tools/install-deps.sh installs (Debian 12's clang-format-14:
# another version formats some constructs differently). Lists the files that
# differ and exits 1; `clang-format-14 -i FILE` fixes one.
#   tools/check-format.sh [SOURCE_ROOT]
set -euo pipefail
cd "${1:-$(dirname "$0")/..}"

formatter=clang-format-14
if ! command -v "$formatter" >/dev/null 2>&1; then
  echo "check-format: $formatter not found; tools/install-deps.sh installs it" >&2
  exit 1
fi

mapfile -d '' sources < <(find framework components tools tests plugins -type f \( -name '*.cpp' -o -name '*.h' \) -print0 | sort -z)
if [ ${#sources[@]} -eq 0 ]; then
  echo "check-format: no C++ sources found under $(pwd)" >&2
  exit 1
fi
# One run over all files (one process each would take a minute on a loaded machine).
if report=$("$formatter" --dry-run -Werror "${sources[@]}" 2>&1); then
  echo "check-format: ${#sources[@]} files formatted"
  exit 0
fi
# Each difference is reported as "FILE:LINE:COLUMN: error: code should be clang-formatted".
mapfile -t unformatted < <(grep -oE '^[^:]+:[0-9]+:[0-9]+: error' <<<"$report" | cut -d: -f1 | sort -u)
if [ ${#unformatted[@]} -eq 0 ]; then
  echo "check-format: $formatter failed:" >&2
  echo "$report" >&2
  exit 1
fi
echo "check-format: ${#unformatted[@]} of ${#sources[@]} files differ from .clang-format ($formatter -i FILE fixes one):" >&2
printf '  %s\n' "${unformatted[@]}" >&2
exit 1
