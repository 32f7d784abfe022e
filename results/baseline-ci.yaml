# abq-bench regression baseline: the mean greedy test return of each job (seed).
# `abq-bench check DIR --baseline FILE` compares each (env, algo)'s seeds with
# these as distributions (--exact: bit for bit; --rel-tol/--abs-tol: per job).
min_effect: 0.1
random:
  HalfCheetah-v4: -52.669168813087346
  Pendulum-v1: -1148.7208888429386
jobs:
- env: HalfCheetah-v4
  algo: abq
  seed: 0
  test_mean: 10.951168980999144
- env: HalfCheetah-v4
  algo: abq
  seed: 1
  test_mean: -2.6596199376286838
- env: HalfCheetah-v4
  algo: abq
  seed: 2
  test_mean: 19.640130292620228
- env: HalfCheetah-v4
  algo: abq
  seed: 3
  test_mean: 26.20907656010932
- env: HalfCheetah-v4
  algo: abq
  seed: 4
  test_mean: -2.1904305504807056
- env: HalfCheetah-v4
  algo: bdq
  seed: 0
  test_mean: -22.212334459606872
- env: HalfCheetah-v4
  algo: bdq
  seed: 1
  test_mean: 60.57685160332282
- env: HalfCheetah-v4
  algo: bdq
  seed: 2
  test_mean: 11.805791561134097
- env: HalfCheetah-v4
  algo: bdq
  seed: 3
  test_mean: -7.508004246206083
- env: HalfCheetah-v4
  algo: bdq
  seed: 4
  test_mean: -15.412317387770974
- env: Pendulum-v1
  algo: abq
  seed: 0
  test_mean: -169.66542898281722
- env: Pendulum-v1
  algo: abq
  seed: 1
  test_mean: -157.90061668357495
- env: Pendulum-v1
  algo: abq
  seed: 2
  test_mean: -112.4623091919483
- env: Pendulum-v1
  algo: abq
  seed: 3
  test_mean: -145.45414362462049
- env: Pendulum-v1
  algo: abq
  seed: 4
  test_mean: -143.71951437911576
- env: Pendulum-v1
  algo: bdq
  seed: 0
  test_mean: -169.66542898281722
- env: Pendulum-v1
  algo: bdq
  seed: 1
  test_mean: -157.90061668357495
- env: Pendulum-v1
  algo: bdq
  seed: 2
  test_mean: -112.4623091919483
- env: Pendulum-v1
  algo: bdq
  seed: 3
  test_mean: -145.45414362462049
- env: Pendulum-v1
  algo: bdq
  seed: 4
  test_mean: -143.71951437911576
- env: Pendulum-v1
  algo: ddpg
  seed: 0
  test_mean: -156.991859247558
- env: Pendulum-v1
  algo: ddpg
  seed: 1
  test_mean: -158.87219999822034
- env: Pendulum-v1
  algo: ddpg
  seed: 2
  test_mean: -117.53829764369115
- env: Pendulum-v1
  algo: ddpg
  seed: 3
  test_mean: -135.0070075376413
- env: Pendulum-v1
  algo: ddpg
  seed: 4
  test_mean: -141.3875179085886
- env: Pendulum-v1
  algo: td3
  seed: 0
  test_mean: -148.75009651695706
- env: Pendulum-v1
  algo: td3
  seed: 1
  test_mean: -167.84571984033522
- env: Pendulum-v1
  algo: td3
  seed: 2
  test_mean: -123.52568378715227
- env: Pendulum-v1
  algo: td3
  seed: 3
  test_mean: -121.34037987483373
- env: Pendulum-v1
  algo: td3
  seed: 4
  test_mean: -517.8923081206369
