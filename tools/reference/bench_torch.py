#!/usr/bin/env python3
"""The updates `abq-bench bench agent` times, written in PyTorch, for a same-sitting comparison.

Not a dependency of abq-bench: a reference to run beside `bench agent` (issue 10). Needs
torch (`pip install torch==2.15.0`; PyPI's x86_64 wheels pull the CUDA libraries even for
CPU use). One thread, like abq-bench's jobs. Per (agent, shape): updates/s (best of --reps)
next to a 1024^3 SGEMM timed in the same process, so that ratios, not times, are compared.

Same math as abq-bench (src/agent): the branching net is the trunk obs -> 256 -> 128, one
fused ReLU layer holding the value hidden layer and every branch's (64 each), the value
output and one 64 -> 25 output per branch (as one batched matmul: "fused net"); Double-Q
target (per branch for ABQ, the mean over branches for BDQ), squared error averaged over
branches and batch, the trunk's gradient scaled by 1/(n+1), each variable's gradient
clipped to norm 10, Adam (fused). DDPG/TD3 are Fujimoto's: 256-256 nets, batch 256, Polyak
0.005; TD3 with twin critics, target smoothing (0.2, clip 0.5) and an actor every 2 updates.
DecQN (src/agent/decqn.rs, as bench_jax.py): obs -> 512 -> 512 -> dims x 2 (ReLU), Q = the
mean over dimensions of the taken bins' utilities, Double-Q 3-step target, Huber, batch 256
drawn in proportion to stored priorities (exponent 0.6) with importance weights (0.2),
gradient clipped to global norm 40, Adam 1e-4, a hard target copy every 100 updates.

    python3 tools/reference/bench_torch.py [--updates 300] [--reps 3] [--json]
"""
import argparse
import json
import time

import torch
import torch.nn as nn
import torch.nn.functional as F

SHAPES = {"HalfCheetah": (17, 6), "Humanoid": (376, 17)}


def sgemm_gflops(n=1024, reps=5):
    a, b = torch.randn(n, n), torch.randn(n, n)
    a @ b
    best = float("inf")
    for _ in range(reps):
        t = time.perf_counter()
        a @ b
        best = min(best, time.perf_counter() - t)
    return 2 * n**3 / best / 1e9


class Branching(nn.Module):
    def __init__(self, obs, n, bins=25, trunk=(256, 128), hidden=64, abq=True):
        super().__init__()
        self.n, self.bins, self.hidden, self.abq = n, bins, hidden, abq
        self.l1, self.l2 = nn.Linear(obs, trunk[0]), nn.Linear(trunk[0], trunk[1])
        self.heads_hidden = nn.Linear(trunk[1], hidden * (1 + n))
        self.value = nn.Linear(hidden, 1)
        self.w = nn.Parameter(torch.randn(n, hidden, bins) * (1.0 / hidden) ** 0.5)
        self.b = nn.Parameter(torch.zeros(n, 1, bins))

    def forward(self, s, scale_trunk=False):
        x = F.relu(self.l2(F.relu(self.l1(s))))
        if scale_trunk and x.requires_grad:
            x.register_hook(lambda g: g / (self.n + 1))
        h = F.relu(self.heads_hidden(x))
        v = self.value(h[:, : self.hidden])
        hb = h[:, self.hidden :].reshape(-1, self.n, self.hidden).transpose(0, 1)
        adv = torch.baddbmm(self.b, hb, self.w).transpose(0, 1)  # batch x n x bins
        means = adv.mean(dim=2, keepdim=True)
        if self.abq:
            base = means.max(dim=1, keepdim=True).values  # B = max_d mean_a A_d
        else:
            base = means
        return v.unsqueeze(2) + adv - base


def branching_update(kind, obs, n, batch=64, size=5000):
    net = Branching(obs, n, abq=kind == "abq")
    target = Branching(obs, n, abq=kind == "abq")
    target.load_state_dict(net.state_dict())
    opt = torch.optim.Adam(net.parameters(), lr=1e-4, fused=True)
    s, s2 = torch.randn(size, obs), torch.randn(size, obs)
    a = torch.randint(0, 25, (size, n))
    r, d = torch.rand(size) * 2 - 1, (torch.arange(size) % 100 == 99).float()

    def step():
        i = torch.randint(0, size, (batch,))
        with torch.no_grad():
            best = net(s2[i]).argmax(dim=2, keepdim=True)
            q_next = target(s2[i]).gather(2, best).squeeze(2)  # batch x n
            if kind == "bdq":
                q_next = q_next.mean(dim=1, keepdim=True)
            y = r[i, None] + 0.99 * (1 - d[i, None]) * q_next
        q = net(s[i], scale_trunk=True).gather(2, a[i].unsqueeze(2)).squeeze(2)
        loss = ((q - y) ** 2).mean()
        opt.zero_grad(set_to_none=False)
        loss.backward()
        for p in net.parameters():
            torch.nn.utils.clip_grad_norm_(p, 10.0)
        opt.step()

    return step


def mlp(i, o, hidden=(256, 256), out=None):
    layers, w = [], i
    for h in hidden:
        layers += [nn.Linear(w, h), nn.ReLU()]
        w = h
    layers.append(nn.Linear(w, o))
    if out:
        layers.append(out)
    return nn.Sequential(*layers)


