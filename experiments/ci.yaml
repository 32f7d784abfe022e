# The regression sweep CI runs (scripts/test.sh) and checks against
# results/baseline-ci.yaml: every algorithm learns Pendulum-v1 far enough in 40 episodes
# that a broken agent (random-policy returns near -1200) falls well outside the
# tolerance, while the chaotic spread of one seed stays inside it. Smaller networks than
# the paper's, so that it takes about a minute.
name: ci
seeds: [0]
train_episodes: 40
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
    learning_starts: 500
    exploration: {kind: epsilon_greedy, start: 1.0, end: 0.05, decay_episodes: 20}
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
  # abq takes its default per-branch TD target (bdq: the mean); with Pendulum's one
  # action dimension the two targets, and so the two agents, are the same.
  abq: {<<: *branching, kind: abq}
  bdq: {<<: *branching, kind: bdq}
  ddpg: {<<: *actor_critic, kind: ddpg}
  td3: {<<: *actor_critic, kind: td3}

envs:
  - id: Pendulum-v1
