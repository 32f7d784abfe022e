#!/usr/bin/env python3
"""The updates `abq-bench bench agent` times, written in JAX, for a same-sitting comparison.

Not a dependency of abq-bench: a reference to run beside `bench agent` and
`tools/reference/bench_torch.py` (issue 19), in the style of CleanRL's `*_jax.py` scripts: pure
functions over pytrees of parameters and optimiser state, and the whole update (sampling
the minibatch, forward, loss, gradient, clipping, Adam, target updates) one function under
`jax.jit`. Adam is written out below (PyTorch's algebra), so no optax. Tested with

    python3 -m venv target/jax-venv     # target/ is gitignored
    target/jax-venv/bin/pip install "jax[cpu]==0.10.2"
    # pulls jaxlib 0.10.2, ml_dtypes 0.7.0, numpy 2.4.6, opt_einsum 3.4.0, scipy 1.17.1

on Python 3.11. One thread, like abq-bench's jobs: before jax is imported this sets
JAX_PLATFORMS=cpu and XLA_FLAGS="--xla_cpu_multi_thread_eigen=false
intra_op_parallelism_threads=1" (Eigen's matmuls and convolutions on the calling thread;
the second token is TensorFlow's spelling, which this XLA ignores, kept so that the usual
recipe is visibly applied), any XLA_FLAGS already set appended after them (so they win),
and OMP/OpenBLAS/MKL to 1 thread for numpy, and pins the process to one CPU (the flags
alone left jaxlib 0.10.2 on two cores); after the import it turns off
`jax_cpu_enable_async_dispatch`, so that each update runs inline in the Python thread
instead of overlapping the next one's dispatch on a second core. Per (agent, shape):
updates/s (best of --reps, the first 20 updates, compilation included, not timed) next to
a 1024^3 SGEMM (`jnp.dot`, best of 5) timed in the same process, so that ratios, not
times, are compared.

Same math as bench_torch.py (see its docstring): the branching net (trunk obs -> 256 ->
128, the fused value/branch hidden layer of 64 each, the value output and one 64 -> 25
output per branch as one batched product), Double-Q target per branch (ABQ) or its mean
over branches (BDQ), squared error averaged over branches and batch, the trunk's gradient
scaled by 1/(n+1) (a custom VJP in place of torch's hook), each variable's gradient
clipped to norm 10 (torch's clip_grad_norm_ formula), Adam at 1e-4, batch 64, no target
update (bench_torch's and abq-bench's branching updates leave it to the episode loop).
DDPG/TD3: Fujimoto's 256-256 nets, batch 256, Adam 3e-4, Polyak 0.005, TD3 with twin
critics, target smoothing (0.2, clip 0.5) and the actor and target updates every 2nd
update, chosen inside the jitted step by `jax.lax.cond` on an update counter. DecQN
(src/agent/decqn.rs; bench_torch.py has the same): obs -> 512 -> 512 -> dims x 2 (ReLU),
Q = mean over dimensions of the taken bins' utilities, Double-Q 3-step target
(R + gamma^3 mean_d Q-_d(s', argmax_b Q_d(s', b)), no bootstrap after termination), Huber,
batch 256 drawn in proportion to stored priorities with importance weights
(p_min / p_i)^0.2, |td|^0.6 as the new priorities, global-norm clip 40, Adam 1e-4 and a
hard target copy after every 100th update (`jax.lax.cond`), from the first.

    target/jax-venv/bin/python tools/reference/bench_jax.py [--updates 300] [--reps 3] [--json]
"""

import os

# One thread on the CPU: XLA reads these when jax loads its backend, so before the import.
ONE_THREAD_XLA = "--xla_cpu_multi_thread_eigen=false intra_op_parallelism_threads=1"
os.environ["JAX_PLATFORMS"] = "cpu"
os.environ["XLA_FLAGS"] = f"{ONE_THREAD_XLA} {os.environ.get('XLA_FLAGS', '')}".strip()
for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[var] = "1"
# The flags above are not enough on jaxlib 0.10.2: measured on a 2-core AMD EPYC (Zen 3,
# 2026-12-18) its 1024^3 dot reached 173 GFLOP/s (two cores' worth; user time 1.6x wall
# time) with them, and 78-88 GFLOP/s, the same as OpenBLAS on one core, once pinned.
# So the process pins itself to one CPU, which binds every thread XLA starts.
os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})

