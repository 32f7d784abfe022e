# DecQN beside the ABQ paper's agents: Seyde et al., "Solving Continuous Control via
# Q-learning" (ICLR 2023), on the paper's five envs and protocol (experiments/paper.yaml:
# 2000 training episodes, then 100 greedy test episodes), in two variants:
#   decqn-2   the authors' bang-bang control (2 bins: each dimension at its bound)
#   decqn-25  the ABQ paper's 25 bins, so that it sits beside ABQ and BDQ on equal terms
# Results go to results/decqn/; `abq-bench report results/paper results/decqn --paper`
# puts them beside Table 2.
#
# Every value cites its source (docs/reference/HYPERPARAMETERS.md has them all):
#   [DecQN]  the authors' code, tseyde/decqn: decqn/config_default.py, agents/dqn/agent.py,
#            agents/dqn/learning.py, misc/utils.py
#   [paper]  the ABQ paper's protocol (bins, episodes), as in paper.yaml
#   [ours]   our choice where the two differ or are silent, with the reason
#
# Left out or changed, and why:
# - [DecQN]'s critic is Acme's LayerNormMLP (Linear -> LayerNorm -> tanh, then ELU); this
#   one is 512-512 ReLU, as the issue that added DecQN defines it and as ABQ/BDQ/DDPG/TD3
#   here are (the harness has no layer norm; its absence is a difference to keep in mind
#   when reading the numbers).
# - [DecQN] samples at a fixed ratio through Reverb's rate limiter (32 samples per insert,
#   with slack); here it is the schedule that ratio gives: one 256-batch update every 8
#   env steps.
# - [DecQN]'s epsilon-greedy sampler renormalises a dither mass of eps/(M bins) per bin, so
#   its effective per-dimension epsilon is below 0.1 for M > 1; here each dimension explores
#   with probability 0.1, as the paper states it. Greedy ties go to the first bin, not a
#   random one (ties of float utilities do not occur in practice).
# - Everything else is the reference's: n-step 3, Double Q, Huber, global-norm clip 40,
#   Adam 1e-4, target copy every 100 updates, prioritised replay (0.6 / 0.2, new items at
#   priority 1).
name: decqn
description: DecQN (2 and 25 bins) on the ABQ paper's five envs and protocol
seeds: [0, 1, 2]              # [ours] as paper.yaml
train_episodes: 2000          # [paper] Sec. 4
test_episodes: 100            # [paper] Sec. 4, greedy, no updates

shared:
  decqn: &decqn
    kind: decqn
    hidden: [512, 512]        # [DecQN] layer_size_network (ReLU here, see above)
    lr: 1.0e-4                # [DecQN] learning_rate
    adam_eps: 1.0e-8          # [DecQN] Sonnet Adam default
    gamma: 0.99               # [DecQN] discount
    n_step: 3                 # [DecQN] adder_n_step
    batch_size: 256           # [DecQN] batch_size
    buffer_size: 1000000      # [DecQN] max_replay_size
    learning_starts: 1000     # [DecQN] min_replay_size (max with the batch size)
    train_every: 8            # [DecQN] batch_size / samples_per_insert = 256 / 32
    loss: huber               # [DecQN] huber_loss_parameter 1
    grad_clip_norm: 40.0      # [DecQN] clip_gradients_norm, global norm
    epsilon: 0.1              # [DecQN] epsilon, constant
    target_update_every: 100  # [DecQN] target_update_period, in updates
    priority_exponent: 0.6    # [DecQN] priority_exponent
    importance_exponent: 0.2  # [DecQN] importance_sampling_exponent

algorithms:
  decqn-2: {<<: *decqn, bins: 2}     # [DecQN] num_bins: bang-bang
  decqn-25: {<<: *decqn, bins: 25}   # [paper] 25 sub-actions per dimension

envs:
  - id: Pendulum-v1
  - id: BipedalWalker-v3
  - id: HalfCheetah-v4
  - id: Ant-v4
  - id: Humanoid-v4
