#!/usr/bin/env bash
# Refreshes the report pasted into README.md and the pages of docs/: in each of those files,
# the text between the lines
#   <!-- BEGIN abq-bench report ARGS -->  and  <!-- END abq-bench report -->
# becomes the output of `abq-bench report ARGS` (ARGS as the BEGIN line gives them; the
# same for `plan`: <!-- BEGIN abq-bench plan ARGS --> ... <!-- END abq-bench plan -->), so
# that the tables are the report's, number for number, after every landed job.
# A BEGIN line that ends its ARGS with `| paragraphs N` keeps only the output's first N
# paragraphs (runs of non-blank lines): README.md shows Table 2 and its footnote that way.
# One that ends them with `| from PREFIX` keeps only the lines from the first one that
# starts with PREFIX to the end of its paragraph (README.md shows the intervals' measured
# coverage that way).
#
# Where the blocks live: README.md (Table 2, the count of the claims' verdicts),
# docs/reproduction.md (the whole report, "The paper's claims, one by one": `report
# --claims`, the readings whose verdict words and numbers come from the report too) and
# docs/statistics.md (`plan`). The script finds them by their markers in README.md and in
# every docs/**/*.md, so a block can move between those files without a change here.
#
#   tools/readme_report.sh [--check] [BIN]      (BIN default: target/release/abq-bench)
#
# A block <!-- BEGIN include PATH --> ... <!-- END include --> becomes the committed file PATH
# as it is (a measured table, e.g. results/gate-power/summary.md, that no binary prints).
#
# --check changes nothing and fails (exit 1) when a block differs from what the report
# prints now: scripts/test.sh runs it, so a reading in the README or docs/ cannot go stale.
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

# The first $1 paragraphs of stdin; fails when it has fewer.
first_paragraphs() {
  awk -v n="$1" '
    /^[[:space:]]*$/ { if (inpara) { done++; inpara = 0; if (done == n) exit } ; if (done > 0) blanks++; next }
    { while (blanks > 0) { print ""; blanks-- } ; inpara = 1; print }
    END { if (inpara) done++; if (done < n) exit 3 }'
}

# The lines of stdin from the first that starts with $1 to the end of its paragraph; fails
# when no line starts so.
from_line() {
  awk -v p="$1" '
    !keep && index($0, p) == 1 { keep = 1 }
    keep && /^[[:space:]]*$/ { exit }
    keep { print; found = 1 }
    END { if (!found) exit 3 }'
}

# Rewrites the blocks of file $1 into $tmp; prints the number of blocks it found.
refresh() {
  local file=$1 line kind args n prefix skipping=0 found=0
  : >"$tmp"
  while IFS= read -r line; do
    if [[ $line =~ ^'<!-- BEGIN include '([^ ]+)' -->'$ ]]; then
      [ "$skipping" = 0 ] || { echo "$file: a BEGIN line inside the $kind block before it: $line" >&2; exit 2; }
      found=$((found + 1))
      kind=include
      [ -f "${BASH_REMATCH[1]}" ] || { echo "$file: include ${BASH_REMATCH[1]}: no such file" >&2; exit 2; }
      printf '%s\n' "$line" >>"$tmp"
      cat "${BASH_REMATCH[1]}" >>"$tmp"
      skipping=1
      continue
    fi
    if [[ $line =~ ^'<!-- END include -->'$ ]]; then
      [ "$skipping" = 1 ] && [ "$kind" = include ] \
        || { echo "$file: '$line' closes no include block" >&2; exit 2; }
      skipping=0
    fi
    if [[ $line =~ ^'<!-- BEGIN abq-bench '(report|plan)' '(.*)' -->'$ ]]; then
      [ "$skipping" = 0 ] || { echo "$file: a BEGIN line inside the $kind block before it: $line" >&2; exit 2; }
      found=$((found + 1))
      kind=${BASH_REMATCH[1]}
      args=${BASH_REMATCH[2]}
      n= prefix=
      if [[ $args =~ ^(.*[^ ])' | paragraphs '([1-9][0-9]*)$ ]]; then
        args=${BASH_REMATCH[1]}
        n=${BASH_REMATCH[2]}
      elif [[ $args =~ ^(.*[^ ])' | from '(.+)$ ]]; then
        args=${BASH_REMATCH[1]}
        prefix=${BASH_REMATCH[2]}
      fi
      printf '%s\n' "$line" >>"$tmp"
      # shellcheck disable=SC2086 # the arguments are words on purpose
      "$BIN" "$kind" $args >"$tmp.out"
      if [ -n "$n" ]; then
        first_paragraphs "$n" <"$tmp.out" >>"$tmp" \
          || { echo "$file: \`abq-bench $kind $args\` printed fewer than $n paragraphs" >&2; exit 2; }
      elif [ -n "$prefix" ]; then
        from_line "$prefix" <"$tmp.out" >>"$tmp" \
          || { echo "$file: \`abq-bench $kind $args\` printed no line starting '$prefix'" >&2; exit 2; }
      else
        cat "$tmp.out" >>"$tmp"
      fi
      skipping=1
      continue
    fi
    if [[ $line =~ ^'<!-- END abq-bench '(report|plan)' -->'$ ]]; then
      [ "$skipping" = 1 ] && [ "${BASH_REMATCH[1]}" = "$kind" ] \
        || { echo "$file: '$line' closes no $kind block" >&2; exit 2; }
      skipping=0
    fi
    [ "$skipping" = 1 ] || printf '%s\n' "$line" >>"$tmp"
  done <"$file"
  [ "$skipping" = 0 ] || { echo "$file: a BEGIN line has no END line after it" >&2; exit 2; }
  echo "$found"
}

total=0
stale=0
mapfile -t files < <(printf '%s\n' README.md; find docs -name '*.md' | sort)
for file in "${files[@]}"; do
  found=$(refresh "$file")
  [ "$found" -gt 0 ] || continue
  total=$((total + found))
  if [ "$check" = 1 ]; then
    if ! diff -u "$file" "$tmp" >&2; then
      echo "$file: a report block differs from what \`abq-bench report\` prints now (tools/readme_report.sh refreshes them)" >&2
      stale=1
    else
      echo "$file: $found report block(s) are current"
    fi
  else
    cp "$tmp" "$file"
    echo "$file: $found report block(s) refreshed"
  fi
done
[ "$total" -gt 0 ] || { echo "no '<!-- BEGIN abq-bench report ... -->' line in README.md or docs/" >&2; exit 2; }
exit "$stale"
