#!/usr/bin/env python3
"""Stable-Baselines3's TD3 training rate on HalfCheetah-v4, beside `abq-bench bench agent`.

Not a dependency of abq-bench: the reference for the last lines of `bench agent` ("TD3
training on HalfCheetah-v4 (env + act + store + update per step)"), run in the same sitting
(issue 10). Needs `pip install stable-baselines3==2.9.2 gymnasium==0.29.1 mujoco==2.3.3
"imageio>=2.14.1" torch==2.15.0`. One thread; the same schedule as abq-bench's measurement: 1000 random start
steps untimed, then --steps training steps (one update of batch 256 per env step) timed.

    python3 tools/reference/bench_sb3.py [--steps 2000] [--json]
"""
import argparse
import json
import time

import gymnasium as gym
import torch
from stable_baselines3 import TD3


def rate(net_arch, steps, start=1000):
    env = gym.make("HalfCheetah-v4")
    model = TD3(
        "MlpPolicy",
        env,
        policy_kwargs={"net_arch": list(net_arch)},
        learning_starts=start,
        batch_size=256,
        train_freq=1,
        gradient_steps=1,
        buffer_size=start + steps + 1000,
        device="cpu",
        seed=3,
        verbose=0,
    )
    model.learn(total_timesteps=start)
    t = time.perf_counter()
    model.learn(total_timesteps=steps, reset_num_timesteps=False)
    return steps / (time.perf_counter() - t)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    torch.set_num_threads(1)
    rows = [
        {"label": label, "hidden": list(arch), "steps_per_s": rate(arch, args.steps)}
        for label, arch in [("author 256-256", (256, 256)), ("SB3-comparable 256-128", (256, 128))]
    ]
    if args.json:
        print(json.dumps({"torch": torch.__version__, "sb3": TD3.__module__, "rates": rows}, indent=2))
        return
    for r in rows:
        print(f"SB3 TD3 {r['label']} {r['hidden']}, batch 256: {r['steps_per_s']:.0f} env steps/s over {args.steps} steps")


if __name__ == "__main__":
    main()
