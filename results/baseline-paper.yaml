# abq-bench regression baseline: the mean greedy test return of each job (seed).
# `abq-bench check DIR --baseline FILE` compares each (env, algo)'s seeds with
# these as distributions (--exact: bit for bit; --rel-tol/--abs-tol: per job).
random:
  Ant-v4: -65.7254727848398
  BipedalWalker-v3: -98.62155666555834
  HalfCheetah-v4: -261.4747345516666
  Humanoid-v4: 119.90262260016029
  Pendulum-v1: -1148.7208888429386
jobs:
- env: Ant-v4
  algo: abq
  seed: 0
  test_mean: 1496.3436159626735
- env: Ant-v4
  algo: abq
  seed: 1
  test_mean: 349.7061386527831
- env: Ant-v4
  algo: abq
  seed: 2
  test_mean: 1169.9118280444313
- env: Ant-v4
  algo: bdq
  seed: 0
  test_mean: 1116.7316910342126
- env: Ant-v4
  algo: bdq
  seed: 1
  test_mean: 1946.203889212919
- env: Ant-v4
  algo: bdq
  seed: 2
  test_mean: 933.7341109852149
- env: Ant-v4
  algo: ddpg
  seed: 0
  test_mean: 614.0341839885268
- env: Ant-v4
  algo: ddpg
  seed: 1
  test_mean: 559.8178272506052
- env: Ant-v4
  algo: ddpg
  seed: 2
  test_mean: 2001.8428551887398
- env: Ant-v4
  algo: td3
  seed: 0
  test_mean: 5997.937778205521
- env: Ant-v4
  algo: td3
  seed: 1
  test_mean: 5447.027632586203
- env: Ant-v4
  algo: td3
  seed: 2
  test_mean: 5625.222694090705
- env: BipedalWalker-v3
  algo: abq
  seed: 0
  test_mean: 221.48306166852763
- env: BipedalWalker-v3
  algo: abq
  seed: 1
  test_mean: 60.282420335933345
- env: BipedalWalker-v3
  algo: abq
  seed: 2
  test_mean: -38.048712668757915
- env: BipedalWalker-v3
  algo: bdq
  seed: 0
  test_mean: -76.36934340591404
- env: BipedalWalker-v3
  algo: bdq
  seed: 1
  test_mean: -106.38107744473035
- env: BipedalWalker-v3
  algo: bdq
  seed: 2
  test_mean: 163.24318217423013
- env: BipedalWalker-v3
  algo: ddpg
  seed: 0
  test_mean: 235.91765871205683
- env: BipedalWalker-v3
  algo: ddpg
  seed: 1
  test_mean: 167.9663560667615
- env: BipedalWalker-v3
  algo: ddpg
  seed: 2
  test_mean: 153.87496555214074
- env: BipedalWalker-v3
  algo: td3
  seed: 0
  test_mean: 310.7020141297463
- env: BipedalWalker-v3
  algo: td3
  seed: 1
  test_mean: 310.3992104021799
- env: BipedalWalker-v3
  algo: td3
  seed: 2
  test_mean: 315.9245440582615
- env: HalfCheetah-v4
  algo: abq
  seed: 0
  test_mean: 5722.357620269097
- env: HalfCheetah-v4
  algo: abq
  seed: 1
  test_mean: 3876.0147401748623
- env: HalfCheetah-v4
  algo: abq
  seed: 2
  test_mean: 5116.657532972666
- env: HalfCheetah-v4
  algo: bdq
  seed: 0
  test_mean: 6514.51609971871
- env: HalfCheetah-v4
  algo: bdq
  seed: 1
  test_mean: 6197.076085502647
- env: HalfCheetah-v4
  algo: bdq
  seed: 2
  test_mean: 4590.454730777513
- env: HalfCheetah-v4
  algo: ddpg
  seed: 0
  test_mean: 12541.115209135432
- env: HalfCheetah-v4
  algo: ddpg
  seed: 1
  test_mean: 12539.68050783943
- env: HalfCheetah-v4
  algo: ddpg
  seed: 2
  test_mean: 12232.39092482049
- env: HalfCheetah-v4
  algo: td3
  seed: 0
  test_mean: 11075.283040119079
