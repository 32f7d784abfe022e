//! `bench env`, `bench agent`, `bench checkpoint` and `bench sweep`: throughput,
//! checkpoint cost and the projected cost of a sweep.

use abq_bench::agent::AgentKind;
use abq_bench::bench::agent::{AgentBenchOptions, BenchShape};
use abq_bench::bench::env::{bench_env, EnvBenches};
use abq_bench::bench::machine::MachineInfo;
use abq_bench::env::{self, ModelSource};
use abq_bench::run::options;
use abq_bench::sweep::config::Sweep;
use abq_bench::sweep::Selection;
use anyhow::Result;
use clap::builder::{PossibleValue, PossibleValuesParser, RangedU64ValueParser, TypedValueParser};
use clap::{Args, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Subcommand)]
pub enum BenchCommand {
    /// Env steps per second with random actions, next to raw physics in the same process.
    Env(BenchEnvArgs),
    /// Agent updates per second, greedy-action latency, FLOPs and GFLOP/s, next to a large
    /// GEMM measured in the same process.
    Agent(BenchAgentArgs),
    /// Checkpoint size, write and read time per job of an experiment file (seed 0),
    /// with the replay buffer as full as the job can make it.
    Checkpoint(BenchCheckpointArgs),
    /// Projected core-hours and wall time of an experiment file, from short timed windows
    /// of each (env, algo) at the file's settings; with --results, checked against the
    /// measured time of finished and running jobs.
    Sweep(BenchSweepArgs),
}

