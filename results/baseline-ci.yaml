# abq-bench regression baseline: the mean greedy test return of each job.
# `abq-bench check DIR --baseline FILE` fails when a job falls below it.
- env: Pendulum-v1
  algo: abq
  seed: 0
  test_mean: -170.46223531003474
- env: Pendulum-v1
  algo: bdq
  seed: 0
  test_mean: -170.46223531003474
- env: Pendulum-v1
  algo: ddpg
  seed: 0
  test_mean: -170.70488050440628
- env: Pendulum-v1
  algo: td3
  seed: 0
  test_mean: -290.60439220784815
