//! Learning checks (slow, `#[ignore]`d). Each runs one algorithm of the sweep files
//! `experiments/learning-pendulum.yaml` / `learning-halfcheetah.yaml` through the same
//! runner as `abq-bench run` (train, then greedy test episodes), and asserts a return
//! threshold. Run all, one at a time:
//!
//! `cargo test --release --test learning -- --ignored --test-threads 1 --nocapture`
//!
//! or a subset by name filter (`pendulum`, `halfcheetah`, `pendulum_abq`, `quick`, ...).
//! Each test prints the greedy return per seed.

use abq_bench::agent::AgentKind;
use abq_bench::bench::agent::{run_agent_bench, AgentBenchOptions};
use abq_bench::env::{self, ModelSource};
use abq_bench::run::runner::{self, JobOutcome, RunOptions, Silent, StopSignal, TEST_SEED_OFFSET};
use abq_bench::sweep::config::{JobConfig, Sweep};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn load(file: &str) -> Sweep {
    let path = format!("{}/experiments/{file}", env!("CARGO_MANIFEST_DIR"));
    Sweep::load(std::path::Path::new(&path)).unwrap_or_else(|e| panic!("{e}"))
}

/// Runs the jobs of `algo` in `sweep` (one at a time) and returns (seed, test mean) pairs.
fn run_algo(sweep: &Sweep, algo: &str) -> Vec<(u64, f64)> {
    let jobs: Vec<JobConfig> = sweep
        .jobs
        .iter()
        .filter(|j| j.algo == algo)
        .cloned()
        .collect();
    assert!(!jobs.is_empty(), "{algo} is not in {}", sweep.name);
    let dir = tempfile::tempdir().expect("tempdir");
    let mut opts = RunOptions::new(dir.path().to_path_buf(), ModelSource::Embedded);
    opts.save_weights = false;
    // The seeds side by side: each job is one thread with its own streams, so what it
    // returns does not depend on how many run at once (only how long the test takes).
    opts.jobs = jobs.len();
    let planned = runner::plan(&jobs, &opts).expect("plan");
    let outcome = runner::run(&planned, &opts, &Silent, &StopSignal::new());
    outcome
        .jobs
        .iter()
        .map(|(key, o)| match o {
            JobOutcome::Done(s) => {
                println!("{key}: greedy test return {:.1} over {} episodes ({} training episodes, {:.0} s)", s.test_mean, s.test_returns.len(), s.train_episodes, s.wall_seconds);
                (s.seed, s.test_mean)
            }
            other => panic!("{key}: {other:?}"),
        })
        .collect()
}

