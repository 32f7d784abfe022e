#!/usr/bin/env bash
# Sets up the machine and runs the whole default test suite (what CI runs):
# unit, conformance, gradient, CLI and end-to-end tests, then the fixed-seed CI sweep
# checked against the committed baseline (the regression gate).
# ABQ_BLAS=mkl tests the MKL build instead (feature `mkl`, in target-mkl/; not run by CI):
# the same tests, without the CI-sweep gate, whose baseline holds OpenBLAS's bits.
set -euo pipefail
cd "$(dirname "$0")/.."
# The Slurm test (tests/slurm.rs) brings up a one-node cluster with scripts/slurm-local.sh,
# which needs root; ABQ_SLURM_TEST=0 leaves it out.
if [ "$(id -u)" -eq 0 ] && [ "${ABQ_SLURM_TEST:-1}" = "1" ]; then
  export ABQ_SLURM_TEST=1 ABQ_WITH_SLURM=1
  # The test stops the cluster itself, pass or fail; this covers a test process that was
  # killed. A cluster that was up before is left as it was.
  if ! scripts/slurm-local.sh status >/dev/null 2>&1; then
    trap 'scripts/slurm-local.sh stop >/dev/null 2>&1 || true' EXIT
  fi
else
  export ABQ_SLURM_TEST=0
  echo "test.sh: not root (or ABQ_SLURM_TEST=0): the local Slurm cluster test is skipped"
fi
scripts/setup.sh
if [ "${ABQ_BLAS:-openblas}" = "mkl" ]; then
  export CARGO_TARGET_DIR=target-mkl
  features=(--no-default-features --features mkl,box2d)
  cargo build --release --locked "${features[@]}"
  cargo test --release --locked "${features[@]}"
  # One seed of the CI sweep is chaotic under any change of rounding (TD3 on Pendulum:
  # -125 to -557 over 12 seeds with OpenBLAS, -126 to -988 with MKL), so OpenBLAS's
  # baseline does not gate MKL's bits; the committed results are checked as they are.
  target-mkl/release/abq-bench check results/paper --baseline results/baseline-paper.yaml
  exit 0
fi
cargo build --release --locked
cargo test --release --locked
bin=target/release/abq-bench
# The gate: a broken agent (random policy, about -1200 on Pendulum) falls far below the
# baseline; one seed's chaotic spread stays inside the 300 tolerance below it (seed 0 is
# TD3's worst of 12 seeds here, -557; the others reach -125 to -391).
"$bin" run experiments/ci.yaml --out target/ci-results --force --quiet
"$bin" check target/ci-results --baseline results/baseline-ci.yaml --abs-tol 300 --rel-tol 0
# The published reproduction (results/paper/, finished jobs only) against its baseline.
"$bin" check results/paper --baseline results/baseline-paper.yaml
