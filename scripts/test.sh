#!/usr/bin/env bash
# Sets up the machine and runs the whole default test suite (what CI runs):
# unit, conformance, gradient, CLI and end-to-end tests, then the fixed-seed CI sweep
# checked against the committed baseline (the regression gate).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cargo build --release --locked
cargo test --release --locked
bin=target/release/abq-bench
# The gate: a broken agent (random policy, about -1200 on Pendulum) falls far below the
# baseline; one seed's chaotic spread (tens) stays inside the 300 tolerance.
"$bin" run experiments/ci.yaml --out target/ci-results --force --quiet
"$bin" check target/ci-results --baseline results/baseline-ci.yaml --abs-tol 300 --rel-tol 0
