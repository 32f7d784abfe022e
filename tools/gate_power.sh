#!/usr/bin/env bash
# The regression gate's power (docs/statistics.md, "Regression check"): how often `abq-bench check`
# fails the CI sweep (experiments/ci.yaml) when nothing changed, and how often it catches
# each planted regression (src/planted.rs).
#
#   tools/gate_power.sh [OUT]        (default OUT: target/gate-power)
#
# - False alarms: seed sets 5-9, 10-14, ... (FALSE_ALARM_SETS of them, disjoint from the
#   baseline's seeds 0-4) run by the normal build and checked against
#   results/baseline-ci.yaml. Each set is one whole CI gate: it fails if any of its eight
#   (env, algo) cells does.
# - Planted changes: the `planted-bugs` build (target-planted/) with ABQ_PLANTED_BUG set,
#   on the first BUG_SETS of those seed sets, running and checking only the agents the
#   change touches (`--only`). `reordered-sum` is rounding only and must pass.
#
# - Unit level: the two ABQ-only changes, which no return shows at this budget, against
#   the unit tests that see them.
#
# Every run and check is kept under OUT (OUT/<name>/seeds-<a>-<b>/ and its check.txt);
# OUT/summary.md gets the counts, OUT/widths.md each cell's interval width, OUT/about.md the
# machine and binaries. A finished run is not run again (delete OUT to redo). The committed
# copies are in results/gate-power/ (copy summary.md, verdicts.txt, unit.txt, widths.md and
# about.md there; tools/readme_report.sh pastes them into README.md and docs/statistics.md).
# About 140 core-minutes with the defaults (2 cores: 70 min). Not part of scripts/test.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-target/gate-power}
false_alarm_sets=${FALSE_ALARM_SETS:-10}
bug_sets=${BUG_SETS:-3}
jobs=${JOBS:-$(nproc)}
normal=${NORMAL_BIN:-target/release/abq-bench}
# The planted build's own target folder (its tests are built there too).
planted_target=${PLANTED_TARGET:-target-planted}
planted=${PLANTED_BIN:-$planted_target/release/abq-bench}
if [ -z "${NORMAL_BIN:-}" ]; then cargo build --release --locked; fi
if [ -z "${PLANTED_BIN:-}" ]; then
  CARGO_TARGET_DIR=$planted_target cargo build --release --locked --features planted-bugs
fi
mkdir -p "$out"

# The changes, each with the jobs it touches.
bugs=(
  "abq-baseline-zero:*/abq/*"
  "wrong-branch-target:*/abq/*"
  "lr-tenth:*"
  "td3-no-target-update:*/td3/*"
  "ddpg-actor-sign-flipped:*/ddpg/*"
  "weaker-30:*"
  "reordered-sum:*"
)

# ci.yaml with seeds a..a+4.
sweep_file() {
  local a=$1 f="$out/ci-seeds-$1.yaml"
  sed "s/^seeds: .*/seeds: [$a, $((a + 1)), $((a + 2)), $((a + 3)), $((a + 4))]/" \
    experiments/ci.yaml >"$f"
  grep -q "^seeds: \[$a," "$f" || { echo "gate_power.sh: could not set the seeds of $f" >&2; exit 2; }
  echo "$f"
}

# run_and_check NAME BIN PATTERN SEED0 [BUG]: runs the set, checks it, records pass/FAIL.
run_and_check() {
  local name=$1 bin=$2 pattern=$3 a=$4 bug=${5:-}
  local dir="$out/$name/seeds-$a-$((a + 4))" file
  file=$(sweep_file "$a")
  mkdir -p "$dir"
  ABQ_PLANTED_BUG=$bug "$bin" run "$file" --out "$dir" --only "$pattern" --jobs "$jobs" --quiet
  local verdict=pass
  "$bin" check "$dir" --baseline results/baseline-ci.yaml --only "$pattern" >"$dir/check.txt" \
    || verdict=FAIL
  echo "$name seeds $a-$((a + 4)): $verdict" | tee -a "$out/verdicts.txt"
}

: >"$out/verdicts.txt"
for ((k = 0; k < false_alarm_sets; k++)); do
  a=$((5 + 5 * k))
  run_and_check unchanged "$normal" "*" "$a"
  if ((k < bug_sets)); then
    for entry in "${bugs[@]}"; do
      run_and_check "${entry%%:*}" "$planted" "${entry#*:}" "$a" "${entry%%:*}"
    done
  fi
