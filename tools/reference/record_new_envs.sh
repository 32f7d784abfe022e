#!/usr/bin/env bash
# The recording plan of the eight envs of issue 42 (Gymnasium 0.29.1 on MuJoCo 2.2.2).
# Run from the repository root after `OUT=target/mujoco222 bash ../shared/tools/build_mujoco222.sh`;
# then copy $OUT/*.json into tests/data/conformance/recorded/.
set -euo pipefail
PY=${PY:-target/mujoco222/venv/bin/python}
OUT=${OUT:-target/newtraces}
R() { "$PY" tools/reference/record_traces.py --out "$OUT" "$@"; }
# Hopper: random policies fall (terminate); kwargs cases truncate.
R --env Hopper-v4 --seed 0 --policy uniform
R --env Hopper-v4 --seed 1 --policy grid25
R --env Hopper-v4 --seed 2 --policy uniform --tag alive --kwargs '{"terminate_when_unhealthy": false, "max_episode_steps": 150}'
R --env Hopper-v4 --seed 3 --policy grid25 --tag kwargs --kwargs '{"forward_reward_weight": 2.0, "ctrl_cost_weight": 0.01, "healthy_reward": 0.5, "healthy_state_range": [-50.0, 50.0], "healthy_z_range": [0.5, 10.0], "healthy_angle_range": [-1.0, 1.0], "reset_noise_scale": 0.05, "exclude_current_positions_from_observation": false, "max_episode_steps": 200}'
# Walker2d
R --env Walker2d-v4 --seed 0 --policy uniform
R --env Walker2d-v4 --seed 1 --policy grid25
R --env Walker2d-v4 --seed 2 --policy uniform --tag alive --kwargs '{"terminate_when_unhealthy": false, "max_episode_steps": 150}'
R --env Walker2d-v4 --seed 3 --policy grid25 --tag kwargs --kwargs '{"forward_reward_weight": 0.5, "ctrl_cost_weight": 0.1, "healthy_reward": 2.0, "healthy_z_range": [0.5, 3.0], "healthy_angle_range": [-2.0, 2.0], "reset_noise_scale": 0.02, "exclude_current_positions_from_observation": false, "max_episode_steps": 200}'
# Swimmer never terminates
R --env Swimmer-v4 --seed 0 --policy uniform
R --env Swimmer-v4 --seed 1 --policy grid25 --tag short --kwargs '{"max_episode_steps": 200}'
R --env Swimmer-v4 --seed 2 --policy uniform --tag kwargs --kwargs '{"forward_reward_weight": 2.0, "ctrl_cost_weight": 0.1, "reset_noise_scale": 0.3, "exclude_current_positions_from_observation": false, "max_episode_steps": 200}'
# Reacher (50 steps), Pusher (100 steps): truncate only
R --env Reacher-v4 --seed 0 --policy uniform
R --env Reacher-v4 --seed 1 --policy grid25
R --env Reacher-v4 --seed 2 --policy uniform
R --env Pusher-v4 --seed 0 --policy uniform
R --env Pusher-v4 --seed 1 --policy grid25
R --env Pusher-v4 --seed 2 --policy uniform
# InvertedPendulum / InvertedDoublePendulum: random policies fall; a short limit truncates
R --env InvertedPendulum-v4 --seed 0 --policy uniform
R --env InvertedPendulum-v4 --seed 1 --policy grid25
R --env InvertedPendulum-v4 --seed 2 --policy uniform
R --env InvertedPendulum-v4 --seed 3 --policy grid25 --tag short --kwargs '{"max_episode_steps": 3}'
R --env InvertedDoublePendulum-v4 --seed 0 --policy uniform
R --env InvertedDoublePendulum-v4 --seed 1 --policy grid25
R --env InvertedDoublePendulum-v4 --seed 2 --policy uniform
R --env InvertedDoublePendulum-v4 --seed 3 --policy grid25 --tag short --kwargs '{"max_episode_steps": 3}'
# HumanoidStandup: lying on the floor, contacts from step 0; shortened episodes
R --env HumanoidStandup-v4 --seed 0 --policy uniform --tag short --kwargs '{"max_episode_steps": 150}'
R --env HumanoidStandup-v4 --seed 1 --policy grid25 --tag short --kwargs '{"max_episode_steps": 100}'
