# About two minutes on two cores: the shape of the paper's sweep (all four algorithms,
# the 25-bin branching agents, greedy test episodes after training) on Pendulum-v1,
# BipedalWalker-v3 and HalfCheetah-v4, with short training. Its numbers are a smoke test,
# not results: use experiments/paper.yaml for those.
name: quick
description: smoke-test sweep, same shape as paper.yaml
seeds: [0]
train_episodes: 40
test_episodes: 5

# Shared by ABQ and BDQ: the paper's network (trunk 256-128, value 64, branch heads 64),
# 25 bins, epsilon-greedy and a hard target copy every episode. Faster schedule than the
# paper so that 40 short episodes show learning.
shared:
  branching: &branching
    bins: 25
    trunk: [256, 128]
    value_hidden: 64
    branch_hidden: 64
    lr: 1.0e-3
    gamma: 0.99
    batch_size: 64
    buffer_size: 100000
    learning_starts: 1000
    target_mode: mean
    exploration: {kind: epsilon_greedy, start: 1.0, end: 0.05, decay_episodes: 20}
    target_update: {every: 1, unit: episodes}

  actor_critic: &actor_critic
    actor_hidden: [256, 128]
    critic_hidden: [256, 128]
    batch_size: 64
    buffer_size: 100000
    start_steps: 1000

algorithms:
  abq: {<<: *branching, kind: abq}
  bdq: {<<: *branching, kind: bdq}
  ddpg: {<<: *actor_critic, kind: ddpg}
  td3: {<<: *actor_critic, kind: td3}

envs:
  - id: Pendulum-v1
  - id: BipedalWalker-v3
    train_episodes: 30
    test_episodes: 3
  - id: HalfCheetah-v4
    train_episodes: 10
    test_episodes: 2
