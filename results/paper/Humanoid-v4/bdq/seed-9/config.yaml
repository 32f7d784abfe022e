experiment: paper
env: Humanoid-v4
env_kwargs: null
algo: bdq
agent:
  kind: bdq
  bins: 25
  trunk:
  - 256
  - 128
  value_hidden: 64
  branch_hidden: 64
  lr: 0.0001
  adam_eps: 1e-8
  gamma: 0.99
  batch_size: 64
  buffer_size: 1000000
  learning_starts: 1000
  train_every: 1
  target_mode: independent
  loss: squared_error
  grad_clip_norm: 10.0
  scale_trunk_grad: true
  exploration:
    kind: epsilon_greedy
    start: 1.0
    end: 0.05
    decay_episodes: 200
  target_update:
    every: 1
    unit: episodes
seed: 9
train_episodes: 2000
test_episodes: 100
