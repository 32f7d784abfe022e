//! `abq-bench bench agent`: update throughput, greedy-action latency and FLOP rate of
//! each agent on the HalfCheetah (17 -> 6 x 25) and Humanoid (376 -> 17 x 25) shapes,
//! next to a large GEMM measured in the same process (the machine's practical limit),
//! and TD3's end-to-end training rate on HalfCheetah-v4; then, per entry, where an update's
//! time goes (`nn::profile`) and its ceiling (the products replayed alone plus Adam's memory
//! floor). It lives in `experiment` because the TD3 training rate drives an env and an
//! agent together.

use crate::agent::replay::ReplayBuffer;
use crate::agent::{
    make_agent, make_agent_for, Agent, AgentConfig, AgentError, AgentKind, Td3Config,
};
use crate::bench::machine::{self, thread_cpu_ns, MachineInfo};
use crate::env::{self, EnvError, ModelSource};
use crate::nn::gemm;
use crate::nn::profile::{self, Section};
use crate::run::rollout::{run_episode, RolloutError};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use std::fmt;
use std::time::Instant;

/// What to measure: the options of `abq-bench bench agent`, whose defaults are these.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AgentBenchOptions {
    /// Timed updates per repetition of each (agent, shape).
    pub updates: usize,
    /// Timed repetitions per (agent, shape), at least 1 (the best is reported, with the
    /// spread).
    pub reps: usize,
    /// Untimed warm-up updates.
    pub warmup: usize,
    /// Timed greedy actions per (agent, shape).
    pub acts: usize,
    /// Side of the square reference GEMM.
    pub gemm_size: usize,
    /// Env steps of TD3 training timed on HalfCheetah-v4 (0 skips it).
    pub td3_train_steps: usize,
    /// Only these agents (empty: all).
    pub agents: Vec<AgentKind>,
    /// Only these network shapes (empty: both).
    pub shapes: Vec<BenchShape>,
}

impl Default for AgentBenchOptions {
    /// The defaults of the command line (which shows these).
    fn default() -> Self {
        AgentBenchOptions {
            updates: 300,
            reps: 3,
            warmup: 20,
            acts: 2000,
            gemm_size: 1024,
            td3_train_steps: 2000,
            agents: Vec::new(),
            shapes: Vec::new(),
        }
    }
}

/// The network shapes `bench agent` measures: the smallest and the largest paper env.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BenchShape {
    /// HalfCheetah-v4: 17 observations, 6 action dimensions.
    HalfCheetah,
    /// Humanoid-v4: 376 observations, 17 action dimensions.
    Humanoid,
}

impl BenchShape {
    /// Both shapes, smallest first.
    pub const ALL: [BenchShape; 2] = [BenchShape::HalfCheetah, BenchShape::Humanoid];