/// The uniform random policy's mean return on the test episodes of `seed`.
fn random_policy_return(job: &JobConfig) -> f64 {
    let mut env = env::make(&job.env, &job.env_kwargs, &ModelSource::Embedded).expect("env");
    let spec = env.spec().clone();
    let mut rng = ChaCha8Rng::seed_from_u64(job.seed);
    let mut action = vec![0.0; spec.action_dim()];
    let mut sum = 0.0;
    for i in 0..job.test_episodes {
        env.reset((i == 0).then_some(job.seed + TEST_SEED_OFFSET))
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
    sum / job.test_episodes as f64
}

fn pendulum(algo: &str) {
    let sweep = load("learning-pendulum.yaml");
    let job = sweep.jobs.iter().find(|j| j.algo == algo).expect("job");
    assert!(job.train_episodes <= 200 && job.test_episodes == 20);
    let returns: Vec<f64> = run_algo(&sweep, algo).into_iter().map(|(_, r)| r).collect();
    assert_eq!(returns.len(), 3, "seeds 0, 1, 2");
    let mean = returns.iter().sum::<f64>() / returns.len() as f64;
    println!("Pendulum-v1 {algo}: per seed {returns:.1?}, mean {mean:.1}");
    assert!(
        mean >= -250.0,
        "{algo}: mean greedy return {mean:.1} < -250 ({returns:?})"
    );
    assert!(
        returns.iter().all(|&r| r >= -400.0),
        "{algo}: a seed below -400: {returns:?}"
    );
}

fn halfcheetah(algo: &str) {
    let sweep = load("learning-halfcheetah.yaml");
    let job = sweep.jobs.iter().find(|j| j.algo == algo).expect("job");
    assert!(job.train_episodes <= 50 && job.test_episodes == 10);
    for (seed, ret) in run_algo(&sweep, algo) {
        let job = sweep
            .jobs
            .iter()
            .find(|j| j.algo == algo && j.seed == seed)
            .expect("job");
        let random = random_policy_return(job);
        println!(
            "HalfCheetah-v4 {algo} seed {seed}: {ret:.1} vs random {random:.1} (margin {:.1})",
            ret - random
        );
        assert!(
            ret >= random + 500.0,
            "{algo} seed {seed}: {ret:.1} does not beat random {random:.1} by 500"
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
fn pendulum_decqn() {
    pendulum("decqn");
}

#[test]
#[ignore]
fn pendulum_sac() {
    pendulum("sac");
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

/// experiments/quick.yaml, the quickstart's sweep, shows learning: on Pendulum every seed
/// of every agent reaches a greedy test mean of -400 or more (random: about -1200); on
/// HalfCheetah every seed of ABQ and BDQ beats the random policy (same test seeds) by
/// 200 or more. Runs the whole sweep, two jobs at a time, as the quickstart does.
#[test]
#[ignore]
fn quick_sweep_learns() {
    let sweep = load("quick.yaml");
    let dir = tempfile::tempdir().expect("tempdir");
    let mut opts = RunOptions::new(dir.path().to_path_buf(), ModelSource::Embedded);
    opts.jobs = 2;
    opts.save_weights = false;
    let planned = runner::plan(&sweep.jobs, &opts).expect("plan");
    let outcome = runner::run(&planned, &opts, &Silent, &StopSignal::new());
    let mut failures = Vec::new();
    for (key, o) in &outcome.jobs {
        let JobOutcome::Done(s) = o else {
            panic!("{key}: {o:?}")
        };
        let job = sweep
            .jobs
            .iter()
            .find(|j| j.key() == *key)
            .expect("job of the sweep");
        let verdict = match job.env.as_str() {
            "Pendulum-v1" => (s.test_mean >= -400.0).then_some(()).ok_or(-400.0),
            "HalfCheetah-v4" if matches!(job.algo.as_str(), "abq" | "bdq") => {
                let random = random_policy_return(job);
                (s.test_mean >= random + 200.0)
                    .then_some(())
                    .ok_or(random + 200.0)
            }
            _ => Ok(()),
        };
        println!(
            "{key}: greedy test return {:.1} ({:.0} s){}",
            s.test_mean,
            s.wall_seconds,
            verdict
                .err()
                .map_or(String::new(), |t| format!("  <-- below {t:.1}"))
        );
        if let Err(t) = verdict {
            failures.push(format!("{key}: {:.1} < {t:.1}", s.test_mean));
        }
    }
    assert!(failures.is_empty(), "{failures:?}");
}

#[test]
fn quick_sweep_runs_every_agent_on_both_envs_with_seeds_for_intervals() {
    let sweep = load("quick.yaml");
    for env in ["Pendulum-v1", "HalfCheetah-v4"] {
        for algo in ["abq", "bdq", "ddpg", "td3"] {
            let seeds: Vec<u64> = sweep
                .jobs
                .iter()
                .filter(|j| j.env == env && j.algo == algo)
                .map(|j| j.seed)
                .collect();
            assert_eq!(seeds, [0, 1, 2], "{env}/{algo}");
        }
    }
    assert_eq!(sweep.jobs.len(), 24);
}

#[test]
fn learning_files_are_valid_sweeps_with_every_agent() {
    // DecQN and SAC have the Pendulum check only (see learning-halfcheetah.yaml).
    for (f, want) in [
        (
            "learning-pendulum.yaml",
            &["abq", "bdq", "ddpg", "decqn", "sac", "td3"][..],
        ),
        (
            "learning-halfcheetah.yaml",
            &["abq", "bdq", "ddpg", "td3"][..],
        ),
    ] {
        let sweep = load(f);
        let mut algos: Vec<&str> = sweep.jobs.iter().map(|j| j.algo.as_str()).collect();
        algos.dedup();
        assert_eq!(algos, want, "{f}");
        for j in &sweep.jobs {
            assert_eq!(
                j.agent.kind().name(),
                j.algo,
                "{f}: {} has kind {}",
                j.algo,
                j.agent.kind().name()
            );
        }
    }
}

/// `abq-bench bench agent` as a test (BENCH_AGENTS=abq,td3 and BENCH_TD3_STEPS=0 narrow it).
#[test]
#[ignore]
fn agent_bench_report() {
    let mut opts = AgentBenchOptions::default();
    if let Ok(a) = std::env::var("BENCH_AGENTS") {
        opts.agents = a
            .split(',')
            .map(|k| AgentKind::named(k).expect("BENCH_AGENTS: known agents"))
            .collect();
    }
    if let Some(n) = std::env::var("BENCH_TD3_STEPS")
        .ok()
        .and_then(|s| s.parse().ok())
    {
        opts.td3_train_steps = n;
    }
    let r = run_agent_bench(&opts).expect("bench runs");
    println!("{r}");
    assert!(r
        .entries
        .iter()
        .all(|e| e.updates_per_s > 0.0 && e.flops_per_update > 0.0));
}
