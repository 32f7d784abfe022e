//! `abq-bench bench agent`: update throughput, greedy-action latency and FLOP rate of
//! each agent on the HalfCheetah (17 -> 6 x 25) and Humanoid (376 -> 17 x 25) shapes,
//! next to a large GEMM measured in the same process (the machine's practical limit),
//! and TD3's end-to-end training rate on HalfCheetah-v4. It lives in `experiment` because
//! that last part drives an env and an agent together.

use super::machine::MachineInfo;
use super::rollout::{run_episode, RolloutError};
use crate::agent::actor_critic::ActorCriticAgent;
use crate::agent::branching::BranchingAgent;
use crate::agent::config::{ActorCriticParams, BranchingConfig, DdpgConfig, Td3Config};
use crate::agent::{make_agent, Agent, AgentConfig, AgentError, Aggregation};
use crate::env::{self, EnvError, ModelSource};
use crate::nn::gemm;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use std::fmt;
use std::time::Instant;

/// What to measure.
#[derive(Debug, Clone)]
pub struct AgentBenchOptions {
    /// Timed updates per repetition of each (agent, shape).
    pub updates: usize,
    /// Timed repetitions per (agent, shape); the best is reported, with the spread.
    pub reps: usize,
    /// Untimed updates before (warms caches and Adam).
    pub warmup: usize,
    /// Timed greedy actions per (agent, shape).
    pub acts: usize,
    /// Side of the square large GEMM.
    pub gemm_size: usize,
    /// Env steps of TD3 training timed on HalfCheetah-v4 (0: skip).
    pub td3_train_steps: usize,
    /// Agents to measure (`abq`, `bdq`, `ddpg`, `td3`; empty: all).
    pub agents: Vec<String>,
}

impl Default for AgentBenchOptions {
    fn default() -> Self {
        AgentBenchOptions {
            updates: 300,
            reps: 3,
            warmup: 20,
            acts: 2000,
            gemm_size: 1024,
            td3_train_steps: 2000,
            agents: Vec::new(),
        }
    }
}

