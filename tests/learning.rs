//! Learning checks (slow, `#[ignore]`d), with hyperparameters from
//! `experiments/learning-*.yaml`. Run all, one at a time:
//!
//! `cargo test --release --test learning -- --ignored --test-threads 1 --nocapture`
//!
//! or a subset by name filter (`pendulum`, `halfcheetah`, `pendulum_abq`, ...). Each test
//! prints the greedy return per seed.

use abq_bench::agent::{make_agent, run_agent_bench, AgentBenchOptions, AgentConfig};
use abq_bench::env::{self, ModelSource};
use abq_bench::experiment::rollout::run_episode;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::time::Instant;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct LearningFile {
    env: String,
    test_episodes: usize,
    seeds: Vec<u64>,
    agents: BTreeMap<String, AgentEntry>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct AgentEntry {
    train_episodes: usize,
    config: AgentConfig,
}

fn load(file: &str) -> LearningFile {
    let path = format!("{}/experiments/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    serde_yaml::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// Seeds of the test episodes: disjoint from training (whose env starts at `seed`).
fn test_seed(seed: u64) -> u64 {
    1_000_000 + seed
}

/// Trains `agent` of `file` with `seed`, then returns the mean greedy test return.
fn train_and_test(file: &LearningFile, name: &str, seed: u64) -> f64 {
    let entry = &file.agents[name];
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut env =
        env::make(&file.env, &serde_json::Value::Null, &ModelSource::Embedded).expect("env");
    let spec = env.spec().clone();
    let mut agent = make_agent(
        &entry.config,
        spec.obs_dim,
        &spec.action_low,
        &spec.action_high,
        &mut rng,
    )
    .expect("agent");
    let t = Instant::now();
    let mut last = Vec::new();
    for ep in 0..entry.train_episodes {
        let s = run_episode(
            env.as_mut(),
            agent.as_mut(),
            true,
            (ep == 0).then_some(seed),
            &mut rng,
        )
        .expect("train");
        last.push(s.ret);
    }
    let tail = &last[last.len().saturating_sub(10)..];
    let train_tail = tail.iter().sum::<f64>() / tail.len() as f64;
    let mut test_env =
        env::make(&file.env, &serde_json::Value::Null, &ModelSource::Embedded).expect("env");
    let mut sum = 0.0;
    for i in 0..file.test_episodes {
        let s = run_episode(
            test_env.as_mut(),
            agent.as_mut(),
            false,
            (i == 0).then_some(test_seed(seed)),
            &mut rng,
        )
        .expect("test");
        sum += s.ret;
    }
    let mean = sum / file.test_episodes as f64;
    println!(
        "{} {name} seed {seed}: greedy test return {mean:.1} (train last-10 {train_tail:.1}, {} episodes, {:.0} s)",
        file.env,
        entry.train_episodes,
        t.elapsed().as_secs_f64()
    );
    mean
}

fn random_policy_return(file: &LearningFile, seed: u64) -> f64 {
    let mut env =
        env::make(&file.env, &serde_json::Value::Null, &ModelSource::Embedded).expect("env");
    let spec = env.spec().clone();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut action = vec![0.0; spec.action_dim()];
    let mut sum = 0.0;
    for i in 0..file.test_episodes {
        env.reset((i == 0).then_some(test_seed(seed)))
            .expect("reset");
        loop {
            for (a, (l, h)) in action
                .iter_mut()
                .zip(spec.action_low.iter().zip(&spec.action_high))
            {
                *a = rng.gen_range(*l..=*h);
            }
            let o = env.step(&action).expect("step");
            sum += o.reward;
            if o.terminated || o.truncated {
                break;
            }
        }
    }
    sum / file.test_episodes as f64
}

fn pendulum(name: &str) {
    let file = load("learning-pendulum.yaml");
    assert!(file.agents[name].train_episodes <= 200 && file.test_episodes == 20);
    assert_eq!(file.seeds, vec![0, 1, 2]);
    let returns: Vec<f64> = file
        .seeds
        .iter()
        .map(|&s| train_and_test(&file, name, s))
        .collect();
    let mean = returns.iter().sum::<f64>() / returns.len() as f64;
    println!("Pendulum-v1 {name}: per seed {returns:.1?}, mean {mean:.1}");
    assert!(
        mean >= -250.0,
        "{name}: mean greedy return {mean:.1} < -250 ({returns:?})"
    );
    assert!(
        returns.iter().all(|&r| r >= -400.0),
        "{name}: a seed below -400: {returns:?}"
    );
}

fn halfcheetah(name: &str) {
    let file = load("learning-halfcheetah.yaml");
    assert!(file.agents[name].train_episodes <= 50 && file.test_episodes == 10);
    for &seed in &file.seeds {
        let random = random_policy_return(&file, seed);
        let ret = train_and_test(&file, name, seed);
        println!(
            "HalfCheetah-v4 {name} seed {seed}: {ret:.1} vs random {random:.1} (margin {:.1})",
            ret - random
        );
        assert!(
            ret >= random + 500.0,
            "{name} seed {seed}: {ret:.1} does not beat random {random:.1} by 500"
        );
    }
}

#[test]
#[ignore]
fn pendulum_abq() {
    pendulum("abq");
}

#[test]
#[ignore]
fn pendulum_bdq() {
    pendulum("bdq");
}

#[test]
#[ignore]
fn pendulum_ddpg() {
    pendulum("ddpg");
}

#[test]
#[ignore]
fn pendulum_td3() {
    pendulum("td3");
}

#[test]
#[ignore]
fn halfcheetah_abq() {
    halfcheetah("abq");
}

#[test]
#[ignore]
fn halfcheetah_bdq() {
    halfcheetah("bdq");
}

#[test]
#[ignore]
fn halfcheetah_ddpg() {
    halfcheetah("ddpg");
}

#[test]
#[ignore]
fn halfcheetah_td3() {
    halfcheetah("td3");
}

#[test]
fn learning_files_parse_and_validate() {
    for f in ["learning-pendulum.yaml", "learning-halfcheetah.yaml"] {
        let file = load(f);
        for (name, e) in &file.agents {
            e.config
                .validate()
                .unwrap_or_else(|m| panic!("{f} {name}: {m}"));
            assert_eq!(
                e.config.kind_name(),
                name,
                "{f}: entry {name} has kind {}",
                e.config.kind_name()
            );
        }
        assert_eq!(file.agents.len(), 4, "{f}: one entry per agent");
    }
}

/// `abq-bench bench agent` as a test (BENCH_AGENTS=abq,td3 and BENCH_TD3_STEPS=0 narrow it).
#[test]
#[ignore]
fn agent_bench_report() {
    let mut opts = AgentBenchOptions::default();
    if let Ok(a) = std::env::var("BENCH_AGENTS") {
        opts.agents = a.split(',').map(str::to_string).collect();
    }
    if let Some(n) = std::env::var("BENCH_TD3_STEPS")
        .ok()
        .and_then(|s| s.parse().ok())
    {
        opts.td3_train_steps = n;
    }
    let r = run_agent_bench(&opts).expect("bench runs");
    println!("{r}");
    println!("{}", serde_json::to_string_pretty(&r).expect("serialises"));
    assert!(r
        .entries
        .iter()
        .all(|e| e.updates_per_s > 0.0 && e.flops_per_update > 0.0));
}
