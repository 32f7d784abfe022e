# abq-bench regression baseline: the mean greedy test return of each job.
# `abq-bench check DIR --baseline FILE` fails when a job falls below it.
- env: Pendulum-v1
  algo: abq
  seed: 0
  test_mean: -121.01346083169283
- env: Pendulum-v1
  algo: bdq
  seed: 0
  test_mean: -121.01346083169283
- env: Pendulum-v1
  algo: ddpg
  seed: 0
  test_mean: -134.64101721800708
- env: Pendulum-v1
  algo: td3
  seed: 0
  test_mean: -150.1348566037327
