//! Behaviour tests of the agents on short Pendulum runs: reproducibility, save/load,
//! schedules and TD3's delayed actor.

use abq_bench::agent::*;
use abq_bench::env::{self, ModelSource};
use abq_bench::nn::Network;
use abq_bench::run::rollout::run_episode;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// Small, fast configs of each kind that do update within a few episodes.
fn small(kind: AgentKind) -> AgentConfig {
    match kind {
        AgentKind::Abq | AgentKind::Bdq => {
            let c = BranchingConfig {
                bins: 5,
                trunk: vec![16, 8],
                value_hidden: 8,
                branch_hidden: 8,
                batch_size: 16,
                learning_starts: 50,
                exploration: BranchExploration::EpsilonGreedy {
                    start: 1.0,
                    end: 0.1,
                    decay_episodes: Some(2),
                    decay_steps: None,
                },
                ..BranchingConfig::default()
            };
            if kind == AgentKind::Abq {
                AgentConfig::Abq(c)
            } else {
                AgentConfig::Bdq(c)
            }
        }
        AgentKind::Ddpg => AgentConfig::Ddpg(DdpgConfig {
            actor_hidden: vec![16, 16],
            critic_hidden: vec![16, 16],
            batch_size: 16,
            start_steps: 50,
            ..DdpgConfig::default()
        }),
        AgentKind::Td3 => AgentConfig::Td3(Td3Config {
            actor_hidden: vec![16, 16],
            critic_hidden: vec![16, 16],
            batch_size: 16,
            start_steps: 50,
            ..Td3Config::default()
        }),
        AgentKind::Decqn => AgentConfig::Decqn(DecqnConfig {
            bins: 3,
            hidden: vec![16, 16],
            batch_size: 16,
            learning_starts: 50,
            target_update_every: 10,
            ..DecqnConfig::default()
        }),
        AgentKind::Sac => AgentConfig::Sac(SacConfig {
            actor_hidden: vec![16, 16],
            critic_hidden: vec![16, 16],
            batch_size: 16,
            learning_starts: 50,
            ..SacConfig::default()
        }),
    }
}

/// Two training episodes and one greedy test episode; returns all returns and losses.
fn short_run(cfg: &AgentConfig, seed: u64) -> (Vec<f64>, Box<dyn Agent>) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut env = env::make(
        "Pendulum-v1",
        &serde_json::Value::Null,
        &ModelSource::Embedded,
    )
    .expect("env");
    let spec = env.spec().clone();
    let mut agent = make_agent(
        cfg,
        spec.obs_dim,
        &spec.action_low,
        &spec.action_high,
        &mut rng,
    )
    .expect("agent");
    let mut out = Vec::new();
    for ep in 0..2 {
        let s = run_episode(
            env.as_mut(),
            agent.as_mut(),
            true,
            (ep == 0).then_some(seed),
            &mut rng,
        )
        .expect("train");
        out.push(s.ret);
        out.push(s.loss.unwrap_or(f64::NAN));
    }
    let s = run_episode(
        env.as_mut(),
        agent.as_mut(),
        false,
        Some(seed + 100),
        &mut rng,
    )
    .expect("test");
    out.push(s.ret);
    (out, agent)
}

#[test]
fn same_seed_same_returns_bit_for_bit_and_another_seed_differs() {
    for kind in AgentKind::ALL {
        let cfg = small(kind);
        let (a, _) = short_run(&cfg, 3);
        let (b, _) = short_run(&cfg, 3);
        let (c, _) = short_run(&cfg, 4);
        assert!(
            a[3].is_finite(),
            "{kind}: no update in the second episode: {a:?}"
        );
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&a), bits(&b), "{kind}: same seed, different results");
        assert_ne!(
            bits(&a),
            bits(&c),
            "{kind}: seeds 3 and 4 gave identical results"
        );
    }
}

