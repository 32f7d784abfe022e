#!/usr/bin/env bash
# Sets up a fresh Debian machine and runs the main job: the env table (the paper's
# Table 1), a conformance replay against Gymnasium, then the quick sweep
# (experiments/quick.yaml: all four agents, Pendulum-v1 and HalfCheetah-v4, 3 seeds, a few
# minutes on two cores) and its report: Table 2 with intervals, the aggregates over envs,
# the plots, and last a one-line reading of the table.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cargo build --release --locked
bin=target/release/abq-bench
"$bin" env list
"$bin" env replay tests/data/conformance/HalfCheetah-v4_seed0_grid25.json tests/data/conformance/Humanoid-v4_seed0_uniform.json | tail -n 1
"$bin" run experiments/quick.yaml --out results/quick
# A 10-episode moving average: the quick runs are 40-100 episodes, too short for the
# paper's 100. The report's last line is its one-line reading.
"$bin" report results/quick --plots results/quick/plots --window 10 | tee results/quick/report.md