    /// `halfcheetah` or `humanoid`: the value of `bench agent --shape`.
    pub fn name(self) -> &'static str {
        match self {
            BenchShape::HalfCheetah => "halfcheetah",
            BenchShape::Humanoid => "humanoid",
        }
    }

    /// `HalfCheetah-v4: 17 observations, 6 action dimensions`: what the shape is.
    pub fn description(self) -> String {
        let env = self.env();
        format!(
            "{}: {} observations, {} action dimensions",
            env.id, env.obs_dim, env.action_dim
        )
    }

    /// The registered env whose dimensions this is.
    fn env(self) -> &'static env::registry::RegisteredEnv {
        match self {
            BenchShape::HalfCheetah => &env::registry::HALF_CHEETAH,
            BenchShape::Humanoid => &env::registry::HUMANOID,
        }
    }

    /// Label, observation length and action dimensions.
    fn dims(self) -> (&'static str, usize, usize) {
        let env = self.env();
        let label = env.id.split('-').next().expect("ids are Name-vN");
        (label, env.obs_dim, env.action_dim)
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
    pub agent: &'static str,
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
    /// Milliseconds per update the thread spent on a CPU (CLOCK_THREAD_CPUTIME_ID; robust to
    /// other processes sharing the cores, unlike the wall clock).
    pub cpu_ms_per_update: Option<f64>,
    /// Mean greedy-action latency in microseconds (batch 1 forward + arg-max/scale).
    pub act_latency_us: f64,
    /// Matrix-product FLOPs per update, counted by the GEMM wrapper (TD3: mean over the
    /// delayed-actor cycle).
    pub flops_per_update: f64,
    /// Achieved GFLOP/s of the matrix products over the whole update time.
    pub gflops: f64,
    /// The large-SGEMM rate measured just before and just after this entry (the better of
    /// the two, each the best of 5), GFLOP/s.
    pub large_gemm_gflops_here: f64,
    /// `gflops` over the large-GEMM rate measured around this entry: the figure to
    /// compare across machines and loads.
    pub fraction_of_large_gemm: f64,
    /// `gflops` over the CPU's multiply-add peak (`machine.fma_peak`): a fraction of the
    /// arithmetic limit, not of a library.
    pub fraction_of_cpu_peak: Option<f64>,
    /// `gflops` over the update's ceiling (`phases.ceiling_gflops`): how close the update is
    /// to doing nothing but its products (at their rate alone, on this backend) and Adam's
    /// memory traffic.
    pub fraction_of_ceiling: f64,
    /// Slowest over fastest repetition, minus 1 (the noise of this entry).
    pub spread: f64,
    /// Where the time of an update goes, from one more repetition with the phase clock on.
    pub phases: UpdateProfile,
}

/// Where an update's time goes, and what bounds it.
#[derive(Debug, Clone, Serialize)]
pub struct UpdateProfile {
    /// Share of the update's wall time in the matrix products, the backend's packing and C
    /// scaling included (the shares sum to 1).
    pub gemm: f64,
    /// Share in Adam steps.
    pub adam: f64,
    /// Share in minibatch sampling and gather.
    pub gather: f64,
    /// Share in target-network updates.
    pub target: f64,
    /// The rest: biases, activations, aggregation, losses, noise.
    pub other: f64,
    /// GFLOP/s of the products over their own time in the update: the ceiling of the
    /// update's rate if every other phase took no time.
    pub gemm_gflops: f64,
    /// `gemm_gflops` over the large-GEMM rate of the entry.
    pub gemm_fraction_of_large_gemm: f64,
    /// GFLOP/s of the same products replayed alone (`gemm::replay_products`): the caches
    /// to themselves, nothing between them.
    pub products_alone_gflops: f64,
    /// `products_alone_gflops` over the large-GEMM rate.
    pub products_alone_fraction_of_large_gemm: f64,
    /// Milliseconds of Adam per update, measured in the update.
    pub adam_ms: f64,
    /// Milliseconds that moving Adam's bytes takes at best (`adam::memory_floor_seconds`
    /// for the parameters stepped per update).
    pub adam_floor_ms: f64,
    /// GFLOP/s of an update that were only its products at their alone rate plus Adam at
    /// its memory floor: no implementation that issues these products to this BLAS, on this
    /// memory, does better.
    pub ceiling_gflops: f64,
    /// `ceiling_gflops` over the large-GEMM rate.
    pub ceiling_fraction_of_large_gemm: f64,
    /// `ceiling_gflops` over the CPU's multiply-add peak.
    pub ceiling_fraction_of_cpu_peak: Option<f64>,
}