import argparse  # noqa: E402
import json  # noqa: E402
import time  # noqa: E402
from functools import partial  # noqa: E402

import jax  # noqa: E402
import jax.numpy as jnp  # noqa: E402
import jaxlib  # noqa: E402
import numpy as np  # noqa: E402

# Run each computation inline on the calling thread (torch's and abq-bench's behaviour).
jax.config.update("jax_cpu_enable_async_dispatch", False)

SHAPES = {"HalfCheetah": (17, 6), "Humanoid": (376, 17)}
AGENTS = ("abq", "bdq", "ddpg", "td3", "decqn")


def sgemm_gflops(n=1024, reps=5):
    rng = np.random.default_rng(0)
    a = jnp.asarray(rng.standard_normal((n, n), dtype=np.float32))
    b = jnp.asarray(rng.standard_normal((n, n), dtype=np.float32))
    dot = jax.jit(jnp.dot)
    dot(a, b).block_until_ready()
    best = float("inf")
    for _ in range(reps):
        t = time.perf_counter()
        dot(a, b).block_until_ready()
        best = min(best, time.perf_counter() - t)
    return 2 * n**3 / best / 1e9


# ---- Building blocks: layers, Adam, clipping, gradient scaling ------------------------


def linear_init(rng, i, o):
    """torch.nn.Linear's default: weight and bias U(-1/sqrt(i), 1/sqrt(i)); w is in x out."""
    k = 1.0 / np.sqrt(i)
    return {
        "w": rng.uniform(-k, k, (i, o)).astype(np.float32),
        "b": rng.uniform(-k, k, o).astype(np.float32),
    }


def dense(p, x):
    return x @ p["w"] + p["b"]


def to_device(tree):
    return jax.tree.map(jnp.asarray, tree)


def adam_init(params):
    # Distinct buffers for m and v (the update donates them).
    m, v = (jax.tree.map(jnp.zeros_like, params) for _ in range(2))
    return {"m": m, "v": v, "t": jnp.zeros((), jnp.int32)}


def adam_step(params, grads, opt, lr, b1=0.9, b2=0.999, eps=1e-8):
    """PyTorch's Adam: bias corrections folded into the step size and epsilon."""
    t = opt["t"] + 1
    m = jax.tree.map(lambda m, g: b1 * m + (1 - b1) * g, opt["m"], grads)
    v = jax.tree.map(lambda v, g: b2 * v + (1 - b2) * g * g, opt["v"], grads)
    tf = t.astype(jnp.float32)
    step = lr / (1 - b1**tf)
    bc2_sqrt = jnp.sqrt(1 - b2**tf)
    params = jax.tree.map(
        lambda p, m, v: p - step * m / (jnp.sqrt(v) / bc2_sqrt + eps), params, m, v
    )
    return params, {"m": m, "v": v, "t": t}


def clip_each(grads, max_norm):
    """torch.nn.utils.clip_grad_norm_ on each variable alone: g * min(c / (|g| + 1e-6), 1)."""

    def clip(g):
        norm = jnp.sqrt(jnp.sum(g * g))
        return g * jnp.minimum(max_norm / (norm + 1e-6), 1.0)

    return jax.tree.map(clip, grads)


def clip_global(grads, max_norm):
    """TensorFlow's clip_by_global_norm (abq-bench's global_clip_norm): c / max(|g|, c)."""
    norm = jnp.sqrt(sum(jnp.sum(g * g) for g in jax.tree.leaves(grads)))
    scale = max_norm / jnp.maximum(norm, max_norm)
    return jax.tree.map(lambda g: g * scale, grads)


@partial(jax.custom_vjp, nondiff_argnums=(1,))
def scale_grad(x, scale):
    """The identity whose gradient is multiplied by `scale` (torch's register_hook)."""
    return x


def _scale_grad_fwd(x, scale):
    return x, None


def _scale_grad_bwd(scale, _, g):
    return (g * scale,)


scale_grad.defvjp(_scale_grad_fwd, _scale_grad_bwd)


def pick(q, idx):
    """q[b, d, idx[b, d]]: batch x dims x bins -> batch x dims (torch's gather on dim 2)."""
    return jnp.take_along_axis(q, idx[..., None], axis=2)[..., 0]


# ---- ABQ / BDQ ------------------------------------------------------------------------


