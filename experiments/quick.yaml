# The quick sweep (scripts/quickstart.sh): every algorithm learning on Pendulum-v1 and
# HalfCheetah-v4 in a few minutes on two cores, with enough seeds for intervals. Not the
# paper's protocol (use experiments/paper.yaml for that): smaller networks and short,
# fast schedules, chosen so that a first run shows agents learning.
# tests/learning.rs (`quick_sweep_learns`, ignored by default) checks that it does: on
# Pendulum every seed of every agent reaches a greedy test mean >= -400 (random: about
# -1200); on HalfCheetah every seed of ABQ and BDQ beats the random policy by >= 200.
# The numbers it produced here are in the comment at the end of this file.
name: quick
description: every agent learning Pendulum-v1 and HalfCheetah-v4 in minutes
# Three seeds: the fewest for which a bootstrap interval and an IQM over seeds mean
# something, and what the learning checks use.
seeds: [0, 1, 2]
# Pendulum: 100 episodes = 20k env steps, where DDPG/TD3 reach the SB3-zoo result
# (-152 at 20k steps) and the branching agents converge (learning-pendulum.yaml).
train_episodes: 100
# Greedy test episodes per seed: 20 on Pendulum (200 steps each, cheap); enough for a
# per-seed mean and for the seeds x episodes bootstrap.
test_episodes: 20

shared:
  # ABQ and BDQ share every value (the paper: identical structures and hyperparameters).
  branching: &branching
    bins: 25                    # the paper's discretisation
    # 64-64 trunk, 32-unit value and branch heads: cheaper per update than the paper's
    # 256-128/64/64 and still learns both envs here (experiments/ci.yaml uses the same
    # sizes); DDPG/TD3 get the same hidden sizes below (the paper: similar sizes).
    trunk: [64, 64]
    value_hidden: 32
    branch_hidden: 32
    lr: 1.0e-3                  # 10x BDQ's 1e-4: the run is ~100x shorter than the paper's
    gamma: 0.99                 # BDQ's reference value
    batch_size: 64              # BDQ's reference value
    buffer_size: 100000         # holds the whole run (at most 40k transitions)
    learning_starts: 1000       # BDQ's reference value
    target_mode: mean           # BDQ's shared mean-over-branches TD target
    # Epsilon from 1 to 0.05 over the first 20 episodes, then mostly greedy: the short
    # run needs most of its episodes to exploit what it learned.
    exploration: {kind: epsilon_greedy, start: 1.0, end: 0.05, decay_episodes: 20}
    target_update: {every: 1, unit: episodes}   # the paper's Algorithm 1 (T = 1 episode)

  actor_critic: &actor_critic
    actor_hidden: [64, 64]      # as small as the branching agents' trunk
    critic_hidden: [64, 64]
    actor_lr: 1.0e-3            # SB3-zoo's MuJoCo and Pendulum value
    critic_lr: 1.0e-3
    batch_size: 64              # as the branching agents (TD3 code: 256; 4x the cost)
    buffer_size: 100000         # holds the whole run
    start_steps: 1000           # 5 Pendulum episodes of random actions before learning

algorithms:
  abq: {<<: *branching, kind: abq}
  bdq: {<<: *branching, kind: bdq}
  ddpg: {<<: *actor_critic, kind: ddpg}
  td3: {<<: *actor_critic, kind: td3}

envs:
  - id: Pendulum-v1
  - id: HalfCheetah-v4
    # 40 episodes = 40k steps: the branching agents beat random by hundreds, DDPG/TD3
    # by thousands; the sweep's cost is mostly these 12 jobs.
    train_episodes: 40
    # 10 greedy episodes of 1000 steps per seed.
    test_episodes: 10
    overrides:
      # learning-halfcheetah.yaml's tuned schedule for the short HalfCheetah run:
      # epsilon 0.5 -> 0.05 over 15 episodes and lr 5e-4 (1e-3 fell short there).
      abq: {lr: 5.0e-4, exploration: {kind: epsilon_greedy, start: 0.5, end: 0.05, decay_episodes: 15}}
      bdq: {lr: 5.0e-4, exploration: {kind: epsilon_greedy, start: 0.5, end: 0.05, decay_episodes: 15}}
      # 5000 random steps (5 episodes) fill the buffer with varied gaits first
      # (TD3 code: 25k, a long run's choice).
      ddpg: {start_steps: 5000}
      td3: {start_steps: 5000}

# Recorded on the 2-core dev machine with `abq-bench run experiments/quick.yaml --jobs 2`
# (greedy test mean of seeds 0, 1, 2): 222 s wall for the 24 jobs, while another training
# sweep kept one core busy and other builds ran (load average about 4.7), so pessimistic;
# the jobs' own wall times add up to 442 s.
#   Pendulum-v1     abq  -161.8 -148.9 -129.1   bdq  -161.8 -148.9 -129.1 (one action
#                   dimension: the same agent)  ddpg -151.9 -155.6 -126.8
#                   td3  -153.3 -149.0 -129.3   random policy -1148.7
#   HalfCheetah-v4  abq   150.5  301.8   93.0   bdq   123.3  143.1  474.4
#                   ddpg 1612.5 1677.1 3061.6   td3  1933.9  888.0 1283.6
#                   random policy -261.5