def actor_critic_update(kind, obs, act, batch=256, size=5000):
    twin = kind == "td3"
    actor, actor_t = mlp(obs, act, out=nn.Tanh()), mlp(obs, act, out=nn.Tanh())
    critics = [mlp(obs + act, 1) for _ in range(2 if twin else 1)]
    critics_t = [mlp(obs + act, 1) for _ in critics]
    actor_t.load_state_dict(actor.state_dict())
    for c, t in zip(critics, critics_t):
        t.load_state_dict(c.state_dict())
    opt_a = torch.optim.Adam(actor.parameters(), lr=3e-4, fused=True)
    opt_c = torch.optim.Adam([p for c in critics for p in c.parameters()], lr=3e-4, fused=True)
    s, s2 = torch.randn(size, obs), torch.randn(size, obs)
    a = torch.rand(size, act) * 2 - 1
    r, d = torch.rand(size) * 2 - 1, (torch.arange(size) % 100 == 99).float()
    count = [0]

    def step():
        i = torch.randint(0, size, (batch,))
        with torch.no_grad():
            a2 = actor_t(s2[i])
            if twin:
                a2 = (a2 + (torch.randn_like(a2) * 0.2).clamp(-0.5, 0.5)).clamp(-1, 1)
            x2 = torch.cat([s2[i], a2], 1)
            q2 = torch.min(*[t(x2) for t in critics_t]) if twin else critics_t[0](x2)
            y = r[i, None] + 0.99 * (1 - d[i, None]) * q2
        x = torch.cat([s[i], a[i]], 1)
        loss = sum(F.mse_loss(c(x), y) for c in critics)
        opt_c.zero_grad(set_to_none=False)
        loss.backward()
        opt_c.step()
        count[0] += 1
        if not twin or count[0] % 2 == 0:
            pa = -critics[0](torch.cat([s[i], actor(s[i])], 1)).mean()
            opt_a.zero_grad(set_to_none=False)
            pa.backward()
            opt_a.step()
            with torch.no_grad():
                for net, tgt in [(actor, actor_t)] + list(zip(critics, critics_t)):
                    for p, q in zip(net.parameters(), tgt.parameters()):
                        q.mul_(0.995).add_(p, alpha=0.005)

    return step


def decqn_update(obs, dims, bins=2, batch=256, size=5000, n_step=3):
    online = mlp(obs, dims * bins, hidden=(512, 512))
    target = mlp(obs, dims * bins, hidden=(512, 512))
    target.load_state_dict(online.state_dict())
    opt = torch.optim.Adam(online.parameters(), lr=1e-4, fused=True)
    s, s2 = torch.randn(size, obs), torch.randn(size, obs)
    a = torch.randint(0, bins, (size, dims))
    r = torch.rand(size) * 2 - 1
    # gamma^k, 0 after termination.
    disc = torch.where(torch.arange(size) % 100 == 99, 0.0, 0.99**n_step)
    # New transitions enter at priority 1.
    prio = torch.ones(size)
    count = [0]

    def q(net, x):
        return net(x).view(x.shape[0], dims, bins)

    def step():
        # Proportional sampling (abq-bench's sum tree) as an inverse CDF.
        cdf = torch.cumsum(prio, 0)
        u = torch.rand(batch) * cdf[-1]
        i = torch.searchsorted(cdf, u, right=True).clamp_(max=size - 1)
        p_i = prio[i]
        w = (p_i.min() / p_i) ** 0.2
        with torch.no_grad():
            best = q(online, s2[i]).argmax(2, keepdim=True)
            y = r[i] + disc[i] * q(target, s2[i]).gather(2, best).squeeze(2).mean(1)
        qa = q(online, s[i]).gather(2, a[i, :, None]).squeeze(2).mean(1)
        td = y - qa
        loss = (w * F.huber_loss(qa, y, reduction="none", delta=1.0)).mean()
        opt.zero_grad(set_to_none=False)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(online.parameters(), 40.0)
        opt.step()
        prio[i] = td.detach().abs() ** 0.6
        # Hard copy after the updates whose count (from 0) is a multiple of 100.
        if count[0] % 100 == 0:
            target.load_state_dict(online.state_dict())
        count[0] += 1

    return step


def time_updates(step, updates, reps, warmup=20):
    for _ in range(warmup):
        step()
    times = []
    for _ in range(reps):
        t = time.perf_counter()
        for _ in range(updates):
            step()
        times.append((time.perf_counter() - t) / updates)
    return times


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--updates", type=int, default=300)
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    torch.set_num_threads(1)
    torch.manual_seed(1)
    rows = []
    for shape, (obs, act) in SHAPES.items():
        for kind in ("abq", "bdq", "ddpg", "td3", "decqn"):
            gemm = sgemm_gflops()
            if kind in ("abq", "bdq"):
                step = branching_update(kind, obs, act)
            elif kind == "decqn":
                step = decqn_update(obs, act)
            else:
                step = actor_critic_update(kind, obs, act)
            times = time_updates(step, args.updates, args.reps)
            rows.append(
                {
                    "agent": kind,
                    "shape": shape,
                    "updates_per_s": 1 / min(times),
                    "ms_per_update_reps": [t * 1e3 for t in times],
                    "large_gemm_gflops_here": gemm,
                }
            )
    info = {"torch": torch.__version__, "threads": torch.get_num_threads(),
            "config": torch.__config__.show().splitlines()[:12]}
    if args.json:
        print(json.dumps({"torch": info, "entries": rows}, indent=2))
        return
    print(f"PyTorch {info['torch']}, {info['threads']} thread")
    print("| agent | shape | updates/s | ms/update (reps) | 1024^3 SGEMM GFLOP/s here |")
    print("|---|---|---:|---|---:|")
    for r in rows:
        reps = ", ".join(f"{t:.3f}" for t in r["ms_per_update_reps"])
        print(f"| {r['agent']} | {r['shape']} | {r['updates_per_s']:.0f} | {reps} | {r['large_gemm_gflops_here']:.1f} |")


if __name__ == "__main__":
    main()
