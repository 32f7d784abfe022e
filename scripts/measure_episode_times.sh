#!/usr/bin/env bash
# Measures the wall time per env step (and per episode at the time limit) of every
# (env, algo) of experiments/paper.yaml with its networks, batch sizes and update rates,
# counting only episodes that start after learning has started, and projects the sweep.
# Usage: scripts/measure_episode_times.sh [OUT_DIR]   (a few minutes on two cores)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-target/timing}
bin=target/release/abq-bench
cargo build --release --locked -q
tmp=$(mktemp --suffix=.yaml)
trap 'rm -f "$tmp"' EXIT
python3 - experiments/paper.yaml "$tmp" <<'PY'
import re, sys
s = open(sys.argv[1]).read()
s = s.replace("name: paper\n", "name: timing\n", 1)
s = re.sub(r"^seeds: .*$", "seeds: [0]", s, flags=re.M)
s = re.sub(r"^test_episodes: .*$", "test_episodes: 1", s, flags=re.M)
s = re.sub(r"learning_starts: \d+", "learning_starts: 300", s)
s = re.sub(r"start_steps: \d+", "start_steps: 300", s)
# Enough episodes per env to pass 300 steps and time a few updating episodes.
episodes = {"Pendulum-v1": 6, "BipedalWalker-v3": 12, "HalfCheetah-v4": 3, "Ant-v4": 25, "Humanoid-v4": 40}
for env, n in episodes.items():
    s = s.replace(f"  - id: {env}", f"  - id: {env}\n    train_episodes: {n}")
open(sys.argv[2], "w").write(s)
PY
"$bin" run "$tmp" --out "$out" --jobs 1 --force --quiet --no-weights
python3 - "$out" <<'PY'
import csv, glob, os, sys
out = sys.argv[1]
limits = {"Pendulum-v1": 200, "BipedalWalker-v3": 1600, "HalfCheetah-v4": 1000, "Ant-v4": 1000, "Humanoid-v4": 1000}
order = list(limits)
rows = []
for f in glob.glob(os.path.join(out, "*", "*", "seed-0", "train.csv")):
    env, algo = f.split(os.sep)[-4:-2]
    r = list(csv.DictReader(open(f)))
    prev_wall, steps, secs = 0.0, 0, 0.0
    for row in r:
        start = int(row["env_steps"]) - int(row["length"])
        wall = float(row["wall_seconds"])
        if start >= 300:
            steps += int(row["length"]); secs += wall - prev_wall
        prev_wall = wall
    rows.append((order.index(env), env, algo, secs / steps if steps else float("nan"), steps))
rows.sort()
print(f"{'env':<18} {'algo':<5} {'ms/step':>8} {'timed steps':>12} {'s/episode at limit':>19}")
total = 0.0
for _, env, algo, s, n in rows:
    ep = s * limits[env]
    total += ep * 2000 * 3
    print(f"{env:<18} {algo:<5} {1e3 * s:>8.3f} {n:>12} {ep:>19.2f}")
print(f"projected paper sweep if every episode ran to its time limit "
      f"(2000 episodes x 3 seeds, 2 jobs at a time): {total / 2 / 3600:.1f} h")
PY
