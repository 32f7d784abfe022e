#!/usr/bin/env bash
# refactor_check.sh OLD_BINARY NEW_BINARY: runs both builds on the same inputs and diffs
# what they write, wall-clock fields aside (CONTRIBUTING.md, "Refactoring safely").
# Prints "identical" and exits 0, or the differences and exits 1. Run from the repo root;
# the tiny sweep takes a few core-minutes per binary.
set -u
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
# Both under the same file name, so that --help texts (which name the binary) compare.
mkdir -p "$work/bin-old" "$work/bin-new"
cp "$1" "$work/bin-old/abq-bench"; cp "$2" "$work/bin-new/abq-bench"
old=$work/bin-old/abq-bench; new=$work/bin-new/abq-bench
cd "$(dirname "$0")/.."
capture() { # BIN OUT
  local bin=$1 out=$2; mkdir -p "$out"
  for f in experiments/*.yaml tests/data/every-kind.yaml; do
    "$bin" validate "$f" --jobs > "$out/validate-$(basename "$f" .yaml).txt" 2>&1; echo "rc=$?" >> "$out/validate-$(basename "$f" .yaml).txt"
  done
  "$bin" env list > "$out/env-list.txt" 2>&1
  "$bin" env list --json > "$out/env-list.json" 2>&1
  for fmt in markdown csv latex json; do
    "$bin" report results/paper --paper --format $fmt > "$out/report.$fmt" 2>&1; echo "rc=$?" >> "$out/report.$fmt"
  done
  "$bin" check results/paper --baseline results/baseline-paper.yaml > "$out/check.txt" 2>&1; echo "rc=$?" >> "$out/check.txt"
  "$bin" slurm experiments/paper.yaml --out "$work/slurm" > /dev/null 2>&1
  sed "s|$(dirname "$bin")|BINDIR|g" "$work/slurm/slurm/sweep.sbatch" > "$out/sweep.sbatch" 2>/dev/null
  cp "$work/slurm/slurm/jobs.tsv" "$out/jobs.tsv" 2>/dev/null; rm -rf "$work/slurm"
  "$bin" --help > "$out/help.txt" 2>&1
  for c in run report check status slurm validate play tensorboard bench env "bench agent" "bench env" "bench sweep" "bench checkpoint" "env list" "env replay" "env random-score"; do
    $bin $c --help > "$out/help-${c// /-}.txt" 2>&1
  done
  # The tiny sweep over every env x algorithm: whole, and stopped every 2 episodes and resumed.
  "$bin" run tests/data/every-kind.yaml --out "$out/tiny" --quiet --jobs 2 > /dev/null 2>&1
  for _ in 1 2 3 4; do
    "$bin" run tests/data/every-kind.yaml --out "$out/tiny-resumed" --quiet --jobs 2 --max-episodes 2 \
      --checkpoint-dir "$work/ckpt-$(basename "$out")" > /dev/null 2>&1
  done
}
capture "$old" "$work/old"
capture "$new" "$work/new"
# Wall-clock fields (summary.json times, TensorBoard event wall times) differ run to run.
python3 - "$work" <<'PY'
import json, os, sys, filecmp
work = sys.argv[1]
CLOCK = {"wall_seconds", "train_seconds", "test_seconds", "started_unix", "finished_unix",
         "seconds_per_step", "train_seconds_per_step", "written_unix", "cpu_seconds", "host"}
def norm(path):
    if path.endswith(".json"):
        try:
            v = json.load(open(path))
        except Exception:
            return open(path, "rb").read()
        def strip(x):
            if isinstance(x, dict):
                return {k: strip(v) for k, v in x.items() if k not in CLOCK and not k.endswith("_unix") and not k.endswith("seconds")}
            if isinstance(x, list):
                return [strip(v) for v in x]
            return x
        return json.dumps(strip(v), sort_keys=True)
    if path.endswith(".csv"):
        rows = [l.split(",") for l in open(path).read().splitlines()]
        keep = [i for i, h in enumerate(rows[0] if rows else []) if h not in CLOCK]
        return "\n".join(",".join(r[i] for i in keep if i < len(r)) for r in rows)
    return open(path, "rb").read()
diffs = []
compared = 0
for side in ("old",):
    for root, _, files in os.walk(os.path.join(work, side)):
        for f in files:
            a = os.path.join(root, f)
            rel = os.path.relpath(a, os.path.join(work, side))
            if "/tb/" in "/" + rel or rel.endswith(".lock"):
                continue
            b = os.path.join(work, "new", rel)
            if not os.path.exists(b):
                diffs.append(f"only in the old build's output: {rel}")
            elif norm(a) != norm(b):
                diffs.append(f"differs: {rel}")
            compared += 1
for root, _, files in os.walk(os.path.join(work, "new")):
    for f in files:
        rel = os.path.relpath(os.path.join(root, f), os.path.join(work, "new"))
        if "/tb/" not in "/" + rel and not os.path.exists(os.path.join(work, "old", rel)):
            diffs.append(f"only in the new build's output: {rel}")
# Each build's stopped-and-resumed sweep must equal its own whole run.
for side in ("old", "new"):
    whole, res = os.path.join(work, side, "tiny"), os.path.join(work, side, "tiny-resumed")
    for root, _, files in os.walk(whole):
        for f in files:
            a = os.path.join(root, f); rel = os.path.relpath(a, whole)
            if "/tb/" in "/" + rel or f == "jobs.json":
                continue
            b = os.path.join(res, rel)
            if not os.path.exists(b) or norm(a) != norm(b):
                diffs.append(f"{side}: resumed differs from whole: {rel}")
if diffs:
    print("\n".join(sorted(diffs)))
    sys.exit(1)
jobs = sum(f == "summary.json" for _, _, fs in os.walk(os.path.join(work, "new", "tiny")) for f in fs)
if jobs == 0:
    print("the tiny sweep wrote no finished job: nothing was compared")
    sys.exit(1)
print(f"identical ({compared} files, {jobs} finished tiny jobs, each also stopped and resumed)")
PY
