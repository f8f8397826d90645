#!/usr/bin/env bash
# ctest's check that scripts/demo's jobs run (the README's first command): every part of
# scripts/demo.d, sourced as scripts/demo sources it, with the built binary, in a private folder
# (removed after). Fails when a part fails or leaves no report section or no output files.
# Usage: demo_parts_test.sh SSLTOOL SOURCE_DIR
set -euo pipefail
tool=$(realpath "$1")
root=$(realpath "$2")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/out"
ln -s "$root/data" "$work/data"
cd "$work"
for part in "$root"/scripts/demo.d/*.sh; do
  name=$(basename "$part")
  # Its own shell, with scripts/demo's -euo pipefail: a failing command fails the part.
  if ! bash -euo pipefail -c 'tool=$0; source "$1"' "$tool" "$part" >"out/$name.md" 2>"out/$name.err"; then
    echo "demo part $name failed:" >&2
    tail -5 "out/$name.err" >&2
    exit 1
  fi
  [ -s "out/$name.md" ] || { echo "demo part $name wrote no report section" >&2; exit 1; }
done
files=$(find out -type f ! -name '*.md' ! -name '*.err' | wc -l)
[ "$files" -ge 20 ] || { echo "the demo parts wrote $files files, expected at least 20" >&2; exit 1; }
echo "demo parts: $(ls "$root"/scripts/demo.d/*.sh | wc -l) ran, $files files"
