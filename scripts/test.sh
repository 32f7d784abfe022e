#!/usr/bin/env bash
# Sets up the machine and runs the whole default test suite (what CI runs):
# unit, conformance, gradient, CLI and end-to-end tests, then the fixed-seed CI sweep
# checked against the committed baseline (the regression gate).
# ABQ_BLAS=mkl tests the MKL build instead (feature `mkl`, in target-mkl/; not run by CI):
# the same tests and the same statistical gate (the baseline's bits are OpenBLAS's).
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
# TensorBoard's own reader checks the event files the CI sweep writes (a venv in target/).
export ABQ_TB_VENV=1
scripts/setup.sh
tb_python="${CARGO_TARGET_DIR:-target}/tb-venv/bin/python"
if [ "${ABQ_BLAS:-openblas}" = "mkl" ]; then
  export CARGO_TARGET_DIR=target-mkl
  features=(--no-default-features --features mkl,box2d)
  cargo build --release --locked "${features[@]}"
  cargo test --release --locked "${features[@]}"
  # MKL's bits differ from OpenBLAS's; the statistical gate judges them against the
  # OpenBLAS baseline as distributions (docs/statistics.md, "Regression check").
  target-mkl/release/abq-bench run experiments/ci.yaml --out target-mkl/ci-results --force --quiet
  target-mkl/release/abq-bench check target-mkl/ci-results --baseline results/baseline-ci.yaml
  "$tb_python" tools/check_tensorboard.py target-mkl/ci-results
  target-mkl/release/abq-bench check results/paper --baseline results/baseline-paper.yaml
  exit 0
fi
cargo build --release --locked
cargo test --release --locked
bin=target/release/abq-bench
# The gate (docs/statistics.md, "Regression check"): five seeds of each (env, algo) of the CI sweep
# against the baseline's five, as distributions; a cell fails when the 95% interval of its
# normalised IQM difference lies below the baseline file's minimum effect.
"$bin" run experiments/ci.yaml --out target/ci-results --force --quiet
"$bin" check target/ci-results --baseline results/baseline-ci.yaml
# Every job's TensorBoard curves, read by TensorBoard itself, equal train.csv/test.csv:
# as the CI jobs wrote them live, and as `tensorboard` writes them for results/paper.
"$tb_python" tools/check_tensorboard.py target/ci-results
# Finished jobs only (those with a summary.json): a job running in results/paper meanwhile
# writes its train.csv and event file at different instants.
rm -rf target/paper-tb && mkdir -p target/paper-tb
mapfile -t finished < <(cd results/paper && find . -name summary.json -printf '%h\n' | sort)
tar -C results/paper --exclude='*.safetensors' -cf - "${finished[@]}" | tar -C target/paper-tb -xf -
"$bin" tensorboard target/paper-tb
"$tb_python" tools/check_tensorboard.py target/paper-tb
# The published reproduction (results/paper/, finished jobs only) against its baseline:
# by the same statistical gate, and bit for bit (the baseline is written from these files).
"$bin" check results/paper --baseline results/baseline-paper.yaml
"$bin" check results/paper --baseline results/baseline-paper.yaml --exact
# The report blocks and readings of README.md and docs/ (docs/reproduction.md, "The
# paper's claims, one by one") are what the report prints now: a number or verdict word
# there cannot go stale.
tools/readme_report.sh --check "$bin"