/// One repetition of `step` with the phase clock on, then one update's products replayed
/// alone and Adam's memory floor.
fn profile_updates(
    opts: &AgentBenchOptions,
    mut step: impl FnMut() -> Result<(), AgentError>,
) -> Result<UpdateProfile, AgentError> {
    gemm::reset_flops();
    profile::set_enabled(true);
    let t = Instant::now();
    let ran = (0..opts.updates).try_for_each(|_| step());
    let total = t.elapsed().as_nanos() as f64;
    let ns = profile::totals();
    let stepped = profile::params_stepped() as f64 / opts.updates as f64;
    profile::set_enabled(false);
    ran?;
    let flops = gemm::flops() as f64 / opts.updates as f64;
    // Two updates: TD3's delayed actor steps every other one.
    const CYCLE: usize = 2;
    profile::set_recording(true);
    let ran = (0..CYCLE).try_for_each(|_| step());
    let products = profile::take_products();
    ran?;
    let alone = gemm::replay_products(&products, 20) / CYCLE as f64;
    let alone_flops = products
        .iter()
        .map(|p| 2.0 * (p.m * p.k * p.n) as f64)
        .sum::<f64>()
        / CYCLE as f64;
    let adam_floor = crate::nn::adam::memory_floor_seconds(stepped.round() as usize, 20);
    let share = |p: Section| ns[p as usize] as f64 / total;
    let gemm_gflops = flops / ns[Section::Gemm as usize] as f64 * opts.updates as f64;
    let products_alone_gflops = alone_flops / alone / 1e9;
    Ok(UpdateProfile {
        gemm: share(Section::Gemm),
        adam: share(Section::Adam),
        gather: share(Section::Gather),
        target: share(Section::Target),
        other: 1.0 - ns.iter().sum::<u64>() as f64 / total,
        gemm_gflops,
        products_alone_gflops,
        adam_ms: ns[Section::Adam as usize] as f64 / opts.updates as f64 / 1e6,
        adam_floor_ms: adam_floor * 1e3,
        ceiling_gflops: alone_flops / (alone + adam_floor) / 1e9,
        // Read against the entry's reference by `against`.
        gemm_fraction_of_large_gemm: f64::NAN,
        products_alone_fraction_of_large_gemm: f64::NAN,
        ceiling_fraction_of_large_gemm: f64::NAN,
        ceiling_fraction_of_cpu_peak: None,
    })
}