#[test]
fn saved_weights_reload_into_a_fresh_agent_with_identical_greedy_actions() {
    let dir = tempfile::tempdir().expect("tempdir");
    for kind in [
        AgentKind::Abq,
        AgentKind::Ddpg,
        AgentKind::Td3,
        AgentKind::Decqn,
    ] {
        let cfg = small(kind);
        let (_, trained) = short_run(&cfg, 5);
        let path = dir.path().join(format!("{kind}.safetensors"));
        trained.save(&path).expect("save");
        let mut rng = ChaCha8Rng::seed_from_u64(99);
        let mut fresh = make_agent(&cfg, 3, &[-2.0], &[2.0], &mut rng).expect("agent");
        let mut trained = trained;
        let obs = [0.3f32, -0.9, 1.7];
        let (mut a1, mut a2) = ([0.0], [0.0]);
        fresh.act(&obs, false, &mut rng, &mut a2);
        trained.act(&obs, false, &mut rng, &mut a1);
        let before = a2;
        fresh.load(&path).expect("load");
        fresh.act(&obs, false, &mut rng, &mut a2);
        assert_eq!(a1, a2, "{kind}: greedy action differs after load");
        // One action dimension: ABQ's (and DecQN's 3-bin) greedy choice may be unchanged.
        assert!(
            matches!(kind, AgentKind::Abq | AgentKind::Decqn) || before != a2,
            "{kind}: load changed nothing"
        );
        // A file of another network does not load.
        let other = make_agent(
            &small(AgentKind::Bdq),
            4,
            &[-1.0, -1.0],
            &[1.0, 1.0],
            &mut rng,
        )
        .expect("agent");
        let p2 = dir.path().join("other.safetensors");
        other.save(&p2).expect("save");
        assert!(
            fresh.load(&p2).is_err(),
            "{kind}: loaded weights of another shape"
        );
    }
    // ABQ weights fit a BDQ network tensor for tensor, and still do not load into it.
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let abq = make_agent(&small(AgentKind::Abq), 3, &[-2.0], &[2.0], &mut rng).expect("agent");
    let p3 = dir.path().join("abq.safetensors");
    abq.save(&p3).expect("save");
    let mut bdq = make_agent(&small(AgentKind::Bdq), 3, &[-2.0], &[2.0], &mut rng).expect("agent");
    let err = bdq.load(&p3).unwrap_err().to_string();
    assert!(
        err.contains("written by agent kind abq, this agent is bdq"),
        "{err}"
    );
    let mut a = make_agent(&small(AgentKind::Td3), 3, &[-2.0], &[2.0], &mut rng).expect("agent");
    let err = a.load(&dir.path().join("missing.safetensors")).unwrap_err();
    assert!(err.to_string().contains("missing.safetensors"), "{err}");
}

#[test]
fn epsilon_decays_linearly_per_episode_and_greedy_acts_do_not_explore() {
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    let cfg = small(AgentKind::Abq);
    let mut a = make_agent(&cfg, 3, &[-2.0], &[2.0], &mut rng).expect("agent");
    assert_eq!(a.exploration(), 1.0);
    a.end_episode(0);
    assert!((a.exploration() - 0.55).abs() < 1e-12);
    a.end_episode(1);
    assert!((a.exploration() - 0.1).abs() < 1e-12);
    a.end_episode(7);
    assert!((a.exploration() - 0.1).abs() < 1e-12);
    let obs = [0.1f32, 0.2, 0.3];
    let mut first = [0.0];
    a.act(&obs, false, &mut rng, &mut first);
    for _ in 0..20 {
        let mut x = [0.0];
        a.act(&obs, false, &mut rng, &mut x);
        assert_eq!(x, first);
    }
    // Bins map onto the 5-value grid of [-2, 2].
    assert!([-2.0, -1.0, 0.0, 1.0, 2.0].contains(&first[0]));
}

#[test]
fn epsilon_decays_linearly_per_env_step_with_decay_steps_and_episode_ends_leave_it() {
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    let cfg = match small(AgentKind::Bdq) {
        AgentConfig::Bdq(c) => AgentConfig::Bdq(BranchingConfig {
            exploration: BranchExploration::EpsilonGreedy {
                start: 1.0,
                end: 0.2,
                decay_episodes: None,
                decay_steps: Some(4),
            },
            ..c
        }),
        other => panic!("{other:?}"),
    };
    cfg.validate().unwrap();
    let mut a = make_agent(&cfg, 3, &[-2.0], &[2.0], &mut rng).expect("agent");
    assert_eq!(a.exploration(), 1.0);
    let obs = [0.1f32, 0.2, 0.3];
    let mut act = [0.0];
    let mut seen = Vec::new();
    for step in 0..6 {
        a.act(&obs, true, &mut rng, &mut act);
        a.observe(&obs, &act, -1.0, &obs, false);
        seen.push(a.exploration());
        if step == 1 {
            // An episode's end does not move a step-wise decay.
            a.end_episode(0);
            assert_eq!(a.exploration(), seen[1]);
        }
    }
    let want = [0.8, 0.6, 0.4, 0.2, 0.2, 0.2];
    for (got, want) in seen.iter().zip(want) {
        assert!((got - want).abs() < 1e-12, "{seen:?}");
    }
}

