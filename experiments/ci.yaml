# The regression sweep CI runs (scripts/test.sh) and `abq-bench check` judges against
# results/baseline-ci.yaml with the statistical gate (docs/statistics.md, "Regression check"):
# five seeds of each cell, all four agents on Pendulum-v1 and ABQ and BDQ on HalfCheetah-v4,
# small networks, 1.5-3 minutes on two cores (150-350 core-seconds on the Intel Xeon @ 2.00GHz).
#
# - Pendulum-v1 (one action dimension, where ABQ and BDQ are the same network): 60
#   episodes, after which every agent's greedy return is near the learned level (about
#   -150 against the random policy's -1150) on most seeds, so the seeds spread little and
#   a 30% loss shows.
# - HalfCheetah-v4 cut to 200-step episodes (`max_episode_steps`, gym.make's argument),
#   75 episodes (15k steps), ABQ and BDQ only: six action dimensions, where ABQ's shared
#   baseline and per-branch targets make it differ from BDQ; both run clearly ahead of the
#   random policy (about -52 per 200 steps; ABQ -3 to 26 and BDQ -22 to 61 over seeds
#   0-4), with a wider spread over seeds than Pendulum. DDPG and TD3 are not: at 15k steps
#   they are still in their chaotic start here (seeds 0-4: DDPG 0 to 264, TD3 -61 to 119,
#   two TD3 seeds at or below random), and the steps they would need to settle cost more
#   than the whole sweep; their gate is Pendulum's.
#
# Hyperparameters: the paper's and BDQ's where they fit a short run (25 bins, Double-Q
# targets, target copy every episode), smaller networks (64-64 trunk, 32-unit heads) and
# lr 1e-3 (SB3-zoo's MuJoCo value for DDPG/TD3) so that the run is short; exploration over
# the first half of the episodes. Not tuned per seed.
name: ci
seeds: [0, 1, 2, 3, 4]
train_episodes: 60
test_episodes: 10

shared:
  branching: &branching
    bins: 25
    trunk: [64, 64]
    value_hidden: 32
    branch_hidden: 32
    lr: 1.0e-3
    batch_size: 64
    buffer_size: 20000
    learning_starts: 1000
    exploration: {kind: epsilon_greedy, start: 1.0, end: 0.05, decay_episodes: 30}
    target_update: {every: 1, unit: episodes}
  actor_critic: &actor_critic
    actor_hidden: [64, 64]
    critic_hidden: [64, 64]
    actor_lr: 1.0e-3
    critic_lr: 1.0e-3
    batch_size: 64
    buffer_size: 20000
    start_steps: 1000

algorithms:
  # abq takes its default per-branch TD target (bdq: the mean).
  abq: {<<: *branching, kind: abq}
  bdq: {<<: *branching, kind: bdq}
  ddpg: {<<: *actor_critic, kind: ddpg}
  td3: {<<: *actor_critic, kind: td3}

envs:
  - id: Pendulum-v1
  - id: HalfCheetah-v4
    kwargs: {max_episode_steps: 200}
    train_episodes: 75
    algorithms: [abq, bdq]
    overrides:
      abq: {exploration: {kind: epsilon_greedy, start: 1.0, end: 0.05, decay_episodes: 35}}
      bdq: {exploration: {kind: epsilon_greedy, start: 1.0, end: 0.05, decay_episodes: 35}}
