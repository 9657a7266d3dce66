#!/usr/bin/env bash
# Formats every tracked C++ file with clang-format (the style is .clang-format at the
# repository root), or with --check only reports the files that are not formatted and
# exits 1 (scripts/test.sh, hence CI, runs the check). Uses Debian 12's clang-format 14:
# other versions format some constructs differently, so the check wants that one.
#
# usage: scripts/format.sh [--check]        env: CLANG_FORMAT (clang-format)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
clang_format=${CLANG_FORMAT:-clang-format}
command -v "$clang_format" >/dev/null || { echo "format: $clang_format not found (apt-get install clang-format)" >&2; exit 2; }
mapfile -t files < <(git ls-files -- '*.cpp' '*.hpp' '*.h' '*.cu' '*.inl')
if [[ ${1:-} == --check ]]; then
    # One clang-format for all files; its warnings start with "path:line:column: error".
    mapfile -t bad < <("$clang_format" --dry-run -Werror "${files[@]}" 2>&1 | grep -oE '^[^:]+:[0-9]+:[0-9]+: error' |
        cut -d: -f1 | sort -u || true)
    if ((${#bad[@]})); then
        echo "format: ${#bad[@]} of ${#files[@]} C++ files are not formatted (scripts/format.sh fixes them):" >&2
        printf '  %s\n' "${bad[@]}" >&2
        exit 1
    fi
    echo "format: ${#files[@]} C++ files checked, all formatted ($("$clang_format" --version | grep -o 'version [0-9.]*'))"
else
    "$clang_format" -i "${files[@]}"
    echo "format: ${#files[@]} C++ files formatted"
fi
