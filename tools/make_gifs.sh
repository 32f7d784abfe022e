#!/usr/bin/env bash
# The GIFs of docs/reproduction.md: the first greedy test episode of each committed seed-0 agent (or the
# lowest seed with weights) of
# results/paper (ABQ and TD3; BDQ and DDPG with ALGOS="abq bdq ddpg td3"), drawn by
# `abq-bench play --video`, small enough for a README (under 1 MB each).
#   tools/make_gifs.sh [BIN]      (BIN: default target/release/abq-bench)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-target/release/abq-bench}
out=docs/gifs
mkdir -p "$out"
for algo in ${ALGOS:-abq td3}; do
  for env in Pendulum-v1 BipedalWalker-v3 HalfCheetah-v4 Ant-v4 Humanoid-v4; do
    # Seed 0, else the lowest seed whose weights are committed.
    job=""
    for seed in 0 1 2; do
      if [ -f "results/paper/$env/$algo/seed-$seed/agent.safetensors" ]; then
        job=results/paper/$env/$algo/seed-$seed
        break
      fi
    done
    if [ -z "$job" ]; then
      echo "make_gifs: no $env $algo job with weights, skipped" >&2
      continue
    fi
    case $env in
      Pendulum-v1) opts=(--size 160x160 --every 2 --max-frames 100) ;;
      BipedalWalker-v3) opts=(--size 300x200 --every 3 --max-frames 200) ;;
      *) opts=(--size 160x160 --every 2 --max-frames 75) ;;
    esac
    "$bin" play "$job" --episodes 1 --video "$out/$env-$algo.gif" "${opts[@]}" >/dev/null
    echo "make_gifs: $out/$env-$algo.gif from $job, $(du -k "$out/$env-$algo.gif" | cut -f1) kB"
  done
done
