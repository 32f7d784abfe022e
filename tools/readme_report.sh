#!/usr/bin/env bash
# Refreshes the report pasted into README.md: the text between the lines
#   <!-- BEGIN abq-bench report ARGS -->  and  <!-- END abq-bench report -->
# becomes the output of `abq-bench report ARGS` (ARGS as the BEGIN line gives them), so
# that the README's tables are the report's, number for number, after every landed job.
#
#   tools/readme_report.sh [BIN]      (BIN default: target/release/abq-bench)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${1:-target/release/abq-bench}
[ -x "$BIN" ] || { echo "no binary at $BIN (cargo build --release, or pass one)" >&2; exit 2; }
tmp=$(mktemp)
trap 'rm -f "$tmp" "$tmp".*' EXIT
found=0
while IFS= read -r line; do
  if [[ $line =~ ^'<!-- BEGIN abq-bench report '(.*)' -->'$ ]]; then
    found=$((found + 1))
    printf '%s\n' "$line" >>"$tmp"
    # shellcheck disable=SC2086 # the arguments are words on purpose
    "$BIN" report ${BASH_REMATCH[1]} >"$tmp.out"
    cat "$tmp.out" >>"$tmp"
    skipping=1
    continue
  fi
  if [[ $line == '<!-- END abq-bench report -->' ]]; then
    skipping=0
  fi
  [ "${skipping:-0}" = 1 ] || printf '%s\n' "$line" >>"$tmp"
done <README.md
[ "$found" -gt 0 ] || { echo "README.md has no '<!-- BEGIN abq-bench report ... -->' line" >&2; exit 2; }
[ "${skipping:-0}" = 0 ] || { echo "README.md: a BEGIN line has no END line after it" >&2; exit 2; }
cp "$tmp" README.md
echo "README.md: $found report block(s) refreshed"
