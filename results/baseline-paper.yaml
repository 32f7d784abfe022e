# abq-bench regression baseline: the mean greedy test return of each job.
# `abq-bench check DIR --baseline FILE` fails when a job falls below it.
- env: Pendulum-v1
  algo: abq
  seed: 0
  test_mean: -150.29143358176307
- env: Pendulum-v1
  algo: bdq
  seed: 0
  test_mean: -150.29143358176307
- env: Pendulum-v1
  algo: ddpg
  seed: 0
  test_mean: -133.28914211367558
