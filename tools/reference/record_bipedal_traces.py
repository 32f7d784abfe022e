#!/usr/bin/env python3
"""Records BipedalWalker-v3 conformance traces from Gymnasium itself.

Writes one JSON file per (seed, policy[, hardcore]) in the schema of
tests/data/conformance/box2d/README.md, plus a manifest.json with sha256 sums.

Needs: pip install gymnasium==0.29.1 "numpy<2" pygame; pip install --no-deps box2d==2.3.10
(pybox2d 2.3.10 bundles Box2D C++ 2.3.0; see docs/reference/BIPEDAL_NOTES.md).

    python tools/reference/record_bipedal_traces.py --out DIR --seeds 3 4 --policies uniform grid25
    python tools/reference/record_bipedal_traces.py --out DIR --seeds 5 --policies heuristic --hardcore

Policies (their actions are what the trace holds; replay does not re-run them):
  grid25    per dimension j ~ U{0..24} from numpy.random.default_rng(seed),
            a = low + j * (high - low) / 24
  uniform   per dimension a ~ U[low, high) from numpy.random.default_rng(seed)
  heuristic the hand-written gait of bipedal_walker.py's __main__ (it walks far, and in
            hardcore mode it reaches the obstacles, so polygon-polygon contacts occur)
Every action value is rounded to float32 and passed to env.step as a float64 array.
"""

import argparse
import hashlib
import json
import os
import sys

import numpy as np
import gymnasium as gym
import Box2D
from gymnasium.envs.box2d import bipedal_walker as bw

GYM_VERSION = "0.29.1"
BOX2D_DESC = "2.3.10 (pybox2d; bundled Box2D C++ b2_version 2.3.0)"


class DrawRecorder:
    """Wraps the env's numpy Generator and records every call reset() makes."""

    def __init__(self, gen, log):
        self._gen = gen
        self._log = log

    def uniform(self, low=0.0, high=1.0):
        v = self._gen.uniform(low, high)
        self._log.append(["uniform", [float(low), float(high)], float(v)])
        return v

    def integers(self, low, high=None):
        v = self._gen.integers(low, high)
        self._log.append(["integers", [float(low), float(high)], int(v)])
        return v

    def random(self):
        v = self._gen.random()
        self._log.append(["random", [], float(v)])
        return v

    def __getattr__(self, name):
        raise AttributeError(f"unrecorded np_random call {name}: extend DrawRecorder")


# Shape inputs as Python passes them (float64), captured at the class-level setters.
_last_vertices = {}


def _hook_vertices(cls, key):
    prop = cls.vertices

    def setter(self, value):
        _last_vertices[key] = [[float(x), float(y)] for x, y in value]
        prop.fset(self, value)

    cls.vertices = property(prop.fget, setter, prop.fdel, prop.__doc__)


_hook_vertices(Box2D.b2PolygonShape, "polygon")
_hook_vertices(Box2D.b2EdgeShape, "edge")


def vec(v):
    return [float(v[0]), float(v[1])]


def body_row(b):
    p, v = b.position, b.linearVelocity
    return [float(p[0]), float(p[1]), float(b.angle), float(v[0]), float(v[1]),
            float(b.angularVelocity)]


def hull_dict(h):
    return {"position": vec(h.position), "angle": float(h.angle),
            "linearVelocity": vec(h.linearVelocity),
            "angularVelocity": float(h.angularVelocity)}


def joints_rows(env):
    return [[float(j.angle), float(j.speed)] for j in env.joints]


def fixture_dict(f):
    fd = f.filterData
    return {"friction": float(f.friction), "density": float(f.density),
            "restitution": float(f.restitution), "categoryBits": int(fd.categoryBits),
            "maskBits": int(fd.maskBits)}


def dynamic_dict(b):
    f = b.fixtures[0]
    d = {"position": vec(b.position), "angle": float(b.angle), "mass": float(b.mass),
         "inertia": float(b.inertia), "localCenter": vec(b.localCenter),
         "vertices": [vec(v) for v in f.shape.vertices]}
    d.update(fixture_dict(f))
    return d


