experiment: paper
env: Ant-v4
env_kwargs: null
algo: td3
agent:
  kind: td3
  actor_hidden:
  - 256
  - 128
  critic_hidden:
  - 256
  - 128
  actor_lr: 0.0003
  critic_lr: 0.0003
  adam_eps: 1e-8
  gamma: 0.99
  tau: 0.005
  batch_size: 256
  buffer_size: 1000000
  start_steps: 25000
  exploration_noise: 0.1
  policy_noise: 0.2
  noise_clip: 0.5
  policy_delay: 2
  train_every: 1
seed: 2
train_episodes: 2000
test_episodes: 100
