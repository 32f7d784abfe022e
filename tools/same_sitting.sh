#!/usr/bin/env bash
# tools/same_sitting.sh OUT [LABEL=]BIN... : the speed comparison of docs/performance.md
# in one sitting, every process pinned to one CPU (taskset -c ${CPU:-0}):
#   ROUNDS (default 2) rounds, each running `bench agent --json` of every BIN in turn
#   (alternating, so drifting load hits every build alike), then once each the references
#   that are installed: tools/reference/bench_jax.py (the venv target/jax-venv), and
#   bench_torch.py and bench_sb3.py (target/torch-venv; tools/reference/requirements-bench.txt).
# REFERENCES=0 leaves the references out (our builds only).
# Writes OUT/<round>-<bin name>.json, OUT/jax.json, OUT/torch.json, OUT/sb3.json and
# OUT/table.md (updates/s per update and source, the best of each source's runs), and
# prints the table. Pause other work on the machine first (`kill -STOP`), or say so beside
# the figures: the references and our builds must see the same machine.
#   tools/same_sitting.sh target/sitting openblas=target/release/abq-bench \
#     xsmm=target/xsmm/release/abq-bench
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: tools/same_sitting.sh OUT BIN...}; shift
[ $# -ge 1 ] || { echo "same_sitting.sh: give at least one abq-bench binary" >&2; exit 2; }
cpu=${CPU:-0}; rounds=${ROUNDS:-2}
updates=${UPDATES:-300}; reps=${REPS:-3}; td3_steps=${TD3_STEPS:-1000}
mkdir -p "$out"
pin=(taskset -c "$cpu")
for r in $(seq 1 "$rounds"); do
  for spec in "$@"; do
    bin=${spec#*=}; name=${spec%%=*}; [ "$spec" = "$bin" ] && name=$(basename "$bin")
    [ -x "$bin" ] || { echo "same_sitting.sh: $bin is not an executable" >&2; exit 2; }
    echo "round $r: $bin" >&2
    "${pin[@]}" "$bin" bench agent --json --updates "$updates" --reps "$reps" \
      --td3-train-steps "$td3_steps" >"$out/$r-$name.json"
  done
done
refs=${REFERENCES:-1}
if [ "$refs" = 1 ] && [ -x target/jax-venv/bin/python ]; then
  echo "JAX" >&2
  "${pin[@]}" target/jax-venv/bin/python tools/reference/bench_jax.py --json \
    --updates "$updates" --reps "$reps" >"$out/jax.json"
fi
if [ "$refs" = 1 ] && [ -x target/torch-venv/bin/python ]; then
  echo "PyTorch" >&2
  "${pin[@]}" target/torch-venv/bin/python tools/reference/bench_torch.py --json \
    --updates "$updates" --reps "$reps" >"$out/torch.json"
  echo "Stable-Baselines3" >&2
  "${pin[@]}" target/torch-venv/bin/python tools/reference/bench_sb3.py --json \
    --steps "$td3_steps" >"$out/sb3.json"
fi
python3 - "$out" <<'EOF'
import json, pathlib, sys
out = pathlib.Path(sys.argv[1])
cols, best, train, cpu = [], {}, {}, None
def put(src, key, v):
    if src not in cols:
        cols.append(src)
    best[(key, src)] = max(best.get((key, src), 0.0), v)
for f in sorted(out.glob("[0-9]*-*.json")):
    d = json.loads(f.read_text())
    src = "ours " + f.stem.split("-", 1)[1]
    cpu = cpu or d["machine"]["cpu_model"]
    for e in d["entries"]:
        put(src, (e["agent"], e["shape"]), e["updates_per_s"])
    for t in d["td3_training"]:
        train[(t["label"], src)] = max(train.get((t["label"], src), 0.0), t["steps_per_s"])
for name in ("jax", "torch"):
    f = out / f"{name}.json"
    if f.exists():
        for e in json.loads(f.read_text())["entries"]:
            put({"jax": "JAX", "torch": "PyTorch"}[name], (e["agent"], e["shape"]), e["updates_per_s"])
keys = sorted({k for k, _ in best}, key=lambda k: (k[1] != "HalfCheetah", k[0]))
lines = [f"CPU: {cpu}; every process on one CPU; updates/s, best of the runs", "",
         "| update | " + " | ".join(cols) + " |", "|---|" + "---:|" * len(cols)]
for k in keys:
    cells = [f"{best[(k, c)]:.0f}" if (k, c) in best else "-" for c in cols]
    lines.append(f"| {k[0]}, {k[1]} | " + " | ".join(cells) + " |")
sb3 = out / "sb3.json"
if train:
    lines += ["", "TD3 training on HalfCheetah-v4, env steps/s:"]
    for (label, src), v in sorted(train.items()):
        lines.append(f"- {src}, {label}: {v:.0f}")
    if sb3.exists():
        for row in json.loads(sb3.read_text()).get("rates", []):
            lines.append(f"- Stable-Baselines3, {row['label']}: {row['steps_per_s']:.0f}")
(out / "table.md").write_text("\n".join(lines) + "\n")
print("\n".join(lines))
EOF