done

# The two ABQ-only changes move no return measurably at the CI sweep's budget, and
# ignore-terminated none on its envs, which only truncate (docs/statistics.md, "Regression
# check"); the unit tests see them: each must fail its test, which passes without it.
unit_checks=(
  "abq-baseline-zero|--lib|abq_subtracts_the_largest_branch_mean"
  "wrong-branch-target|--test gradients|per_branch_targets_are_each_branchs_own"
  "ignore-terminated|--lib|terminated_steps_reach_the_agent_as_terminal"
)
: >"$out/unit.txt"
for entry in "${unit_checks[@]}"; do
  IFS='|' read -r bug target filter <<<"$entry"
  # shellcheck disable=SC2086 # $target is two words on purpose
  if ABQ_PLANTED_BUG= CARGO_TARGET_DIR=$planted_target cargo test --release --locked \
    --features planted-bugs $target -- "$filter" >"$out/unit-$bug-unplanted.txt" 2>&1; then
    clean=pass
  else
    clean=FAIL
  fi
  # shellcheck disable=SC2086
  if ABQ_PLANTED_BUG=$bug CARGO_TARGET_DIR=$planted_target cargo test --release --locked \
    --features planted-bugs $target -- "$filter" >"$out/unit-$bug.txt" 2>&1; then
    planted_verdict=pass
  else
    planted_verdict=FAIL
  fi
  echo "unit test $filter: $clean without $bug, $planted_verdict with it" | tee -a "$out/unit.txt"
done

# How often the gate fails each change, at the baseline's minimum effect and at others
# (the stored runs checked again; checking takes a moment).
deltas=${DELTAS:-0 0.05 0.1 0.25}
pattern_of() {
  local entry
  for entry in "${bugs[@]}"; do
    if [ "${entry%%:*}" = "$1" ]; then echo "${entry#*:}"; return; fi
  done
  echo "*"
}
{
  header="| change | seed sets |"
  rule="|---|---:|"
  for d in $deltas; do header+=" fails at δ = $d |"; rule+="---:|"; done
  echo "$header"
  echo "$rule"
  for name in unchanged $(printf '%s\n' "${bugs[@]}" | cut -d: -f1); do
    pattern=$(pattern_of "$name")
    sets=("$out/$name"/seeds-*)
    [ -e "${sets[0]}" ] || continue
    row="| $name | ${#sets[@]} |"
    for d in $deltas; do
      fails=0
      for dir in "${sets[@]}"; do
        "$normal" check "$dir" --baseline results/baseline-ci.yaml --only "$pattern" \
          --min-effect "$d" >/dev/null || fails=$((fails + 1))
      done
      row+=" $fails |"
    done
    echo "$row"
  done
} | tee "$out/summary.md"

# What each cell can see: the median width of its interval over the unchanged sets.
{
  echo "| cell | unchanged sets | median interval width |"
  echo "|---|---:|---:|"
  for dir in "$out"/unchanged/seeds-*; do
    "$normal" check "$dir" --baseline results/baseline-ci.yaml --json
    echo
  done | python3 -c '
import json, statistics, sys
widths = {}
for doc in sys.stdin.read().split("\n\n"):
    if doc.strip():
        for c in json.loads(doc)["cells"]:
            if c.get("ci95"):
                lo, hi = c["ci95"]
                widths.setdefault(c["env"] + " " + c["algo"], []).append(hi - lo)
for k in sorted(widths):
    print(f"| {k} | {len(widths[k])} | {statistics.median(widths[k]):.2f} |")
'
} | tee "$out/widths.md"
# Where and with what it ran.
{
  echo "Measured by \`tools/gate_power.sh\` (FALSE_ALARM_SETS=$false_alarm_sets, BUG_SETS=$bug_sets) on $(date -u +%F):"
  echo "$(lscpu | sed -n 's/^Model name: *//p' | head -1) (family $(lscpu | sed -n 's/^CPU family: *//p'), model $(lscpu | sed -n 's/^Model: *//p')), $(nproc) cores; the binaries' sha256: $(sha256sum "$normal" | cut -c1-12) (production), $(sha256sum "$planted" | cut -c1-12) (planted-bugs), from commit $(git rev-parse --short HEAD)."
} | tee "$out/about.md"
