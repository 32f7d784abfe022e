# abq-bench regression baseline: the mean greedy test return of each job.
# `abq-bench check DIR --baseline FILE` fails when a job falls below it.
- env: Pendulum-v1
  algo: abq
  seed: 0
  test_mean: -167.47944184979286
- env: Pendulum-v1
  algo: bdq
  seed: 0
  test_mean: -167.47944184979286
- env: Pendulum-v1
  algo: ddpg
  seed: 0
  test_mean: -154.80837010958803
- env: Pendulum-v1
  algo: td3
  seed: 0
  test_mean: -556.8976557328897
