# Learning check on Pendulum-v1 (tests/learning.rs, issue 3):
# each agent's mean greedy return over 20 test episodes must be >= -250 in the mean of
# seeds 0, 1, 2 (every seed >= -400) after at most 200 training episodes.
# Run: cargo test --release --test learning -- --ignored --test-threads 1 --nocapture pendulum
#   or as a sweep: abq-bench run experiments/learning-pendulum.yaml
#
# Starting points: ABQ/BDQ share the paper's network (256-128, value 64, branch 64, 25
# bins) and BDQ's reference values; the short run takes a higher learning rate (1e-3
# instead of BDQ's 1e-4) and a short epsilon decay. DDPG/TD3 follow the TD3 author code
# with the SB3-zoo Pendulum choices (lr 1e-3, ~20k steps).
# Pendulum has one action dimension, so ABQ's B = max over one branch mean is BDQ's
# per-branch mean: the two agents are the same function here and give identical returns
# (a check of the shared implementation, not a result about ABQ).
#
# Recorded on the 2-core dev machine (greedy mean of 20 test episodes, seeds 0/1/2):
#   abq  -154.2 -157.7 -129.9  mean -147.3   (~20 s per seed)
#   bdq  -154.2 -157.7 -129.9  mean -147.3
#   ddpg -155.5 -146.1 -135.5  mean -145.7   (~100 s per seed)
#   td3  -149.7 -147.2 -122.4  mean -139.8   (~115 s per seed)
#   decqn -150.0 -149.4 -128.3 mean -142.6   (~100 s per seed, AMD EPYC, both cores busy)
#   sac  -145.2 -150.2 -119.9  mean -138.4   (~4200 s per seed, the three side by side beside
#        four other CPU-bound processes on 2 cores)
# DecQN: its authors' values (decqn/config_default.py, experiments/decqn.yaml) with their
# 2 bins (bang-bang: -2 or +2), but lr 1e-3 for the short run as ABQ/BDQ; at their 1e-4
# seed 0 gave -622.1 after 100 episodes, 3 bins at 3e-4 -241.3.
name: learning-pendulum
seeds: [0, 1, 2]
train_episodes: 100
test_episodes: 20
algorithms:
  abq:
    kind: abq
    bins: 25
    lr: 0.001
    batch_size: 64
    learning_starts: 1000
    target_mode: mean
    exploration: {kind: epsilon_greedy, start: 1.0, end: 0.05, decay_episodes: 20}
    target_update: {every: 1, unit: episodes}
  bdq:
    kind: bdq
    bins: 25
    lr: 0.001
    batch_size: 64
    learning_starts: 1000
    target_mode: mean
    exploration: {kind: epsilon_greedy, start: 1.0, end: 0.05, decay_episodes: 20}
    target_update: {every: 1, unit: episodes}
  ddpg:
    kind: ddpg
    actor_lr: 0.001
    critic_lr: 0.001
    start_steps: 2000
  td3:
    kind: td3
    actor_lr: 0.001
    critic_lr: 0.001
    start_steps: 2000
  decqn:
    kind: decqn
    lr: 0.001
  # SAC: SB3's defaults with the zoo's Pendulum-v1 learning rate (sac.yml: 1e-3, one rate
  # for actor, critics and temperature) and the 2000 random start steps of DDPG/TD3 above.
  sac:
    kind: sac
    actor_lr: 0.001
    critic_lr: 0.001
    alpha_lr: 0.001
    learning_starts: 2000
envs:
  - id: Pendulum-v1
