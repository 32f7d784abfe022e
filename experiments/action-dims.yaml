# The paper's thesis across the action space (issue 42): does ABQ's lead over BDQ grow with
# the number of action dimensions? ABQ and BDQ on all thirteen envs of `abq-bench env list`
# (1, 2, 3, 4, 6, 7, 8 and 17 action dimensions, each cut into 25 bins), five seeds each,
# at one step budget for every env, as rl-baselines3-zoo and CleanRL index their runs.
#
#   abq-bench run experiments/action-dims.yaml            # results/action-dims/
#   abq-bench report results/action-dims --plots results/action-dims/plots
#
# The report's "ABQ vs BDQ by action dimensions" table gives each env's normalised gap
# (results/normalization.yaml) and the least-squares slope of those gaps against
# log2(action dimensions), with its interval (docs/statistics.md). HumanoidStandup-v4 has
# no published reference score, so it has no normalised gap and is left out of the slope.
#
# Settings: experiments/paper.yaml's for both agents (the paper's networks and 25 bins,
# BDQ's optimiser, replay and update settings), with two changes that a step budget
# needs, since episodes differ in length from env to env (Reacher 50 steps, Pusher 100,
# Hopper's first episodes about 20):
# - [ours] epsilon decays over the first 10% of the env steps (30000), as the paper's over
#   its first 10% of episodes (200 of 2000);
# - [BDQ] the target network is copied every 1000 env steps (BDQ's own rule; the paper's
#   "every episode" is the same on the 1000-step MuJoCo episodes it ran).
name: action-dims
description: ABQ and BDQ on the thirteen envs by action dimensions (issue 42)
seeds: [0, 1, 2, 3, 4]
train_steps: 300000           # [ours] one budget for every env
test_episodes: 100            # [paper] Sec. 4, greedy, no updates

shared:
  branching: &branching
    bins: 25                  # [paper]
    trunk: [256, 128]         # [paper]
    value_hidden: 64          # [paper]
    branch_hidden: 64         # [paper]
    lr: 1.0e-4                # [BDQ]
    adam_eps: 1.0e-8          # [BDQ]
    gamma: 0.99               # [BDQ]
    batch_size: 64            # [BDQ]
    buffer_size: 1000000      # [BDQ]
    learning_starts: 1000     # [BDQ]
    train_every: 1            # [BDQ]
    target_mode: independent  # [paper] Eq. 7, for both (as experiments/paper.yaml)
    loss: squared_error       # [BDQ]
    grad_clip_norm: 10.0      # [BDQ]
    scale_trunk_grad: true    # [BDQ]
    exploration: {kind: epsilon_greedy, start: 1.0, end: 0.05, decay_steps: 30000}
    target_update: {every: 1000, unit: steps}

algorithms:
  abq: {<<: *branching, kind: abq}
  bdq: {<<: *branching, kind: bdq}

envs:
  - id: Pendulum-v1
  - id: InvertedPendulum-v4
  - id: InvertedDoublePendulum-v4
  - id: Reacher-v4
  - id: Swimmer-v4
  - id: Hopper-v4
  - id: BipedalWalker-v3
  - id: HalfCheetah-v4
  - id: Walker2d-v4
  - id: Pusher-v4
  - id: Ant-v4
  - id: Humanoid-v4
  - id: HumanoidStandup-v4