def branching_init(rng, obs, n, bins=25, trunk=(256, 128), hidden=64):
    w = rng.standard_normal((n, hidden, bins)) * (1.0 / hidden) ** 0.5
    return {
        "l1": linear_init(rng, obs, trunk[0]),
        "l2": linear_init(rng, trunk[0], trunk[1]),
        "heads_hidden": linear_init(rng, trunk[1], hidden * (1 + n)),
        "value": linear_init(rng, hidden, 1),
        "w": w.astype(np.float32),
        "b": np.zeros((n, 1, bins), np.float32),
    }


def branching_q(p, s, abq, scale_trunk=False):
    """Q values, batch x n x bins: V + A_d - mean_a A_d (BDQ) or - max_d mean_a A_d (ABQ)."""
    n, hidden, _ = p["w"].shape
    x = jax.nn.relu(dense(p["l2"], jax.nn.relu(dense(p["l1"], s))))
    if scale_trunk:
        x = scale_grad(x, 1.0 / (n + 1))
    h = jax.nn.relu(dense(p["heads_hidden"], x))
    v = dense(p["value"], h[:, :hidden])  # batch x 1
    hb = h[:, hidden:].reshape(-1, n, hidden)
    # One batched product over branches (torch.baddbmm), batch x n x bins.
    adv = jnp.einsum("bnh,nhk->bnk", hb, p["w"]) + p["b"][:, 0, :]
    means = adv.mean(axis=2, keepdims=True)
    base = means.max(axis=1, keepdims=True) if abq else means
    return v[:, :, None] + adv - base


def branching_loss(p, s, a, y, abq):
    q = pick(branching_q(p, s, abq, scale_trunk=True), a)  # batch x n
    return jnp.mean((q - y) ** 2)


def branching_target(p, tp, s2, r, d, kind):
    """Double-Q: the online net picks each branch's bin at s', the target net values it."""
    abq = kind == "abq"
    best = jnp.argmax(branching_q(p, s2, abq), axis=2)
    q_next = pick(branching_q(tp, s2, abq), best)  # batch x n
    if kind == "bdq":
        q_next = q_next.mean(axis=1, keepdims=True)
    return r[:, None] + 0.99 * (1 - d[:, None]) * q_next


def branching_update(kind, obs, n, rng, batch=64, size=5000):
    params = branching_init(rng, obs, n)
    state = to_device(
        {
            "params": params,
            "target": jax.tree.map(np.copy, params),
            "opt": adam_init(params),
            "key": jax.random.key(int(rng.integers(2**31))),
        }
    )
    data = to_device(
        {
            "s": rng.standard_normal((size, obs), dtype=np.float32),
            "s2": rng.standard_normal((size, obs), dtype=np.float32),
            "a": rng.integers(0, 25, (size, n), dtype=np.int32),
            "r": rng.uniform(-1, 1, size).astype(np.float32),
            "d": (np.arange(size) % 100 == 99).astype(np.float32),
        }
    )

    @partial(jax.jit, donate_argnums=0)
    def step(state, data):
        key, k = jax.random.split(state["key"])
        i = jax.random.randint(k, (batch,), 0, size)
        s, s2, a, r, d = (data[x][i] for x in ("s", "s2", "a", "r", "d"))
        p = state["params"]
        y = branching_target(p, state["target"], s2, r, d, kind)
        loss, g = jax.value_and_grad(branching_loss)(p, s, a, y, kind == "abq")
        p, opt = adam_step(p, clip_each(g, 10.0), state["opt"], 1e-4)
        return dict(state, params=p, opt=opt, key=key), loss

    return step, state, data


# ---- DDPG / TD3 -----------------------------------------------------------------------


def mlp_init(rng, i, o, hidden=(256, 256)):
    sizes = (i, *hidden, o)
    return [linear_init(rng, a, b) for a, b in zip(sizes[:-1], sizes[1:])]


def mlp(layers, x, out=None):
    for layer in layers[:-1]:
        x = jax.nn.relu(dense(layer, x))
    x = dense(layers[-1], x)
    return out(x) if out else x


