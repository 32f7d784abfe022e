# Every env x every algorithm, a few short episodes each with learning updates in them:
# the sweep a refactor must leave byte-identical (CONTRIBUTING.md, "Refactoring safely"). Not a
# learning run: networks are tiny and the episodes cut short.
name: every-kind
seeds: [0]
train_episodes: 3
test_episodes: 2

shared:
  branching: &branching
    bins: 5
    trunk: [16]
    value_hidden: 8
    branch_hidden: 8
    batch_size: 8
    buffer_size: 500
    learning_starts: 60
    lr: 1.0e-3
    exploration: {kind: epsilon_greedy, start: 1.0, end: 0.05, decay_episodes: 2}
  actor_critic: &actor_critic
    actor_hidden: [16]
    critic_hidden: [16]
    batch_size: 8
    buffer_size: 500
    start_steps: 60

algorithms:
  abq: {<<: *branching, kind: abq}
  bdq: {<<: *branching, kind: bdq, target_update: {every: 50, unit: steps}}
  ddpg: {<<: *actor_critic, kind: ddpg}
  td3: {<<: *actor_critic, kind: td3}
  sac: {kind: sac, actor_hidden: [16], critic_hidden: [16], batch_size: 8, buffer_size: 500, learning_starts: 60}
  decqn: {kind: decqn, bins: 3, hidden: [16], batch_size: 8, buffer_size: 500, learning_starts: 60, train_every: 2, target_update_every: 10}

envs:
  - id: Pendulum-v1
    kwargs: {max_episode_steps: 50}
  - id: BipedalWalker-v3
    kwargs: {max_episode_steps: 50}
  - id: HalfCheetah-v4
    kwargs: {max_episode_steps: 50}
  - id: Ant-v4
    kwargs: {max_episode_steps: 50}
  - id: Humanoid-v4
    kwargs: {max_episode_steps: 50}
