#!/usr/bin/env bash
# Fails when any C++ source differs from .clang-format's layout. Usage: check-format.sh [CLANG_FORMAT]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
clang_format=${1:-clang-format}
cd "$root"
mapfile -t files < <(find src sim deme migration tests bench -type f \( -name '*.cpp' -o -name '*.hpp' \) 2>/dev/null | sort)
"$clang_format" --dry-run --Werror "${files[@]}"
echo "format: ${#files[@]} files match .clang-format"