def actor_critic_update(kind, obs, act, rng, batch=256, size=5000):
    twin = kind == "td3"
    actor = mlp_init(rng, obs, act)
    critics = [mlp_init(rng, obs + act, 1) for _ in range(2 if twin else 1)]
    copy = partial(jax.tree.map, np.copy)
    state = to_device(
        {
            "actor": actor,
            "actor_t": copy(actor),
            "critics": critics,
            "critics_t": copy(critics),
            # One Adam over both critics, like bench_torch's opt_c.
            "opt_a": adam_init(actor),
            "opt_c": adam_init(critics),
            "count": np.zeros((), np.int32),
            "key": jax.random.key(int(rng.integers(2**31))),
        }
    )
    data = to_device(
        {
            "s": rng.standard_normal((size, obs), dtype=np.float32),
            "s2": rng.standard_normal((size, obs), dtype=np.float32),
            "a": rng.uniform(-1, 1, (size, act)).astype(np.float32),
            "r": rng.uniform(-1, 1, size).astype(np.float32),
            "d": (np.arange(size) % 100 == 99).astype(np.float32),
        }
    )

    def critic_loss(critics, x, y):
        return sum(jnp.mean((mlp(c, x) - y) ** 2) for c in critics)

    def actor_loss(actor, critic, s):
        return -jnp.mean(mlp(critic, jnp.concatenate([s, mlp(actor, s, jnp.tanh)], 1)))

    def polyak(net, tgt):
        return jax.tree.map(lambda p, q: 0.995 * q + 0.005 * p, net, tgt)

    def actor_and_targets(st, s):
        """The actor step (on the critic just updated), then every target's Polyak step."""
        g = jax.grad(actor_loss)(st["actor"], st["critics"][0], s)
        actor, opt_a = adam_step(st["actor"], g, st["opt_a"], 3e-4)
        return dict(
            st,
            actor=actor,
            opt_a=opt_a,
            actor_t=polyak(actor, st["actor_t"]),
            critics_t=polyak(st["critics"], st["critics_t"]),
        )

    @partial(jax.jit, donate_argnums=0)
    def step(state, data):
        key, k_idx, k_noise = jax.random.split(state["key"], 3)
        i = jax.random.randint(k_idx, (batch,), 0, size)
        s, s2, a, r, d = (data[x][i] for x in ("s", "s2", "a", "r", "d"))
        a2 = mlp(state["actor_t"], s2, jnp.tanh)
        if twin:
            noise = jnp.clip(jax.random.normal(k_noise, a2.shape) * 0.2, -0.5, 0.5)
            a2 = jnp.clip(a2 + noise, -1, 1)
        x2 = jnp.concatenate([s2, a2], 1)
        q2 = [mlp(t, x2) for t in state["critics_t"]]
        q2 = jnp.minimum(*q2) if twin else q2[0]
        y = r[:, None] + 0.99 * (1 - d[:, None]) * q2
        x = jnp.concatenate([s, a], 1)
        loss, g = jax.value_and_grad(critic_loss)(state["critics"], x, y)
        critics, opt_c = adam_step(state["critics"], g, state["opt_c"], 3e-4)
        count = state["count"] + 1
        st = dict(state, critics=critics, opt_c=opt_c, count=count, key=key)
        if twin:
            # Delayed policy update inside the jitted step: both branches are compiled,
            # one runs (XLA's conditional on the CPU).
            st = jax.lax.cond(count % 2 == 0, actor_and_targets, lambda st, s: st, st, s)
        else:
            st = actor_and_targets(st, s)
        return st, loss

    return step, state, data


# ---- DecQN ----------------------------------------------------------------------------


def decqn_q(layers, s, dims):
    """Utilities, batch x dims x bins (the output layer is row-major by dimension)."""
    return mlp(layers, s).reshape(s.shape[0], dims, -1)


def huber(e):
    return jnp.where(jnp.abs(e) <= 1.0, 0.5 * e * e, jnp.abs(e) - 0.5)