class Heuristic:
    """The gait of bipedal_walker.py's __main__ (Gymnasium 0.29.1), unchanged."""

    STAY_ON_ONE_LEG, PUT_OTHER_DOWN, PUSH_OFF = 1, 2, 3
    SPEED = 0.29
    SUPPORT_KNEE_ANGLE = +0.1

    def __init__(self):
        self.state = self.STAY_ON_ONE_LEG
        self.moving_leg = 0
        self.supporting_leg = 1
        self.supporting_knee_angle = self.SUPPORT_KNEE_ANGLE

    def __call__(self, s):
        contact0, contact1 = s[8], s[13]  # noqa: F841 (as in the original)
        moving_s_base = 4 + 5 * self.moving_leg
        supporting_s_base = 4 + 5 * self.supporting_leg
        hip_targ, knee_targ = [None, None], [None, None]
        hip_todo, knee_todo = [0.0, 0.0], [0.0, 0.0]
        if self.state == self.STAY_ON_ONE_LEG:
            hip_targ[self.moving_leg] = 1.1
            knee_targ[self.moving_leg] = -0.6
            self.supporting_knee_angle += 0.03
            if s[2] > self.SPEED:
                self.supporting_knee_angle += 0.03
            self.supporting_knee_angle = min(self.supporting_knee_angle,
                                             self.SUPPORT_KNEE_ANGLE)
            knee_targ[self.supporting_leg] = self.supporting_knee_angle
            if s[supporting_s_base + 0] < 0.10:
                self.state = self.PUT_OTHER_DOWN
        if self.state == self.PUT_OTHER_DOWN:
            hip_targ[self.moving_leg] = +0.1
            knee_targ[self.moving_leg] = self.SUPPORT_KNEE_ANGLE
            knee_targ[self.supporting_leg] = self.supporting_knee_angle
            if s[moving_s_base + 4]:
                self.state = self.PUSH_OFF
                self.supporting_knee_angle = min(s[moving_s_base + 2],
                                                 self.SUPPORT_KNEE_ANGLE)
        if self.state == self.PUSH_OFF:
            knee_targ[self.moving_leg] = self.supporting_knee_angle
            knee_targ[self.supporting_leg] = +1.0
            if s[supporting_s_base + 2] > 0.88 or s[2] > 1.2 * self.SPEED:
                self.state = self.STAY_ON_ONE_LEG
                self.moving_leg = 1 - self.moving_leg
                self.supporting_leg = 1 - self.moving_leg
        if hip_targ[0]:
            hip_todo[0] = 0.9 * (hip_targ[0] - s[4]) - 0.25 * s[5]
        if hip_targ[1]:
            hip_todo[1] = 0.9 * (hip_targ[1] - s[9]) - 0.25 * s[10]
        if knee_targ[0]:
            knee_todo[0] = 4.0 * (knee_targ[0] - s[6]) - 0.25 * s[7]
        if knee_targ[1]:
            knee_todo[1] = 4.0 * (knee_targ[1] - s[11]) - 0.25 * s[12]
        hip_todo[0] -= 0.9 * (0 - s[0]) - 1.5 * s[1]
        hip_todo[1] -= 0.9 * (0 - s[0]) - 1.5 * s[1]
        knee_todo[0] -= 15.0 * s[3]
        knee_todo[1] -= 15.0 * s[3]
        a = np.array([hip_todo[0], knee_todo[0], hip_todo[1], knee_todo[1]])
        return np.clip(0.5 * a, -1.0, 1.0)


