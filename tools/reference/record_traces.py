#!/usr/bin/env python3
"""Record conformance traces from Gymnasium 0.29.1 in abq-bench's trace schema.

Developer tooling only (never used by the Rust binary). Set up with the MuJoCo 2.2.2
wheel built against Debian's libmujoco (the library the project links):
    OUT=target/mujoco222 bash ../shared/tools/build_mujoco222.sh
    target/mujoco222/venv/bin/python tools/reference/record_traces.py ...
(mujoco==2.3.3 from PyPI steps HalfCheetah, Ant and Humanoid bit-identically to 2.2.2 but
not every model in every contact state: record new envs with 2.2.2.)

Any Gymnasium MuJoCo env id works (the model file is the env's own, `xml` in the trace is
its basename), and Pendulum-v1. `max_episode_steps` in --kwargs is gym.make's TimeLimit.

Examples:
    tools/reference/record_traces.py --env Ant-v4 --seed 7 --policy uniform --out /tmp/traces
    tools/reference/record_traces.py --env Humanoid-v4 --seed 3 --policy grid25 \
        --kwargs '{"terminate_when_unhealthy": false}' --max-steps 300 --tag alive
    tools/reference/record_traces.py --env Hopper-v4 --seed 2 --policy uniform \
        --kwargs '{"max_episode_steps": 40, "healthy_angle_range": [-1, 1]}' --tag short

Schema: tests/data/conformance/README.md. The random policy uses
numpy.random.default_rng(seed), independent of the env's RNG (seeded by reset(seed)).
Actions are computed in float64, rounded to float32 and passed as float64 arrays.
"""
import argparse
import json
import os

import gymnasium as gym
import numpy as np



def floats(a):
    return [float(x) for x in np.asarray(a, dtype=np.float64).ravel()]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--env", required=True, help="a Gymnasium MuJoCo id (e.g. Hopper-v4) or Pendulum-v1")
    ap.add_argument("--seed", type=int, required=True)
    ap.add_argument("--policy", choices=["grid25", "uniform"], default="uniform")
    ap.add_argument("--kwargs", default="{}", help="Gymnasium constructor kwargs as JSON")
    ap.add_argument("--max-steps", type=int, default=None)
    ap.add_argument("--tag", default=None, help="suffix of the file name")
    ap.add_argument("--out", default=".")
    args = ap.parse_args()

    kwargs = json.loads(args.kwargs)
    env = gym.make(args.env, **kwargs)
    u = env.unwrapped
    from gymnasium.envs.mujoco.mujoco_env import MujocoEnv

    is_mujoco = isinstance(u, MujocoEnv)
    if not is_mujoco and args.env != "Pendulum-v1":
        ap.error(f"{args.env}: not a MuJoCo env (BipedalWalker has record_bipedal_traces.py)")
    if is_mujoco:
        import mujoco
        low, high = (u.model.actuator_ctrlrange[:, 0].copy(), u.model.actuator_ctrlrange[:, 1].copy())
    else:
        low, high = np.array([-2.0]), np.array([2.0])
    time_limit = env.spec.max_episode_steps
    max_steps = args.max_steps or time_limit

    # Capture the exact arguments reset_model passes to set_state: the recorded init.qpos
    # is the state after mj_forward normalised the quaternion, and normalising it again can
    # move the last bit (and with it the solver's warm start).
    captured = {}
    if is_mujoco:
        orig_set_state = u.set_state

        def capture(qpos, qvel):
            captured["qpos"], captured["qvel"] = floats(qpos), floats(qvel)
            orig_set_state(qpos, qvel)

        u.set_state = capture
    obs, _ = env.reset(seed=args.seed)
    rng = np.random.default_rng(args.seed)
    if is_mujoco:
        init = {"qpos": floats(u.data.qpos), "qvel": floats(u.data.qvel), "set_state": captured}
    else:
        init = {"state": floats(u.state)}
    trace = {
        "env": args.env,
        "gymnasium": gym.__version__,
        "mujoco": mujoco.__version__ if is_mujoco else None,
        "seed": args.seed,
        "policy": args.policy,
        "env_kwargs": kwargs,
        "dt": float(u.dt),
        "frame_skip": int(u.frame_skip) if is_mujoco else None,
        "max_steps": max_steps,
        "time_limit": time_limit,
        "action_low": floats(env.action_space.low),
        "action_high": floats(env.action_space.high),
    }
    if is_mujoco:
        trace.update({"xml": os.path.basename(u.fullpath), "nq": int(u.model.nq), "nv": int(u.model.nv), "nu": int(u.model.nu)})
    trace.update({"obs_dim": int(np.asarray(obs).size), "init": init, "init_obs": floats(obs)})

    steps = []
    for _ in range(max_steps):
        if args.policy == "grid25":
            j = rng.integers(0, 25, size=low.shape)
            a = low + j * (high - low) / 24
        else:
            a = rng.uniform(low, high)
        a = np.asarray(a, dtype=np.float32).astype(np.float64)
        obs, reward, terminated, truncated, info = env.step(a)
        step = {"action": floats(a)}
        if is_mujoco:
            step.update({"qpos": floats(u.data.qpos), "qvel": floats(u.data.qvel)})
        else:
            step["state"] = floats(u.state)
        step.update({
            "obs": floats(obs),
            "reward": float(reward),
            "terminated": bool(terminated),
            "truncated": bool(truncated),
            "info": {k: float(v) for k, v in info.items() if np.isscalar(v) and isinstance(v, (float, np.floating))},
        })
        steps.append(step)
        if terminated or truncated:
            break
    trace["steps"] = steps
    trace["n_steps"] = len(steps)

    name = f"{args.env}_seed{args.seed}_{args.policy}" + (f"_{args.tag}" if args.tag else "") + ".json"
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, name)
    with open(path, "w") as f:
        json.dump(trace, f)
    print(f"{path}: {len(steps)} steps, terminated={steps[-1]['terminated']}, truncated={steps[-1]['truncated']}")


if __name__ == "__main__":
    main()
