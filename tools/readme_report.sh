#!/usr/bin/env bash
# Refreshes the report pasted into README.md: the text between the lines
#   <!-- BEGIN abq-bench report ARGS -->  and  <!-- END abq-bench report -->
# becomes the output of `abq-bench report ARGS` (ARGS as the BEGIN line gives them; the
# same for `plan`: <!-- BEGIN abq-bench plan ARGS --> ... <!-- END abq-bench plan -->), so
# that the README's tables are the report's, number for number, after every landed job.
#
# The blocks of "The paper's claims, one by one" (`report --claims`) are the readings:
# their verdict words and numbers come from the report too.
#
#   tools/readme_report.sh [--check] [BIN]      (BIN default: target/release/abq-bench)
#
# --check changes nothing and fails (exit 1) when a block differs from what the report
# prints now: scripts/test.sh runs it, so a reading in the README cannot go stale.
set -euo pipefail
cd "$(dirname "$0")/.."
check=0
if [ "${1:-}" = "--check" ]; then
  check=1
  shift
fi
BIN=${1:-target/release/abq-bench}
[ -x "$BIN" ] || { echo "no binary at $BIN (cargo build --release, or pass one)" >&2; exit 2; }
tmp=$(mktemp)
trap 'rm -f "$tmp" "$tmp".*' EXIT
found=0
while IFS= read -r line; do
  if [[ $line =~ ^'<!-- BEGIN abq-bench '(report|plan)' '(.*)' -->'$ ]]; then
    found=$((found + 1))
    printf '%s\n' "$line" >>"$tmp"
    # shellcheck disable=SC2086 # the arguments are words on purpose
    "$BIN" "${BASH_REMATCH[1]}" ${BASH_REMATCH[2]} >"$tmp.out"
    cat "$tmp.out" >>"$tmp"
    skipping=1
    continue
  fi
  if [[ $line == '<!-- END abq-bench report -->' || $line == '<!-- END abq-bench plan -->' ]]; then
    skipping=0
  fi
  [ "${skipping:-0}" = 1 ] || printf '%s\n' "$line" >>"$tmp"
done <README.md
[ "$found" -gt 0 ] || { echo "README.md has no '<!-- BEGIN abq-bench report ... -->' line" >&2; exit 2; }
[ "${skipping:-0}" = 0 ] || { echo "README.md: a BEGIN line has no END line after it" >&2; exit 2; }
if [ "$check" = 1 ]; then
  if ! diff -u README.md "$tmp" >&2; then
    echo "README.md: a report block differs from what \`abq-bench report\` prints now (tools/readme_report.sh refreshes them)" >&2
    exit 1
  fi
  echo "README.md: $found report block(s) are current"
  exit 0
fi
cp "$tmp" README.md
echo "README.md: $found report block(s) refreshed"