def decqn_update(obs, dims, rng, bins=2, batch=256, size=5000, n_step=3):
    online = mlp_init(rng, obs, dims * bins, hidden=(512, 512))
    state = to_device(
        {
            "online": online,
            "target": jax.tree.map(np.copy, online),
            "opt": adam_init(online),
            # New transitions enter at priority 1.
            "priority": np.ones(size, np.float32),
            "count": np.zeros((), np.int32),
            "key": jax.random.key(int(rng.integers(2**31))),
        }
    )
    terminated = np.arange(size) % 100 == 99
    data = to_device(
        {
            "s": rng.standard_normal((size, obs), dtype=np.float32),
            "s2": rng.standard_normal((size, obs), dtype=np.float32),
            "a": rng.integers(0, bins, (size, dims), dtype=np.int32),
            "r": rng.uniform(-1, 1, size).astype(np.float32),
            # gamma^k, 0 after termination.
            "disc": np.where(terminated, 0.0, 0.99**n_step).astype(np.float32),
        }
    )

    def loss_fn(p, s, a, y, w):
        q = pick(decqn_q(p, s, dims), a).mean(axis=1)
        td = y - q
        return jnp.mean(w * huber(td)), td

    @partial(jax.jit, donate_argnums=0)
    def step(state, data):
        key, k = jax.random.split(state["key"])
        # Proportional sampling (abq-bench's sum tree) as an inverse CDF.
        prio = state["priority"]
        cdf = jnp.cumsum(prio)
        u = jax.random.uniform(k, (batch,)) * cdf[-1]
        i = jnp.minimum(jnp.searchsorted(cdf, u, side="right"), size - 1)
        s, s2, a, r, disc = (data[x][i] for x in ("s", "s2", "a", "r", "disc"))
        p_i = prio[i]
        p_min = p_i.min()
        w = jnp.where((p_i > 0) & (p_min > 0), (p_min / p_i) ** 0.2, 1.0)
        # Double Q per dimension, then the mean over dimensions.
        p, tp = state["online"], state["target"]
        best = jnp.argmax(decqn_q(p, s2, dims), axis=2)
        y = r + disc * pick(decqn_q(tp, s2, dims), best).mean(axis=1)
        (loss, td), g = jax.value_and_grad(loss_fn, has_aux=True)(p, s, a, y, w)
        p, opt = adam_step(p, clip_global(g, 40.0), state["opt"], 1e-4)
        prio = prio.at[i].set(jnp.abs(td) ** 0.6)
        # Hard copy after the updates whose count (from 0) is a multiple of 100.
        tp = jax.lax.cond(state["count"] % 100 == 0, lambda: p, lambda: tp)
        st = dict(state, online=p, target=tp, opt=opt, priority=prio, key=key)
        return dict(st, count=state["count"] + 1), loss

    return step, state, data


# ---- Timing ---------------------------------------------------------------------------


def time_updates(step, state, data, updates, reps, warmup=20):
    """Seconds per update of each rep; the warm-up (and so the compilation) is not timed."""
    for _ in range(warmup):
        state, loss = step(state, data)
    jax.block_until_ready((state, loss))
    times = []
    for _ in range(reps):
        t = time.perf_counter()
        for _ in range(updates):
            state, loss = step(state, data)
        jax.block_until_ready((state, loss))
        times.append((time.perf_counter() - t) / updates)
    if not np.isfinite(float(loss)):
        raise FloatingPointError(f"non-finite loss {float(loss)}")
    return times


def make_update(kind, obs, act, rng):
    if kind in ("abq", "bdq"):
        return branching_update(kind, obs, act, rng)
    if kind == "decqn":
        return decqn_update(obs, act, rng)
    return actor_critic_update(kind, obs, act, rng)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--updates", type=int, default=300)
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    rng = np.random.default_rng(1)
    rows = []
    for shape, (obs, act) in SHAPES.items():
        for kind in AGENTS:
            gemm = sgemm_gflops()
            step, state, data = make_update(kind, obs, act, rng)
            times = time_updates(step, state, data, args.updates, args.reps)
            rows.append(
                {
                    "agent": kind,
                    "shape": shape,
                    "updates_per_s": 1 / min(times),
                    "ms_per_update_reps": [t * 1e3 for t in times],
                    "large_gemm_gflops_here": gemm,
                }
            )
    info = {
        "jax": jax.__version__,
        "jaxlib": jaxlib.__version__,
        "threads": 1,
        "cpus": sorted(os.sched_getaffinity(0)),
        "devices": [str(d) for d in jax.devices()],
        "xla_flags": os.environ["XLA_FLAGS"],
        "async_dispatch": jax.config.read("jax_cpu_enable_async_dispatch"),
    }
    if args.json:
        print(json.dumps({"jax": info, "entries": rows}, indent=2))
        return
    print(f"JAX {info['jax']} (jaxlib {info['jaxlib']}, CPU), {info['threads']} thread")
    print("| agent | shape | updates/s | ms/update (reps) | 1024^3 SGEMM GFLOP/s here |")
    print("|---|---|---:|---|---:|")
    for r in rows:
        reps = ", ".join(f"{t:.3f}" for t in r["ms_per_update_reps"])
        print(
            f"| {r['agent']} | {r['shape']} | {r['updates_per_s']:.0f} | {reps} "
            f"| {r['large_gemm_gflops_here']:.1f} |"
        )


if __name__ == "__main__":
    main()