def record(seed, policy, hardcore, max_steps):
    kwargs = {"hardcore": True} if hardcore else {}
    env = gym.make("BipedalWalker-v3", **kwargs)  # fresh world per trace
    inner = env.unwrapped
    draws = []
    created = []

    # Record the env RNG calls made inside reset (after super().reset(seed) seeds it).
    cls = type(inner)
    orig_prop = cls.np_random
    cls.np_random = property(lambda self: DrawRecorder(self._np_random, draws),
                             orig_prop.fset)
    world = inner.world
    orig_create = world.CreateStaticBody

    def create_static(*args, **kw):
        fd = kw["fixtures"]
        kind = "edge" if isinstance(fd.shape, Box2D.b2EdgeShape) else "polygon"
        body = orig_create(*args, **kw)
        created.append((kind, list(_last_vertices[kind]), body))
        return body

    world.CreateStaticBody = create_static
    try:
        obs, _ = env.reset(seed=seed)
    finally:
        cls.np_random = orig_prop
        world.CreateStaticBody = orig_create

    terrain_bodies = []
    for kind, vin, body in created:
        f = body.fixtures[0]
        d = {"kind": kind, "vertices_in": vin,
             "vertices": [vec(v) for v in f.shape.vertices]}
        d.update(fixture_dict(f))
        d["groupIndex"] = int(f.filterData.groupIndex)
        terrain_bodies.append(d)
    assert draws[-1][0] == "uniform" and draws[-1][1] == [-5.0, 5.0], draws[-1]
    low = [float(x) for x in env.action_space.low]
    high = [float(x) for x in env.action_space.high]
    trace = {
        "env": "BipedalWalker-v3", "gymnasium": gym.__version__, "box2d": BOX2D_DESC,
        "seed": seed, "policy": policy, "env_kwargs": kwargs,
        "max_steps": max_steps, "time_limit": env.spec.max_episode_steps,
        "action_low": low, "action_high": high,
        "scenario": {
            "hardcore": bool(inner.hardcore),
            "terrain_x": [float(x) for x in inner.terrain_x],
            "terrain_y": [float(y) for y in inner.terrain_y],
            "terrain_bodies": terrain_bodies,
            "hull_force": [float(draws[-1][2]), 0.0],
            "hull_force_wake": True,
            "np_random_draws": draws,
            "dynamic_bodies_after_reset": {
                "hull": dynamic_dict(inner.hull),
                "legs": [dynamic_dict(b) for b in inner.legs],
            },
        },
        "init_obs": [float(x) for x in obs],
        "init_hull": hull_dict(inner.hull),
        "init_legs": [body_row(b) for b in inner.legs],
        "init_joints": joints_rows(inner),
        "init_game_over": bool(inner.game_over),
        "steps": [],
    }

    rng = np.random.default_rng(seed)
    heuristic = Heuristic()
    lo, hi = np.array(low), np.array(high)
    s = obs
    for _ in range(max_steps):
        if policy == "grid25":
            a = lo + rng.integers(0, 25, size=4) * (hi - lo) / 24
        elif policy == "uniform":
            a = rng.uniform(lo, hi)
        else:
            a = heuristic(s)
        a = np.asarray(a, dtype=np.float32).astype(np.float64)
        s, r, terminated, truncated, _ = env.step(a)
        trace["steps"].append({
            "action": [float(x) for x in a],
            "obs": [float(x) for x in s],
            "reward": float(r),
            "terminated": bool(terminated), "truncated": bool(truncated),
            "hull": hull_dict(inner.hull),
            "legs": [body_row(b) for b in inner.legs],
            "joints": joints_rows(inner),
            "game_over": bool(inner.game_over),
        })
        if terminated or truncated:
            break
    trace["n_steps"] = len(trace["steps"])
    env.close()
    return trace


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--seeds", type=int, nargs="+", required=True)
    ap.add_argument("--policies", nargs="+", default=["uniform", "grid25"],
                    choices=["uniform", "grid25", "heuristic"])
    ap.add_argument("--hardcore", action="store_true")
    ap.add_argument("--max-steps", type=int, default=1600)
    args = ap.parse_args()
    if gym.__version__ != GYM_VERSION or Box2D.__version__ != "2.3.10":
        sys.exit(f"need gymnasium {GYM_VERSION} and box2d 2.3.10, have "
                 f"{gym.__version__} and {Box2D.__version__}")
    os.makedirs(args.out, exist_ok=True)
    manifest_path = os.path.join(args.out, "manifest.json")
    manifest = {"gymnasium": GYM_VERSION, "box2d": BOX2D_DESC, "traces": []}
    if os.path.exists(manifest_path):
        with open(manifest_path) as f:
            manifest = json.load(f)
    for seed in args.seeds:
        for policy in args.policies:
            t = record(seed, policy, args.hardcore, args.max_steps)
            name = f"BipedalWalker-v3_seed{seed}_{policy}{'_hardcore' if args.hardcore else ''}.json"
            data = json.dumps(t).encode()
            with open(os.path.join(args.out, name), "wb") as f:
                f.write(data)
            last = t["steps"][-1] if t["steps"] else {}
            entry = {
                "file": name, "env": t["env"], "seed": seed, "policy": policy,
                "env_kwargs": t["env_kwargs"], "n_steps": t["n_steps"],
                "max_steps": t["max_steps"], "terminated": last.get("terminated", False),
                "truncated": last.get("truncated", False),
                "game_over": last.get("game_over", False),
                "return": sum(s["reward"] for s in t["steps"]),
                "n_terrain_polygons": sum(b["kind"] == "polygon"
                                          for b in t["scenario"]["terrain_bodies"]),
                "max_hull_x": max([s["hull"]["position"][0] for s in t["steps"]] or [0.0]),
                "bytes": len(data), "sha256": hashlib.sha256(data).hexdigest(),
            }
            manifest["traces"] = [e for e in manifest["traces"] if e["file"] != name]
            manifest["traces"].append(entry)
            print(f"{name}: {t['n_steps']} steps, return {entry['return']:.3f}, "
                  f"max hull x {entry['max_hull_x']:.2f}", file=sys.stderr)
    manifest["traces"].sort(key=lambda e: e["file"])
    with open(manifest_path, "w") as f:
        json.dump(manifest, f, indent=1)


if __name__ == "__main__":
    main()
