#!/usr/bin/env bash
# Formats the C++ sources of src/, tests/ and bench/ (or the files given) with clang-format and
# the top-level .clang-format, in place. With --check it changes nothing: it lists the files
# that would change, with their count of changed lines, and exits 1 if there is any.
#   bash tools/format.sh [--check] [FILE ...]
# The style was fitted to clang-format 14 (Debian 12's `clang-format`); other versions may
# format some lines differently. CLANG_FORMAT names another binary.
set -euo pipefail
cd "$(dirname "$0")/.."
check=0
files=()
for a in "$@"; do
  case "$a" in
    --check) check=1 ;;
    -*) echo "format.sh: unknown option $a (usage: bash tools/format.sh [--check] [FILE ...])" >&2; exit 2 ;;
    *) files+=("$a") ;;
  esac
done
clang_format=${CLANG_FORMAT:-clang-format}
if ! command -v "$clang_format" > /dev/null; then
  echo "format.sh: $clang_format not found; install Debian's clang-format (apt-get install clang-format)" >&2
  exit 2
fi
version=$("$clang_format" --version | sed -n 's/.*version \([0-9]*\).*/\1/p')
[ "$version" = 14 ] || echo "format.sh: $clang_format is version ${version:-unknown}, the style was fitted to 14" >&2
if [ ${#files[@]} -eq 0 ]; then
  mapfile -t files < <(find src tests bench -type f \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \) | sort)
fi
for f in "${files[@]}"; do
  [ -f "$f" ] || { echo "format.sh: no file $f" >&2; exit 2; }
done
if [ $check = 0 ]; then
  "$clang_format" -i --style=file "${files[@]}"
  exit 0
fi
formatted=$(mktemp)
trap 'rm -f "$formatted"' EXIT
changed_files=0 changed_lines=0
for f in "${files[@]}"; do
  "$clang_format" --style=file "$f" > "$formatted"
  if ! cmp -s "$formatted" "$f"; then
    n=$(diff "$f" "$formatted" | grep -c '^<' || true)
    echo "$f: $n lines"
    changed_files=$((changed_files + 1)) changed_lines=$((changed_lines + n))
  fi
done
if [ $changed_files -gt 0 ]; then
  echo "format.sh: $changed_files of ${#files[@]} files would change ($changed_lines lines); run bash tools/format.sh" >&2
  exit 1
fi
echo "format.sh: the ${#files[@]} files match .clang-format"
