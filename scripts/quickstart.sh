#!/usr/bin/env bash
# Sets up a fresh Debian machine and runs the main job: the env table (the paper's
# Table 1), a conformance replay against Gymnasium, then the quick sweep
# (experiments/quick.yaml, a few minutes) and its report: Table 2 and the plots.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cargo build --release --locked
bin=target/release/abq-bench
"$bin" env list
"$bin" env replay tests/data/conformance/HalfCheetah-v4_seed0_grid25.json tests/data/conformance/Humanoid-v4_seed0_uniform.json | tail -n 1
"$bin" run experiments/quick.yaml --out results/quick
"$bin" report results/quick --plots results/quick/plots
