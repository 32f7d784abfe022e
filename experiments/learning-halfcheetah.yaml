# Learning check on HalfCheetah-v4 (tests/learning.rs, issue 3): after 50 training
# episodes (50k steps) every agent's mean greedy return over 10 test episodes must beat
# the uniform random policy's (same test seeds) by at least 500.
# Run: cargo test --release --test learning -- --ignored --test-threads 1 --nocapture halfcheetah
#   or as a sweep: abq-bench run experiments/learning-halfcheetah.yaml
#
# ABQ/BDQ: the paper's network and BDQ's reference values, with lr 5e-4 and a 20-episode
# epsilon decay for the short run. DDPG/TD3: TD3 author code with SB3-zoo MuJoCo lr 1e-3
# and 5000 random start steps (instead of 25k, which would be half the run).
#
# Recorded on the 2-core dev machine (seed 0, greedy mean of 10 test episodes; the
# random policy gets -241.3 on the same test seeds):
#   abq   354.9  (margin  596)   63 s
#   bdq   364.3  (margin  606)   63 s
#   ddpg 1286.4  (margin 1528)  239 s
#   td3  3532.3  (margin 3774)  287 s
# Single-seed 50-episode results vary a lot with the settings; ABQ variants tried (seed 0,
# greedy return): epsilon decay over 10 episodes 287.8 (margin 529); lr 1e-3 54.0
# (fails); BDQ-style Gaussian exploration sigma 0.2 72.0 (fails). The values below
# (lr 5e-4, 20-episode decay) were the first tried and are kept.
name: learning-halfcheetah
seeds: [0]
train_episodes: 50
test_episodes: 10
algorithms:
  abq:
    kind: abq
    lr: 0.0005
    exploration: {kind: epsilon_greedy, start: 1.0, end: 0.05, decay_episodes: 20}
    target_update: {every: 1, unit: episodes}
  bdq:
    kind: bdq
    lr: 0.0005
    exploration: {kind: epsilon_greedy, start: 1.0, end: 0.05, decay_episodes: 20}
    target_update: {every: 1, unit: episodes}
  ddpg:
    kind: ddpg
    actor_lr: 0.001
    critic_lr: 0.001
    start_steps: 5000
  td3:
    kind: td3
    actor_lr: 0.001
    critic_lr: 0.001
    start_steps: 5000
envs:
  - id: HalfCheetah-v4
