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
- env: InvertedPendulum-v4
  random: 6.18
  random_std: 3.9430445090056994
  random_episodes: 50
  reference: 950.0
  reference_source: 'Gymnasium 0.29.1 registration: InvertedPendulum-v4 reward_threshold 950.0; the zoo benchmark.md has no InvertedPendulum row'
- env: InvertedDoublePendulum-v4
  random: 55.993634494563665
  random_std: 17.61558656796199
  random_episodes: 50
  reference: 9100.0
  reference_source: 'Gymnasium 0.29.1 registration: InvertedDoublePendulum-v4 reward_threshold 9100.0; the zoo benchmark.md has no InvertedDoublePendulum row'
- env: Reacher-v4
  random: -42.44477874111007
  random_std: 4.300728081403409
  random_episodes: 50
  reference: -3.75
  reference_source: 'Gymnasium 0.29.1 registration: Reacher-v4 reward_threshold -3.75; the zoo benchmark.md has only ReacherBulletEnv-v0 (another task)'
- env: Swimmer-v4
  random: -0.5026980689583957
  random_std: 10.597937400410357
  random_episodes: 50
  reference: 359.127
  reference_source: 'rl-baselines3-zoo benchmark.md (commit 0088472b): TD3 on Swimmer-v3, 1M steps, 359.127 +- 1.244 (Gymnasium reward_threshold 360)'
- env: Hopper-v4
  random: 18.470837003086626
  random_std: 14.304180231893078
  random_episodes: 50
  reference: 3606.39
  reference_source: 'rl-baselines3-zoo benchmark.md (commit 0088472b): TD3 on Hopper-v3, 1M steps, 3606.390 +- 4.027'
- env: Walker2d-v4
  random: 2.5985031055276666
  random_std: 6.290557597755862
  random_episodes: 50
  reference: 4717.823
  reference_source: 'rl-baselines3-zoo benchmark.md (commit 0088472b): TD3 on Walker2d-v3, 1M steps, 4717.823 +- 46.303 (Gymnasium registers no reward_threshold)'
- env: Pusher-v4
  random: -149.23497365886715
  random_std: 7.754401124508459
  random_episodes: 50
  reference: 0.0
  reference_source: 'Gymnasium 0.29.1 registration: Pusher-v4 reward_threshold 0.0; the zoo benchmark.md has no Pusher row'
- env: HumanoidStandup-v4
  random: 33361.57292627449
  random_std: 2383.4748991980464
  random_episodes: 50
  reference: null
  reference_source: 'none: neither the zoo benchmark.md nor Gymnasium 0.29.1 (no reward_threshold) gives one, so it has no normalised score; random measured over 50 episodes'
