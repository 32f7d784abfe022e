# The paper's protocol (Lin, Huang, Chen, "An Advantage-based Optimization Method for
# Reinforcement Learning in Large Action Space", Sec. 4): ABQ, BDQ, DDPG and TD3 on
# Pendulum-v1, BipedalWalker-v3, HalfCheetah-v4, Ant-v4 and Humanoid-v4, each action dimension cut into
# 25 bins for the branching agents, 2000 training episodes, then 100 greedy test episodes.
#
# The paper gives only the network sizes, the bins, epsilon-greedy exploration, the hard
# target copy every T episodes and the episode counts. Every other value below is written
# out and cites where it comes from (see docs/reference/HYPERPARAMETERS.md):
#   [paper]   the ABQ paper, Sec. 3.3 / Algorithm 1 / Sec. 4
#   [BDQ]     Tavakoli et al.'s code, atavakol/action-branching-agents, agents/bdq
#   [TD3]     Fujimoto et al.'s code, sfujim/TD3, TD3.py and OurDDPG.py
#   [ours]    our choice where no source gives a value, with the reason
# "ABQ and BDQ share identical network structures and hyperparameters; DDPG and TD3 have
# similar sizes of neural networks; the hyperparameters are not fine-tuned." [paper]
name: paper
description: ABQ paper, Table 2 and Figs. 3-7
# [ours] the paper reports one run per cell; three seeds give a spread and a bootstrap interval.
seeds: [0, 1, 2]
train_episodes: 2000          # [paper] Sec. 4
test_episodes: 100            # [paper] Sec. 4, greedy, no updates

shared:
  # ABQ and BDQ: one config, so they differ only in the aggregation module.
  branching: &branching
    bins: 25                  # [paper] 25 sub-actions per dimension
    trunk: [256, 128]         # [paper] feature network 256, 128
    value_hidden: 64          # [paper] state value network 64
    branch_hidden: 64         # [paper] one 64-unit network per branch
    lr: 1.0e-4                # [BDQ] Adam 1e-4
    adam_eps: 1.0e-8          # [BDQ] TensorFlow Adam default
    gamma: 0.99               # [BDQ]
    batch_size: 64            # [BDQ]
    buffer_size: 1000000      # [BDQ]
    learning_starts: 1000     # [BDQ] env steps before the first update
    train_every: 1            # [BDQ] one update per env step
    # [paper] Eq. 7 defines the TD error of branch i from branch i's own next-state value,
    # so the per-branch ("independent") target is the paper's; BDQ's reference averages
    # the branches' targets ("mean"). Both agents use the paper's, as the paper says they
    # share every hyperparameter. `target_mode: mean` gives BDQ's original. (Without the
    # key, abq takes `independent` and bdq `mean`; set here so both use the paper's.)
    target_mode: independent
    loss: squared_error       # [BDQ] squared error averaged over branches and batch
    grad_clip_norm: 10.0      # [BDQ] each variable's gradient clipped to norm 10
    scale_trunk_grad: true    # [BDQ] trunk gradients scaled by 1/(branches + 1)
    # [paper] epsilon-greedy, linear; [ours] 1.0 -> 0.05 over the first 10% (200) episodes:
    # the paper gives no schedule.
    exploration: {kind: epsilon_greedy, start: 1.0, end: 0.05, decay_episodes: 200}
    # [paper] hard copy every T episodes; [ours] T = 1, which on the 1000-step MuJoCo
    # episodes equals [BDQ]'s copy every 1000 steps.
    target_update: {every: 1, unit: episodes}

  # DDPG and TD3: [paper] "similar sizes" -> the branching trunk's 256-128 for actor and
  # critic (the [TD3] code uses 256-256). The rest is the [TD3] authors' code.
  actor_critic: &actor_critic
    actor_hidden: [256, 128]
    critic_hidden: [256, 128]
    actor_lr: 3.0e-4          # [TD3]
    critic_lr: 3.0e-4         # [TD3]
    adam_eps: 1.0e-8          # [TD3] PyTorch Adam default
    gamma: 0.99               # [TD3]
    tau: 0.005                # [TD3] Polyak factor
    batch_size: 256           # [TD3]
    buffer_size: 1000000      # [TD3]
    start_steps: 25000        # [TD3] uniformly random actions first (author code)
    exploration_noise: 0.1    # [TD3] N(0, 0.1 max_action)
    train_every: 1            # [TD3]

algorithms:
  abq: {<<: *branching, kind: abq}
  bdq: {<<: *branching, kind: bdq}
  ddpg: {<<: *actor_critic, kind: ddpg}
  td3:
    <<: *actor_critic
    kind: td3
    policy_noise: 0.2         # [TD3] target policy smoothing, 0.2 max_action
    noise_clip: 0.5           # [TD3] clipped to 0.5 max_action
    policy_delay: 2           # [TD3] delayed actor and target updates

envs:
  - id: Pendulum-v1
  - id: BipedalWalker-v3      # [paper] Fig. 4; Gymnasium's default (normal terrain)
  - id: HalfCheetah-v4
  # [ours] more ABQ and BDQ seeds where the paper's ABQ - BDQ gap can be decided at a
  # cost this project can carry (docs/statistics.md, "Planning seeds": `abq-bench plan results/paper --pair abq:bdq`): at three seeds a side
  # the power to see the paper's Ant gap is about 0.76 and its Humanoid gap about 0.46.
  - id: Ant-v4
    seeds: {abq: [0, 1, 2, 3, 4, 5], bdq: [0, 1, 2, 3, 4, 5]}
  - id: Humanoid-v4
    seeds: {abq: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9], bdq: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]}