- env: HalfCheetah-v4
  algo: td3
  seed: 1
  test_mean: 12198.90321680038
- env: HalfCheetah-v4
  algo: td3
  seed: 2
  test_mean: 11750.468991247879
- env: Humanoid-v4
  algo: abq
  seed: 0
  test_mean: 613.4433042385541
- env: Humanoid-v4
  algo: abq
  seed: 1
  test_mean: 433.8830786408785
- env: Humanoid-v4
  algo: abq
  seed: 2
  test_mean: 572.3288348399291
- env: Humanoid-v4
  algo: abq
  seed: 3
  test_mean: 441.7179358915866
- env: Humanoid-v4
  algo: abq
  seed: 4
  test_mean: 489.64360481296734
- env: Humanoid-v4
  algo: abq
  seed: 5
  test_mean: 606.3867060945354
- env: Humanoid-v4
  algo: abq
  seed: 6
  test_mean: 570.2851876706875
- env: Humanoid-v4
  algo: abq
  seed: 7
  test_mean: 377.87805865054924
- env: Humanoid-v4
  algo: abq
  seed: 8
  test_mean: 562.4251933089591
- env: Humanoid-v4
  algo: abq
  seed: 9
  test_mean: 462.09756329980564
- env: Humanoid-v4
  algo: bdq
  seed: 0
  test_mean: 549.3424044159148
- env: Humanoid-v4
  algo: bdq
  seed: 1
  test_mean: 596.6994715125782
- env: Humanoid-v4
  algo: bdq
  seed: 2
  test_mean: 413.6866460118648
- env: Humanoid-v4
  algo: bdq
  seed: 3
  test_mean: 402.6552792847457
- env: Humanoid-v4
  algo: bdq
  seed: 4
  test_mean: 344.6454778910821
- env: Humanoid-v4
  algo: bdq
  seed: 5
  test_mean: 416.33793190917845
- env: Humanoid-v4
  algo: bdq
  seed: 6
  test_mean: 510.459575900557
- env: Humanoid-v4
  algo: bdq
  seed: 7
  test_mean: 479.5017455217428
- env: Humanoid-v4
  algo: bdq
  seed: 8
  test_mean: 526.875603868259
- env: Humanoid-v4
  algo: bdq
  seed: 9
  test_mean: 510.28025193000195
- env: Humanoid-v4
  algo: ddpg
  seed: 0
  test_mean: 79.67788414524709
- env: Humanoid-v4
  algo: ddpg
  seed: 1
  test_mean: 75.93495027698992
- env: Humanoid-v4
  algo: ddpg
  seed: 2
  test_mean: 81.39982349523271
- env: Humanoid-v4
  algo: td3
  seed: 0
  test_mean: 160.11368028207144
- env: Humanoid-v4
  algo: td3
  seed: 1
  test_mean: 347.9828859500472
- env: Humanoid-v4
  algo: td3
  seed: 2
  test_mean: 234.25077605184808
- env: Pendulum-v1
  algo: abq
  seed: 0
  test_mean: -150.04390552822215
- env: Pendulum-v1
  algo: abq
  seed: 1
  test_mean: -170.13393607287318
- env: Pendulum-v1
  algo: abq
  seed: 2
  test_mean: -145.8947406913299
- env: Pendulum-v1
  algo: bdq
  seed: 0
  test_mean: -150.04390552822215
- env: Pendulum-v1
  algo: bdq
  seed: 1
  test_mean: -170.13393607287318
- env: Pendulum-v1
  algo: bdq
  seed: 2
  test_mean: -145.8947406913299
- env: Pendulum-v1
  algo: ddpg
  seed: 0
  test_mean: -133.7961531263012
- env: Pendulum-v1
  algo: ddpg
  seed: 1
  test_mean: -150.85998560839116
- env: Pendulum-v1
  algo: ddpg
  seed: 2
  test_mean: -127.97140868107694
- env: Pendulum-v1
  algo: td3
  seed: 0
  test_mean: -138.2683474851751
- env: Pendulum-v1
  algo: td3
  seed: 1
  test_mean: -159.3316612907273
- env: Pendulum-v1
  algo: td3
  seed: 2
  test_mean: -128.115095139745
