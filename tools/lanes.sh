#!/usr/bin/env bash
# One lane of long sweep jobs: runs them one after another on one core, each given a
# `--max-time` that ends at a shared deadline, so that a session can start its two lanes
# early and know they stop cleanly (exit 3, checkpoint written) before it does.
#
#   tools/lanes.sh BIN DEADLINE LOG FILE:PATTERN...
#
# BIN       the abq-bench binary (keep one binary per results folder: checkpoints and
#           summary.json name the build)
# DEADLINE  Unix time at which every job must have stopped (e.g. $(date -d 15:50 +%s))
# LOG       a file the lane appends one line per job start and end to
# FILE:PATTERN  a sweep file and the `--only` pattern of one job, e.g.
#           experiments/paper.yaml:Ant-v4/abq/seed-2
# CKPT_DIR (default /work/ckpt) holds the checkpoints, outside the repository.
# A job that needs more time than is left is still started: it stops at the deadline with
# its checkpoint, and a later lane on the same machine resumes it.
set -uo pipefail
[ $# -ge 4 ] || { sed -n 2,16p "$0" >&2; exit 2; }
BIN=$1 DEADLINE=$2 LOG=$3
shift 3
CKPT_DIR=${CKPT_DIR:-/work/ckpt}
mkdir -p "$CKPT_DIR"
for job in "$@"; do
  file=${job%%:*} pattern=${job#*:}
  left=$((DEADLINE - $(date +%s) - 60))
  if [ "$left" -le 300 ]; then
    echo "$(date -u +%FT%TZ) skip $pattern: ${left}s left before the deadline" >>"$LOG"
    continue
  fi
  echo "$(date -u +%FT%TZ) start $pattern ($file, ${left}s)" >>"$LOG"
  "$BIN" run "$file" --only "$pattern" --jobs 1 --quiet --max-time "${left}s" \
    --checkpoint-every 10m --checkpoint-dir "$CKPT_DIR" >>"$LOG.out" 2>&1
  echo "$(date -u +%FT%TZ) end $pattern: exit $?" >>"$LOG"
done
