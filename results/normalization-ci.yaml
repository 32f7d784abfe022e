# Normalised score = (return - random) / (reference - random): 0 is the uniform
# random policy, 1 the reference. `abq-bench report` uses it for the cross-env
# aggregates (IQM, mean, median, optimality gap, performance profiles).
# `random*` is measured by `random_command` (which rewrites only those fields);
# `reference` and `reference_source` are written by hand.
random_command: 'abq-bench env random-score --episodes 50 --seed 0 --env Pendulum-v1 --env HalfCheetah-v4 --kwargs ''{"max_episode_steps": 200}'' --write results/normalization-ci.yaml'
random_policy: 'uniform random actions in the action bounds, env kwargs {"max_episode_steps": 200}; 50 episodes per env, the first reset seeded with 0 (later resets continue the env''s RNG), actions from ChaCha8 seeded with 0'
envs:
- env: Pendulum-v1
  random: -1148.7208888429386
  random_std: 289.47543423548905
  random_episodes: 50
  reference: null
  reference_source: null
- env: HalfCheetah-v4
  random: -52.669168813087346
  random_std: 35.267538357942755
  random_episodes: 50
  reference: null
  reference_source: null