/// Whether the actor changed at each of six updates on a filled buffer.
fn actor_changes<X: config::ActorCriticKind>(c: &ActorCriticConfig<X>) -> Vec<bool> {
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let mut a = actor_critic::ActorCriticAgent::new(c, 3, &[-2.0], &[2.0], &mut rng);
    for t in 0..64 {
        let o = [t as f32 * 0.01, 0.5, -0.2];
        a.replay_mut().push_continuous(&o, &[0.1], -1.0, &o, false);
    }
    let snapshot = |a: &actor_critic::ActorCriticAgent<X>| {
        a.nets().actor.linears().next().map(|l| l.w.clone())
    };
    (1..=6)
        .map(|_| {
            let before = snapshot(&a);
            a.train_step(&mut rng).expect("update");
            before != snapshot(&a)
        })
        .collect()
}

#[test]
fn td3_updates_the_actor_every_second_step_and_ddpg_every_step() {
    let changes = match (small(AgentKind::Td3), small(AgentKind::Ddpg)) {
        (AgentConfig::Td3(t), AgentConfig::Ddpg(d)) => (actor_changes(&t), actor_changes(&d)),
        _ => unreachable!("actor-critic configs"),
    };
    assert_eq!(
        changes.0,
        [false, true, false, true, false, true],
        "TD3, delay 2"
    );
    assert_eq!(changes.1, [true; 6], "DDPG, no delay");
}

#[test]
fn weights_and_states_of_another_kind_are_refused_on_every_load() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let mut agents: Vec<Box<dyn Agent>> = AgentKind::ALL
        .iter()
        .map(|&k| make_agent(&small(k), 3, &[-2.0], &[2.0], &mut rng).expect("agent"))
        .collect();
    for a in &agents {
        a.save(&dir.path().join(format!("{}.safetensors", a.kind())))
            .expect("save");
    }
    let states: Vec<Vec<u8>> = agents
        .iter()
        .map(|a| a.save_state().expect("state"))
        .collect();
    for (i, writer) in AgentKind::ALL.iter().enumerate() {
        let weights = dir.path().join(format!("{writer}.safetensors"));
        for reader in agents.iter_mut() {
            let kind = reader.kind();
            let by_weights = reader.load(&weights);
            let by_state = reader.load_state(&weights, &states[i]);
            if kind == *writer {
                by_weights.expect("own weights load");
                by_state.expect("own state loads");
                continue;
            }
            let want = format!("written by agent kind {writer}, this agent is {kind}");
            for r in [by_weights, by_state] {
                let e = r.expect_err("another kind's file loaded").to_string();
                assert!(e.contains(&want), "{writer} into {kind}: {e}");
            }
        }
    }
}

#[test]
fn make_agent_rejects_bad_spaces_and_configs() {
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    let bad_cfg = AgentConfig::Abq(BranchingConfig {
        bins: 1,
        ..BranchingConfig::default()
    });
    assert!(
        matches!(make_agent(&bad_cfg, 3, &[-1.0], &[1.0], &mut rng), Err(AgentError::InvalidConfig(m)) if m.key == "bins")
    );
    let cfg = small(AgentKind::Td3);
    assert!(make_agent(&cfg, 3, &[1.0], &[1.0], &mut rng).is_err());
    assert!(make_agent(&cfg, 3, &[-1.0, -1.0], &[1.0], &mut rng).is_err());
    assert!(make_agent(&cfg, 3, &[f64::NEG_INFINITY], &[1.0], &mut rng).is_err());
}

#[test]
fn gaussian_exploration_stays_in_bounds_and_stores_the_nearest_bin() {
    let cfg = BranchingConfig {
        bins: 5,
        trunk: vec![8],
        exploration: BranchExploration::Gaussian { sigma: 0.5 },
        ..BranchingConfig::default()
    };
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    let mut a = branching::BranchingAgent::new(
        &cfg,
        Aggregation::Bdq,
        3,
        &[-2.0, 0.0],
        &[2.0, 1.0],
        &mut rng,
    );
    assert_eq!(a.exploration(), 0.5);
    let obs = [0.1f32, 0.2, 0.3];
    let mut greedy = [0.0; 2];
    a.act(&obs, false, &mut rng, &mut greedy);
    let mut off_grid = 0;
    for _ in 0..200 {
        let mut x = [0.0; 2];
        a.act(&obs, true, &mut rng, &mut x);
        assert!(
            (-2.0..=2.0).contains(&x[0]) && (0.0..=1.0).contains(&x[1]),
            "{x:?}"
        );
        off_grid += (x != greedy) as usize;
        a.observe(&obs, &x, 0.0, &obs, false);
    }
    assert!(
        off_grid > 100,
        "the noise rarely moved the action: {off_grid}"
    );
    // Stored bins are the nearest grid points of the continuous actions.
    let idx: Vec<usize> = (0..200).collect();
    let (.., bins) = a.replay().gather_bins(&idx);
    assert!(bins.iter().all(|&b| b < 5));
    assert!(
        bins.chunks(2).any(|c| c[0] != bins[0]),
        "all stored bins equal"
    );
}
