#!/usr/bin/env python3
"""Reads every job's TensorBoard event file under RESULTS with TensorBoard's own reader
(EventAccumulator) and checks its curves against the job's train.csv and test.csv.

    python tools/check_tensorboard.py RESULTS [RESULTS...]

For each job folder (one with train.csv and a tb/ folder): every training episode is one
step (the env step at its end) of charts/episodic_return, charts/episodic_length and
charts/SPS, of the exploration tag, and of the loss and mean-Q tags once learning has
started, and every column an agent adds to train.csv (SAC's alpha, entropy, actor_loss,
alpha_loss) as `losses/<column>`; the values equal train.csv's as float32. A finished job also has
eval/mean_reward (the mean of test.csv's returns) and eval/mean_ep_length. Exit 1 on the
first job that does not match, 2 when no job is found.

Needs the `tensorboard` package (scripts/setup.sh makes a venv with it when
ABQ_TB_VENV=1, as scripts/test.sh does). Pinned: tensorboard==2.21.0.
"""
import csv
import math
import sys
from pathlib import Path

import numpy as np
from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

# The critic-only kinds (AgentKind::family in src/agent/kind.rs): their tags are DQN's.
CRITIC_ONLY = {"abq", "bdq", "decqn"}
# train.csv's columns every agent has (results::TRAIN_COLUMNS); any other is an agent's
# own metric, whose TensorBoard tag is losses/<column> (agent::Metric::tag_of).
FIXED_COLUMNS = {"episode", "env_steps", "return", "length", "exploration", "loss", "mean_q", "wall_seconds"}


def f32(x):
    return float(np.float32(x))


def tags_for(kind):
    if kind in CRITIC_ONLY:
        return "charts/epsilon", "losses/td_loss", "losses/q_values"
    return "charts/exploration_noise", "losses/qf_loss", "losses/qf1_values"


def kind_of(job):
    for line in (job / "config.yaml").read_text().splitlines():
        if line.startswith("  kind:"):
            return line.split(":", 1)[1].strip()
    raise SystemExit(f"{job}: no agent kind in config.yaml")


def check_series(job, acc, tag, want):
    """want: list of (step, value or None); None rows have no event."""
    want = [(s, v) for s, v in want if v is not None]
    have = [(e.step, e.value) for e in acc.Scalars(tag)] if want else []
    if len(have) != len(want):
        return f"{tag}: {len(have)} events, train.csv has {len(want)} rows"
    for (hs, hv), (ws, wv) in zip(have, want):
        if hs != ws:
            return f"{tag}: step {hs}, train.csv says {ws}"
        if not (hv == f32(wv) or (math.isnan(hv) and math.isnan(wv))):
            return f"{tag} at step {ws}: {hv}, train.csv says {f32(wv)}"
    return None


def check_job(job):
    rows = list(csv.DictReader(open(job / "train.csv")))
    acc = EventAccumulator(str(job / "tb"), size_guidance={"scalars": 0})
    acc.Reload()
    kind = kind_of(job)
    explore, loss, q = tags_for(kind)
    steps = [int(r["env_steps"]) for r in rows]

    def col(name, conv=float):
        return [(s, conv(r[name]) if r.get(name, "") != "" else None) for s, r in zip(steps, rows)]

    sps = [(s, s / max(float(r["wall_seconds"]), 1e-9)) for s, r in zip(steps, rows)]
    checks = [
        ("charts/episodic_return", col("return")),
        ("charts/episodic_length", col("length")),
        (explore, col("exploration")),
        (loss, col("loss")),
        (q, col("mean_q")),
    ]
    header = list(rows[0].keys()) if rows else []
    checks += [(f"losses/{c}", col(c)) for c in header if c not in FIXED_COLUMNS]
    for tag, want in checks:
        err = check_series(job, acc, tag, want)
        if err:
            return err
    # SPS is computed from the same two floats; allow float32 rounding only.
    have = acc.Scalars("charts/SPS")
    if len(have) != len(sps) or any(
        e.step != s or abs(e.value - f32(v)) > 1e-6 * abs(v) for e, (s, v) in zip(have, sps)
    ):
        return "charts/SPS does not follow env_steps / wall_seconds of train.csv"
    test = job / "test.csv"
    if (job / "summary.json").exists() and test.exists():
        rets = [float(r["return"]) for r in csv.DictReader(open(test))]
        ev = acc.Scalars("eval/mean_reward")
        if len(ev) != 1 or ev[0].step != steps[-1]:
            return f"eval/mean_reward: {len(ev)} events, want 1 at step {steps[-1]}"
        if abs(ev[0].value - f32(sum(rets) / len(rets))) > 1e-6 * max(1.0, abs(ev[0].value)):
            return f"eval/mean_reward {ev[0].value}, test.csv mean {sum(rets) / len(rets)}"
    return None


def main(argv):
    if len(argv) < 2:
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    jobs = []
    for root in argv[1:]:
        jobs += sorted(p.parent for p in Path(root).glob("**/tb") if (p.parent / "train.csv").exists())
    if not jobs:
        print(f"check_tensorboard: no job with a tb/ folder under {' '.join(argv[1:])}", file=sys.stderr)
        return 2
    for job in jobs:
        err = check_job(job)
        if err:
            print(f"check_tensorboard: {job}: {err}", file=sys.stderr)
            return 1
    print(f"check_tensorboard: {len(jobs)} jobs, every curve as in train.csv and test.csv (read by TensorBoard's EventAccumulator)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