/// Why the benchmark could not run.
#[derive(Debug, thiserror::Error)]
pub enum BenchError {
    /// An agent failed (diverged on random data).
    #[error(transparent)]
    Agent(#[from] AgentError),
    /// The env of the training measurement failed.
    #[error(transparent)]
    Env(#[from] EnvError),
    /// The training episode failed.
    #[error(transparent)]
    Rollout(#[from] RolloutError),
    /// Options out of range.
    #[error("bad bench options: {0}")]
    Options(String),
}

/// One (agent, shape) measurement.
#[derive(Debug, Clone, Serialize)]
pub struct AgentBenchEntry {
    /// abq, bdq, ddpg, td3.
    pub agent: String,
    /// HalfCheetah or Humanoid.
    pub shape: String,
    /// Observation length.
    pub obs_dim: usize,
    /// Action dimensions.
    pub action_dim: usize,
    /// Bins per dimension (branching agents).
    pub bins: Option<usize>,
    /// Minibatch size (the config default: 64 branching, 256 DDPG/TD3).
    pub batch: usize,
    /// Trainable parameters (online networks).
    pub params: usize,
    /// Updates per second (best repetition).
    pub updates_per_s: f64,
    /// Milliseconds per update (wall clock, best repetition).
    pub ms_per_update: f64,
    /// Milliseconds per update of every repetition.
    pub ms_per_update_reps: Vec<f64>,
    /// Milliseconds per update the thread spent on a CPU (Linux schedstat; robust to
    /// other processes sharing the cores, unlike the wall clock).
    pub cpu_ms_per_update: Option<f64>,
    /// Mean greedy-action latency in microseconds (batch 1 forward + arg-max/scale).
    pub act_latency_us: f64,
    /// Matrix-product FLOPs per update, counted by the GEMM wrapper (TD3: mean over the
    /// delayed-actor cycle).
    pub flops_per_update: f64,
    /// Achieved GFLOP/s of the matrix products over the whole update time.
    pub gflops: f64,
    /// The large-SGEMM rate measured just before this entry (best of 5), GFLOP/s.
    pub large_gemm_gflops_here: f64,
    /// `gflops` over the large-GEMM rate measured just before this entry: the figure to
    /// compare across machines and loads.
    pub fraction_of_large_gemm: f64,
    /// Slowest over fastest repetition, minus 1 (the noise of this entry).
    pub spread: f64,
}

/// TD3 end-to-end training rate (env + act + store + update) on HalfCheetah-v4.
#[derive(Debug, Clone, Serialize)]
pub struct TrainRate {
    /// Which network sizes.
    pub label: String,
    /// Hidden widths of actor and critics.
    pub hidden: Vec<usize>,
    /// Minibatch size.
    pub batch: usize,
    /// Timed env steps (all with an update).
    pub steps: usize,
    /// Env steps per second.
    pub steps_per_s: f64,
}

/// The report of `bench agent`.
#[derive(Debug, Clone, Serialize)]
pub struct AgentBenchReport {
    /// CPU, BLAS backend and kernel, and the large-SGEMM rate at the start.
    pub machine: MachineInfo,
    /// Per agent and shape.
    pub entries: Vec<AgentBenchEntry>,
    /// TD3 training throughput.
    pub td3_training: Vec<TrainRate>,
}

fn random_obs(rng: &mut ChaCha8Rng, out: &mut [f32]) {
    for x in out.iter_mut() {
        *x = rng.gen_range(-1.0f32..1.0);
    }
}

/// Nanoseconds this thread has run on a CPU (first field of Linux's schedstat).
fn thread_cpu_ns() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    s.split_whitespace().next()?.parse().ok()
}

/// Per-call timing of the updates.
struct UpdateTiming {
    /// Seconds per update of each repetition.
    reps: Vec<f64>,
    cpu_secs: Option<f64>,
    flops: f64,
}

impl UpdateTiming {
    fn best(&self) -> f64 {
        self.reps.iter().cloned().fold(f64::INFINITY, f64::min)
    }
}

/// Times `step` over `opts.reps` repetitions after `warmup` calls; CPU time and FLOPs are
/// of the best repetition.
fn time_updates(
    opts: &AgentBenchOptions,
    mut step: impl FnMut() -> Result<(), AgentError>,
) -> Result<UpdateTiming, AgentError> {
    for _ in 0..opts.warmup {
        step()?;
    }
    let n = opts.updates as f64;
    let mut out = UpdateTiming {
        reps: Vec::new(),
        cpu_secs: None,
        flops: 0.0,
    };
    for _ in 0..opts.reps.max(1) {
        gemm::reset_flops();
        let cpu0 = thread_cpu_ns();
        let t = Instant::now();
        for _ in 0..opts.updates {
            step()?;
        }
        let secs = t.elapsed().as_secs_f64() / n;
        if secs < out.best() {
            out.cpu_secs = match (cpu0, thread_cpu_ns()) {
                (Some(a), Some(b)) => Some((b - a) as f64 * 1e-9 / n),
                _ => None,
            };
            out.flops = gemm::flops() as f64 / n;
        }
        out.reps.push(secs);
    }
    Ok(out)
}

fn time_acts(
    opts: &AgentBenchOptions,
    agent: &mut dyn Agent,
    obs_dim: usize,
    action_dim: usize,
) -> f64 {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut obs = vec![0.0f32; obs_dim];
    let mut action = vec![0.0f64; action_dim];
    random_obs(&mut rng, &mut obs);
    let t = Instant::now();
    for _ in 0..opts.acts {
        agent.act(&obs, false, &mut rng, &mut action);
    }
    t.elapsed().as_secs_f64() / opts.acts as f64 * 1e6
}

fn bench_one(
    opts: &AgentBenchOptions,
    kind: &str,
    shape: &str,
    obs_dim: usize,
    action_dim: usize,
    gemm_size: usize,
) -> Result<AgentBenchEntry, AgentError> {
    // The reference right before the entry: load on the other core changes both alike.
    let large = MachineInfo::measure(gemm_size, 5).large_sgemm_gflops;
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let low = vec![-1.0; action_dim];
    let high = vec![1.0; action_dim];
    // Enough random transitions to sample from; the capacity does not change update cost.
    let fill = 5000;
    let mut obs = vec![0.0f32; obs_dim];
    let mut next = vec![0.0f32; obs_dim];
    let (timing, act_us, batch, bins, params) = match kind {
        "abq" | "bdq" => {
            let cfg = BranchingConfig {
                buffer_size: fill,
                ..BranchingConfig::default()
            };
            let agg = if kind == "abq" {
                Aggregation::Abq
            } else {
                Aggregation::Bdq
            };
            let mut a = BranchingAgent::new(&cfg, agg, obs_dim, &low, &high, &mut rng);
            let mut bins = vec![0u8; action_dim];
            for t in 0..fill {
                random_obs(&mut rng, &mut obs);
                random_obs(&mut rng, &mut next);
                bins.iter_mut()
                    .for_each(|b| *b = rng.gen_range(0..cfg.bins) as u8);
                a.buffer_mut().push_bins(
                    &obs,
                    &bins,
                    rng.gen_range(-1.0..1.0),
                    &next,
                    t % 100 == 99,
                );
            }
            let mut r2 = ChaCha8Rng::seed_from_u64(2);
            let timing = time_updates(opts, || a.train_step(&mut r2).map(|_| ()))?;
            let act = time_acts(opts, &mut a, obs_dim, action_dim);
            let params = crate::nn::Network::num_params(a.online());
            (timing, act, cfg.batch_size, Some(cfg.bins), params)
        }
        _ => {
            let p: ActorCriticParams = if kind == "td3" {
                (&Td3Config {
                    buffer_size: fill,
                    ..Td3Config::default()
                })
                    .into()
            } else {
                (&DdpgConfig {
                    buffer_size: fill,
                    ..DdpgConfig::default()
                })
                    .into()
            };
            let mut a = ActorCriticAgent::new(&p, obs_dim, &low, &high, &mut rng);
            let mut act = vec![0.0f32; action_dim];
            for t in 0..fill {
                random_obs(&mut rng, &mut obs);
                random_obs(&mut rng, &mut next);
                random_obs(&mut rng, &mut act);
                a.buffer_mut().push_continuous(
                    &obs,
                    &act,
                    rng.gen_range(-1.0..1.0),
                    &next,
                    t % 100 == 99,
                );
            }
            let mut r2 = ChaCha8Rng::seed_from_u64(2);
            let timing = time_updates(opts, || a.train_step(&mut r2).map(|_| ()))?;
            let act_us = time_acts(opts, &mut a, obs_dim, action_dim);
            let params = a.nets().num_params();
            (timing, act_us, p.batch_size, None, params)
        }
    };
    let (secs, flops) = (timing.best(), timing.flops);
    let slowest = timing.reps.iter().cloned().fold(0.0, f64::max);
    let gflops = flops / secs / 1e9;
    Ok(AgentBenchEntry {
        agent: kind.to_string(),
        shape: shape.to_string(),
        obs_dim,
        action_dim,
        bins,
        batch,
        params,
        updates_per_s: 1.0 / secs,
        ms_per_update: secs * 1e3,
        ms_per_update_reps: timing.reps.iter().map(|s| s * 1e3).collect(),
        cpu_ms_per_update: timing.cpu_secs.map(|s| s * 1e3),
        act_latency_us: act_us,
        flops_per_update: flops,
        gflops,
        large_gemm_gflops_here: large,
        fraction_of_large_gemm: gflops / large,
        spread: slowest / secs - 1.0,
    })
}

fn td3_training(hidden: &[usize], label: &str, steps: usize) -> Result<TrainRate, BenchError> {
    let mut env = env::make(
        "HalfCheetah-v4",
        &serde_json::Value::Null,
        &ModelSource::Embedded,
    )?;
    let spec = env.spec().clone();
    let start = 1000;
    let cfg = AgentConfig::Td3(Td3Config {
        actor_hidden: hidden.to_vec(),
        critic_hidden: hidden.to_vec(),
        start_steps: start,
        buffer_size: start + steps + spec.time_limit,
        ..Td3Config::default()
    });
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let mut agent = make_agent(
        &cfg,
        spec.obs_dim,
        &spec.action_low,
        &spec.action_high,
        &mut rng,
    )?;
    // Random start steps first (untimed), then whole training episodes timed.
    let mut done = 0;
    let mut episode_seed = 0;
    while done < start {
        done += run_episode(
            env.as_mut(),
            agent.as_mut(),
            true,
            Some(episode_seed),
            &mut rng,
        )?
        .length;
        episode_seed += 1;
    }
    let t = Instant::now();
    let mut timed = 0;
    while timed < steps {
        timed += run_episode(
            env.as_mut(),
            agent.as_mut(),
            true,
            Some(episode_seed),
            &mut rng,
        )?
        .length;
        episode_seed += 1;
    }
    Ok(TrainRate {
        label: label.to_string(),
        hidden: hidden.to_vec(),
        batch: Td3Config::default().batch_size,
        steps: timed,
        steps_per_s: timed as f64 / t.elapsed().as_secs_f64(),
    })
}

/// Runs the whole measurement.
pub fn run_agent_bench(opts: &AgentBenchOptions) -> Result<AgentBenchReport, BenchError> {
    if opts.updates == 0 || opts.acts == 0 || opts.gemm_size == 0 {
        return Err(BenchError::Options(
            "updates, acts and gemm_size must be >= 1".into(),
        ));
    }
    let machine = MachineInfo::measure(opts.gemm_size, 3);
    let mut entries = Vec::new();
    for (shape, obs_dim, action_dim) in [("HalfCheetah", 17, 6), ("Humanoid", 376, 17)] {
        for kind in ["abq", "bdq", "ddpg", "td3"] {
            if !opts.agents.is_empty() && !opts.agents.iter().any(|a| a == kind) {
                continue;
            }
            entries.push(bench_one(
                opts,
                kind,
                shape,
                obs_dim,
                action_dim,
                opts.gemm_size,
            )?);
        }
    }
    let mut td3 = Vec::new();
    if opts.td3_train_steps > 0 {
        td3.push(td3_training(
            &Td3Config::default().actor_hidden,
            "author 256-256",
            opts.td3_train_steps,
        )?);
        td3.push(td3_training(
            &[256, 128],
            "SB3-comparable 256-128",
            opts.td3_train_steps,
        )?);
    }
    Ok(AgentBenchReport {
        machine,
        entries,
        td3_training: td3,
    })
}

impl fmt::Display for AgentBenchReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "{}", self.machine.describe())?;
        writeln!(
            f,
            "| agent | shape | batch | params | updates/s | ms/update | CPU ms/update | act latency (us) | MFLOP/update | GFLOP/s | of large GEMM | spread |"
        )?;
        writeln!(f, "|---|---|---|---|---|---|---|---|---|---|---|---|")?;
        for e in &self.entries {
            writeln!(
                f,
                "| {} | {} ({} -> {}{}) | {} | {} | {:.0} | {:.3} | {} | {:.1} | {:.1} | {:.1} | {:.0}% of {:.0} | {:.0}% |",
                e.agent,
                e.shape,
                e.obs_dim,
                e.action_dim,
                e.bins.map(|b| format!(" x {b}")).unwrap_or_default(),
                e.batch,
                e.params,
                e.updates_per_s,
                e.ms_per_update,
                e.cpu_ms_per_update.map(|c| format!("{c:.3}")).unwrap_or_else(|| "-".into()),
                e.act_latency_us,
                e.flops_per_update / 1e6,
                e.gflops,
                100.0 * e.fraction_of_large_gemm,
                e.large_gemm_gflops_here,
                100.0 * e.spread
            )?;
        }
        if !self.td3_training.is_empty() {
            writeln!(
                f,
                "\nTD3 training on HalfCheetah-v4 (env + act + store + update per step):"
            )?;
            for t in &self.td3_training {
                writeln!(
                    f,
                    "  {} {:?}, batch {}: {:.0} env steps/s over {} steps",
                    t.label, t.hidden, t.batch, t.steps_per_s, t.steps
                )?;
            }
        }
        Ok(())
    }
}