/// `profile` read against `large` GFLOP/s, once the entry's reference is known, and against
/// the CPU's `peak`.
fn against(profile: UpdateProfile, large: f64, peak: Option<f64>) -> UpdateProfile {
    UpdateProfile {
        ceiling_fraction_of_cpu_peak: peak.map(|p| profile.ceiling_gflops / p),
        gemm_fraction_of_large_gemm: profile.gemm_gflops / large,
        products_alone_fraction_of_large_gemm: profile.products_alone_gflops / large,
        ceiling_fraction_of_large_gemm: profile.ceiling_gflops / large,
        ..profile
    }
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

/// Random transitions for `bench_one` to sample from (bin indices below `bins` for the
/// branching agents, actions in [-1, 1) for DDPG/TD3).
fn fill_random(
    buffer: &mut ReplayBuffer,
    (obs_dim, action_dim): (usize, usize),
    n: usize,
    bins: Option<usize>,
    rng: &mut ChaCha8Rng,
) {
    let mut obs = vec![0.0f32; obs_dim];
    let mut next = vec![0.0f32; obs_dim];
    let mut bin = vec![0u8; action_dim];
    let mut act = vec![0.0f32; action_dim];
    for t in 0..n {
        random_obs(rng, &mut obs);
        random_obs(rng, &mut next);
        let terminated = t % 100 == 99;
        match bins {
            Some(k) => {
                bin.iter_mut().for_each(|b| *b = rng.gen_range(0..k) as u8);
                let r = rng.gen_range(-1.0..1.0);
                buffer.push_bins(&obs, &bin, r, &next, terminated);
            }
            None => {
                random_obs(rng, &mut act);
                let r = rng.gen_range(-1.0..1.0);
                buffer.push_continuous(&obs, &act, r, &next, terminated);
            }
        }
    }
}

/// The measured entry of `kind` on one shape.
fn bench_one(
    opts: &AgentBenchOptions,
    kind: AgentKind,
    shape: &str,
    obs_dim: usize,
    action_dim: usize,
    peak: Option<f64>,
) -> Result<AgentBenchEntry, AgentError> {
    // The reference right before the entry: load on the other core changes both alike.
    let large = machine::large_sgemm_gflops(opts.gemm_size, 5);
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    // Enough random transitions to sample from; the capacity does not change update cost.
    let fill = 5000;
    let mut cfg = kind.default_config();
    *cfg.replay_keys_mut().buffer_size = fill;
    let batch = *cfg.replay_keys_mut().batch_size;
    let (low, high) = (vec![-1.0; action_dim], vec![1.0; action_dim]);
    let mut a = make_agent(&cfg, obs_dim, &low, &high, &mut rng)?;
    fill_random(
        a.replay_mut(),
        (obs_dim, action_dim),
        fill,
        cfg.bins(),
        &mut rng,
    );
    let mut r2 = ChaCha8Rng::seed_from_u64(2);
    let timing = time_updates(opts, || a.train_step(&mut r2).map(|_| ()))?;
    let phases = profile_updates(opts, || a.train_step(&mut r2).map(|_| ()))?;
    let act_us = time_acts(opts, a.as_mut(), obs_dim, action_dim);
    // And right after: a burst of other load during one reference would otherwise pass
    // for a slow machine and flatter the ratio (seen here: 67 against 135 GFLOP/s).
    let after = machine::large_sgemm_gflops(opts.gemm_size, 5);
    let phases = against(phases, large.max(after), peak);
    let large = large.max(after);
    let (secs, flops) = (timing.best(), timing.flops);
    let slowest = timing.reps.iter().cloned().fold(0.0, f64::max);
    let gflops = flops / secs / 1e9;
    Ok(AgentBenchEntry {
        agent: kind.name(),
        shape: shape.to_string(),
        obs_dim,
        action_dim,
        bins: cfg.bins(),
        batch,
        params: a.num_params(),
        updates_per_s: 1.0 / secs,
        ms_per_update: secs * 1e3,
        ms_per_update_reps: timing.reps.iter().map(|s| s * 1e3).collect(),
        cpu_ms_per_update: timing.cpu_secs.map(|s| s * 1e3),
        act_latency_us: act_us,
        flops_per_update: flops,
        gflops,
        large_gemm_gflops_here: large,
        fraction_of_large_gemm: gflops / large,
        fraction_of_cpu_peak: peak.map(|p| gflops / p),
        fraction_of_ceiling: gflops / phases.ceiling_gflops,
        spread: slowest / secs - 1.0,
        phases,
    })
}

fn td3_training(hidden: &[usize], label: &str, steps: usize) -> Result<TrainRate, BenchError> {
    let mut env =
        env::registry::HALF_CHEETAH.make(&serde_json::Value::Null, &ModelSource::Embedded)?;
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
    let mut agent = make_agent_for(&cfg, spec.spaces(), &mut rng)?;
    // Random start steps first (untimed), then whole training episodes timed.
    let mut episode_seed = 0;
    let mut train_for = |steps: usize| -> Result<usize, RolloutError> {
        let mut done = 0;
        while done < steps {
            let seed = Some(episode_seed);
            done += run_episode(env.as_mut(), agent.as_mut(), true, seed, &mut rng)?.length;
            episode_seed += 1;
        }
        Ok(done)
    };
    train_for(start)?;
    let t = Instant::now();
    let timed = train_for(steps)?;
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
    for shape in BenchShape::ALL {
        if !(opts.shapes.is_empty() || opts.shapes.contains(&shape)) {
            continue;
        }
        let (shape, obs_dim, action_dim) = shape.dims();
        for kind in AgentKind::ALL {
            if opts.agents.is_empty() || opts.agents.contains(&kind) {
                let peak = machine.fma_peak.map(|p| p.gflops);
                entries.push(bench_one(opts, kind, shape, obs_dim, action_dim, peak)?);
            }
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

/// The machine line, then the head of a markdown table of `columns` (`a | b | c`): what
/// the reports of `bench agent` and `bench sweep` start with.
pub(super) fn write_report_head(
    f: &mut fmt::Formatter<'_>,
    machine: &MachineInfo,
    columns: &str,
) -> fmt::Result {
    writeln!(f, "{}", machine.describe())?;
    writeln!(f, "| {columns} |")?;
    writeln!(f, "|{}", "---|".repeat(columns.split(" | ").count()))
}

/// The columns of the `bench agent` table.
const AGENT_COLUMNS: &str = "agent | shape | batch | params | updates/s | ms/update | CPU ms/update | act latency (us) | MFLOP/update | GFLOP/s | of large GEMM | of CPU peak | of ceiling | spread";

/// The columns of the phase table.
const PHASE_COLUMNS: &str = "agent | shape | products | Adam | gather | target update | other | products' rate in the update | products alone | Adam ms (floor) | ceiling | ceiling, of CPU peak";

impl fmt::Display for AgentBenchReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_report_head(f, &self.machine, AGENT_COLUMNS)?;
        for e in &self.entries {
            writeln!(
                f,
                "| {} | {} ({} -> {}{}) | {} | {} | {:.0} | {:.3} | {} | {:.1} | {:.1} | {:.1} | {:.0}% of {:.0} | {} | {:.0}% | {:.0}% |",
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
                e.fraction_of_cpu_peak.map(|x| format!("{:.0}%", 100.0 * x)).unwrap_or_else(|| "-".into()),
                100.0 * e.fraction_of_ceiling,
                100.0 * e.spread
            )?;
        }
        writeln!(
            f,
            "\nWhere an update's time goes (one more repetition with the phase clock on), and its ceiling \
             (the products replayed alone plus Adam's memory floor), as shares of the large GEMM and of the CPU's peak:"
        )?;
        writeln!(f, "| {PHASE_COLUMNS} |")?;
        writeln!(f, "|{}", "---|".repeat(PHASE_COLUMNS.split(" | ").count()))?;
        for e in &self.entries {
            let p = &e.phases;
            let pc = |x: f64| format!("{:.0}%", 100.0 * x);
            writeln!(
                f,
                "| {} | {} | {} | {} | {} | {} | {} | {:.0} GFLOP/s, {} | {:.0} GFLOP/s, {} | {:.3} ({:.3}) | {:.0} GFLOP/s, {} | {} |",
                e.agent,
                e.shape,
                pc(p.gemm),
                pc(p.adam),
                pc(p.gather),
                pc(p.target),
                pc(p.other),
                p.gemm_gflops,
                pc(p.gemm_fraction_of_large_gemm),
                p.products_alone_gflops,
                pc(p.products_alone_fraction_of_large_gemm),
                p.adam_ms,
                p.adam_floor_ms,
                p.ceiling_gflops,
                pc(p.ceiling_fraction_of_large_gemm),
                p.ceiling_fraction_of_cpu_peak.map(pc).unwrap_or_else(|| "-".into())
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_shape_is_named_and_described_by_its_env() {
        let named: Vec<_> = BenchShape::ALL.iter().map(|s| s.name()).collect();
        assert_eq!(named, ["halfcheetah", "humanoid"]);
        assert_eq!(
            BenchShape::HalfCheetah.description(),
            "HalfCheetah-v4: 17 observations, 6 action dimensions"
        );
        assert_eq!(
            BenchShape::Humanoid.description(),
            "Humanoid-v4: 376 observations, 17 action dimensions"
        );
        for s in BenchShape::ALL {
            let (label, _, _) = s.dims();
            assert_eq!(label.to_ascii_lowercase(), s.name());
        }
    }
}