#[derive(Args)]
pub struct BenchSweepArgs {
    /// The experiment file.
    file: PathBuf,
    /// Only jobs whose `env/algo/seed-k` matches.
    #[arg(long)]
    only: Option<String>,
    /// Jobs at a time for the wall-time projection (default: the number of cores).
    #[arg(long)]
    jobs: Option<usize>,
    /// Results folder of this sweep: its jobs' measured times are set beside the projection.
    #[arg(long)]
    results: Option<PathBuf>,
    /// Timed training steps with updates per (env, algo).
    #[arg(long, default_value_t = 500, value_parser = at_least_one())]
    steps: usize,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

#[derive(Args)]
pub struct BenchCheckpointArgs {
    /// The experiment file (its seed-0 jobs are measured).
    #[arg(default_value = "experiments/paper.yaml")]
    file: PathBuf,
    /// Only jobs whose `env/algo/seed-k` matches.
    #[arg(long)]
    only: Option<String>,
    /// Scratch folder for the checkpoints (on the disk the results go to).
    #[arg(long, default_value = "target/bench-checkpoint")]
    scratch: PathBuf,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

#[derive(Args)]
pub struct BenchAgentArgs {
    /// Timed updates per repetition of each (agent, shape).
    #[arg(long, default_value_t = AgentBenchOptions::default().updates)]
    updates: usize,
    /// Timed repetitions per (agent, shape) (the best is reported, with the spread).
    #[arg(long, default_value_t = AgentBenchOptions::default().reps, value_parser = at_least_one())]
    reps: usize,
    /// Untimed warm-up updates.
    #[arg(long, default_value_t = AgentBenchOptions::default().warmup)]
    warmup: usize,
    /// Timed greedy actions per (agent, shape).
    #[arg(long, default_value_t = AgentBenchOptions::default().acts)]
    acts: usize,
    /// Side of the square reference GEMM.
    #[arg(long, default_value_t = AgentBenchOptions::default().gemm_size)]
    gemm_size: usize,
    /// Env steps of TD3 training timed on HalfCheetah-v4 (0 skips it).
    #[arg(long, default_value_t = AgentBenchOptions::default().td3_train_steps)]
    td3_train_steps: usize,
    /// Only these agents (default: all).
    #[arg(long = "agent", value_parser = agent_kinds())]
    agents: Vec<AgentKind>,
    /// Only these network shapes (default: both).
    #[arg(long = "shape", value_parser = bench_shapes())]
    shapes: Vec<BenchShape>,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

impl BenchAgentArgs {
    /// The library's options, as given.
    fn options(&self) -> AgentBenchOptions {
        AgentBenchOptions {
            updates: self.updates,
            reps: self.reps,
            warmup: self.warmup,
            acts: self.acts,
            gemm_size: self.gemm_size,
            td3_train_steps: self.td3_train_steps,
            agents: self.agents.clone(),
            shapes: self.shapes.clone(),
        }
    }
}

/// A parser of counts from 1: a count of 0 would silently run once (the timing loops
/// take at least one repetition), so it is refused at parse, exit 2.
fn at_least_one() -> RangedU64ValueParser<usize> {
    RangedU64ValueParser::<usize>::new().range(1..)
}

/// `--agent`'s parser: one of [`AgentKind::ALL`] by its name, each listed with its
/// description in `--help`.
fn agent_kinds() -> impl TypedValueParser<Value = AgentKind> {
    PossibleValuesParser::new(
        AgentKind::ALL.map(|k| PossibleValue::new(k.name()).help(k.description())),
    )
    .map(|name| AgentKind::named(&name).expect("the parser admits only the kinds' names"))
}

/// `--shape`'s parser: one of [`BenchShape::ALL`] by its name, each listed with its
/// description in `--help`.
fn bench_shapes() -> impl TypedValueParser<Value = BenchShape> {
    PossibleValuesParser::new(
        BenchShape::ALL.map(|s| PossibleValue::new(s.name()).help(s.description())),
    )
    .map(|name| {
        BenchShape::ALL
            .into_iter()
            .find(|s| s.name() == name)
            .expect("the parser admits only the names of BenchShape::ALL")
    })
}

#[derive(Args)]
pub struct BenchEnvArgs {
    /// Env steps per repetition.
    #[arg(long, default_value_t = 20_000, value_parser = at_least_one())]
    steps: usize,
    /// Alternating env/raw repetitions (the best of each is kept).
    #[arg(long, default_value_t = 3, value_parser = at_least_one())]
    reps: usize,
    /// Only these envs (default: all).
    #[arg(long = "env")]
    envs: Vec<String>,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

/// Runs one `bench` subcommand.
pub fn run(models: &ModelSource, command: BenchCommand) -> Result<ExitCode> {
    match command {
        BenchCommand::Env(a) => bench_envs(models, &a),
        BenchCommand::Agent(a) => bench_agents(&a),
        BenchCommand::Checkpoint(a) => bench_checkpoints(models, &a),
        BenchCommand::Sweep(a) => bench_sweep(models, &a),
    }
}

fn bench_envs(models: &ModelSource, a: &BenchEnvArgs) -> Result<ExitCode> {
    let ids: Vec<String> = if a.envs.is_empty() {
        env::ENV_IDS.iter().map(|s| s.to_string()).collect()
    } else {
        a.envs.clone()
    };
    let machine = MachineInfo::measure(1024, 3);
    let mut out = Vec::new();
    for id in &ids {
        out.push(bench_env(id, models, a.steps, a.reps)?);
    }
    if a.json {
        let v = serde_json::json!({ "machine": machine, "envs": out });
        outln!("{}", serde_json::to_string_pretty(&v)?)?;
    } else {
        outln!("{}", machine.describe())?;
        out!("{}", EnvBenches(&out))?;
    }
    Ok(ExitCode::SUCCESS)
}

fn bench_agents(a: &BenchAgentArgs) -> Result<ExitCode> {
    let opts = a.options();
    let gemm_size = opts.gemm_size;
    // Three n x n f32 matrices; past 16384 (3 GB) the reference GEMM is the benchmark.
    if gemm_size > 16384 {
        anyhow::bail!(
            "--gemm-size {gemm_size}: at most 16384 (three {gemm_size}x{gemm_size} f32 matrices would need {:.1} GB)",
            3.0 * 4.0 * (gemm_size as f64).powi(2) / 1e9
        );
    }
    let report = abq_bench::bench::agent::run_agent_bench(&opts)?;
    if a.json {
        outln!("{}", serde_json::to_string_pretty(&report)?)?;
    } else {
        out!("{report}")?;
    }
    Ok(ExitCode::SUCCESS)
}

fn bench_checkpoints(models: &ModelSource, a: &BenchCheckpointArgs) -> Result<ExitCode> {
    let sweep = Sweep::load_with(&a.file, models)?;
    let selection = Selection {
        lowest_seed: true,
        ..Selection::only(a.only.as_deref())
    };
    let jobs = selection.jobs(&sweep, &a.file)?;
    let every = options::checkpoint_every(None, sweep.checkpoint_every);
    let mut out = Vec::new();
    for j in &jobs {
        let b = abq_bench::bench::checkpoint::bench_checkpoint(j, models, &a.scratch)
            .map_err(|e| anyhow::anyhow!("{}: {e}", j.key()))?;
        if !a.json {
            let share = every.map_or("-".into(), |e| {
                format!("{:.2}%", 100.0 * b.write_seconds / e.as_secs_f64())
            });
            outln!(
                "{:<28} {:>9} transitions {:>9.1} MB  write {:>6.2} s  read {:>6.2} s  {share} of the checkpoint interval",
                b.job,
                b.transitions,
                b.bytes as f64 / 1e6,
                b.write_seconds,
                b.read_seconds
            )?;
        }
        out.push(b);
    }
    if a.json {
        outln!("{}", serde_json::to_string_pretty(&out)?)?;
    }
    Ok(ExitCode::SUCCESS)
}

fn bench_sweep(models: &ModelSource, a: &BenchSweepArgs) -> Result<ExitCode> {
    use abq_bench::bench::sweep::{self as sweep_bench, SweepBenchOptions};
    let sweep = Sweep::load_with(&a.file, models)?;
    let jobs = Selection::only(a.only.as_deref()).jobs(&sweep, &a.file)?;
    let mut opts = SweepBenchOptions {
        steps: a.steps,
        results: a.results.clone(),
        ..SweepBenchOptions::default()
    };
    if let Some(n) = a.jobs {
        if n == 0 {
            anyhow::bail!("--jobs must be at least 1");
        }
        opts.jobs = n;
    }
    // Each (env, algo) is timed with `opts.jobs` copies at once: their buffers must fit
    // together, as `run --jobs` checks, or the allocation aborts the process.
    let mut copies = Vec::new();
    for j in &jobs {
        if !copies
            .iter()
            .any(|c: &abq_bench::sweep::JobConfig| c.env == j.env && c.algo == j.algo)
        {
            copies.extend(std::iter::repeat_n(j.clone(), opts.jobs));
        }
    }
    if let Err(e) = abq_bench::sweep::config::check_memory(&copies, opts.jobs, models) {
        anyhow::bail!("{}: {e}", a.file.display());
    }
    let report = sweep_bench::bench_sweep(&sweep.name, &jobs, models, &opts)?;
    if a.json {
        outln!("{}", serde_json::to_string_pretty(&report)?)?;
    } else {
        out!("{report}")?;
    }
    Ok(ExitCode::SUCCESS)
}
