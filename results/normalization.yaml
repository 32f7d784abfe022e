# Normalised score = (return - random) / (reference - random): 0 is the uniform
# random policy, 1 the reference. `abq-bench report` uses it for the cross-env
# aggregates (IQM, mean, median, optimality gap, performance profiles).
# `random*` is measured by `random_command` (which rewrites only those fields);
# `reference` and `reference_source` are written by hand.
random_command: abq-bench env random-score --episodes 50 --seed 0 --write results/normalization.yaml
random_policy: uniform random actions in the action bounds, default env kwargs; 50 episodes per env, the first reset seeded with 0 (later resets continue the env's RNG), actions from ChaCha8 seeded with 0
envs:
- env: Pendulum-v1
  random: -1148.7208888429386
  random_std: 289.47543423548905
  random_episodes: 50
  reference: -152.0
  reference_source: 'rl-baselines3-zoo benchmark: TD3 on Pendulum-v1, 20k steps; the paper has no Pendulum number'
- env: BipedalWalker-v3
  random: -98.62155666555834
  random_std: 15.03463621938068
  random_episodes: 50
  reference: 300.0
  reference_source: 'Gymnasium BipedalWalker-v3 docs: 300 points solve it; the paper has no BipedalWalker number'
- env: HalfCheetah-v4
  random: -261.4747345516666
  random_std: 74.42783773967079
  random_episodes: 50
  reference: 7476.495
  reference_source: 'paper Table 2, best cell: ABQ'
- env: Ant-v4
  random: -65.7254727848398
  random_std: 96.65450269683524
  random_episodes: 50
  reference: 4702.53
  reference_source: 'paper Table 2, best cell: TD3'
- env: Humanoid-v4
  random: 119.90262260016029
  random_std: 31.88314886739804
  random_episodes: 50
  reference: 415.08
  reference_source: 'paper Table 2, best cell: ABQ'
