#!/usr/bin/env bash
# Checks that the tracked C and C++ sources are formatted as .clang-format says (Debian 12's
# clang-format 14, installed by ./setup.sh); prints the files that are not and exits 1.
#   scripts/check_format.sh          check (clang-format --dry-run --Werror); changes nothing
#   scripts/check_format.sh --fix    format those files in place (clang-format -i)
#   CLANG_FORMAT=clang-format-14 scripts/check_format.sh   another clang-format binary
# The files: git ls-files *.cpp *.hpp *.hxx *.c *.h and the C++ templates *.hpp.in, *.h.in;
# not fuzz/corpus/ (libFuzzer's inputs), third_party/ (upstream sources, unmodified) nor
# generated code (generated/, out/, build*/, which are not tracked anyway). Exit status: 0 formatted, 1 files differ, 2 no usable clang-format.
set -euo pipefail
cd "$(dirname "$0")/.."

mode=check
case "${1:-}" in
  "") ;;
  --fix) mode=fix ;;
  *) echo "usage: scripts/check_format.sh [--fix]" >&2; exit 2 ;;
esac

clang_format=${CLANG_FORMAT:-clang-format}
if ! command -v "$clang_format" >/dev/null 2>&1; then
  echo "check_format: $clang_format not found (./setup.sh installs Debian's clang-format)" >&2
  exit 2
fi
# Other major versions break some lines differently: say so, but go on.
major=$("$clang_format" --version | sed -n 's/.*version \([0-9][0-9]*\).*/\1/p' | head -n 1)
if [ "$major" != 14 ]; then
  echo "check_format: note: $clang_format is version ${major:-?}; .clang-format is checked with 14" >&2
fi

files=()
while IFS= read -r -d '' f; do [ -f "$f" ] && files+=("$f"); done < <(
  git ls-files -z -- '*.cpp' '*.hpp' '*.hxx' '*.c' '*.h' '*.hpp.in' '*.h.in' \
    ':(exclude)fuzz/corpus/**' ':(exclude)third_party/**' ':(exclude)generated/**' ':(exclude)out/**' ':(exclude)build*/**')
[ ${#files[@]} -gt 0 ] || exit 0

# A .clang-format that this clang-format cannot read fails every file: say so once.
if ! err=$("$clang_format" --dump-config "${files[0]}" 2>&1 >/dev/null); then
  printf '%s\n' "$err" >&2
  exit 2
fi

jobs=$(nproc 2>/dev/null || echo 2)
if [ "$mode" = fix ]; then
  printf '%s\0' "${files[@]}" | xargs -0 -n 8 -P "$jobs" "$clang_format" -i
  exit 0
fi

# One clang-format per file, in parallel; each prints its file's name if it is not formatted
# (one short write: the names from parallel jobs do not mix). --ferror-limit=1: the first
# difference is enough.
# shellcheck disable=SC2016  # $0 and $1 are the inner sh's
bad=$(printf '%s\0' "${files[@]}" | xargs -0 -n 1 -P "$jobs" sh -c \
  '"$0" --dry-run --Werror --ferror-limit=1 "$1" >/dev/null 2>&1 || printf "%s\n" "$1"' \
  "$clang_format" | LC_ALL=C sort)
if [ -n "$bad" ]; then
  echo "check_format: $(printf '%s\n' "$bad" | wc -l) of ${#files[@]} files differ from" \
    ".clang-format (scripts/check_format.sh --fix formats them):" >&2
  printf '%s\n' "$bad"
  exit 1
fi
echo "check_format: ${#files[@]} files formatted" >&2
