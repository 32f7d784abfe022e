experiment: decqn
env: Ant-v4
env_kwargs: null
algo: decqn-2
agent:
  kind: decqn
  bins: 2
  hidden:
  - 512
  - 512
  lr: 0.0001
  adam_eps: 1e-8
  gamma: 0.99
  n_step: 3
  batch_size: 256
  buffer_size: 1000000
  learning_starts: 1000
  train_every: 8
  loss: huber
  grad_clip_norm: 40.0
  epsilon: 0.1
  target_update_every: 100
  priority_exponent: 0.6
  importance_exponent: 0.2
seed: 2
train_episodes: 2000
test_episodes: 100
