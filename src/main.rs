//! The abq-bench command line: parses arguments, calls the library, maps outcomes to
//! the exit codes of [`exit`]; every unusable input becomes exit 2 once, in `main`.

#[macro_use]
mod cli;

use abq_bench::bench::env::{bench_env, EnvBenches};
use abq_bench::bench::machine::MachineInfo;
use abq_bench::cluster::slurm::{self, SlurmOptions, SubmitError};
use abq_bench::env::{self, replay, tables, EnvInfo, ModelSource};
use abq_bench::report::{self, CheckOptions, Format, Normalization, ReportOptions};
use abq_bench::run::progress::{CliProgress, Mode};
use abq_bench::run::runner::{self, JobOutcome, RunOptions, StopReason, StopSignal};
use abq_bench::run::status;
use abq_bench::sweep::config::{parse_duration, Sweep};
use anyhow::{Context, Result};
use clap::{Args, Parser, Subcommand};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;
use std::time::Duration;

/// The exit codes of every command, in one place.
mod exit {
    /// Something ran and failed: a job, a regression check, a trace that does not conform.
    pub const FAILED: u8 = 1;
    /// Unusable input (file, option, folder): nothing ran.
    pub const UNUSABLE: u8 = 2;
    /// Stopped on purpose with work left, resumable (time budget, SIGTERM, --max-episodes).
    pub const STOPPED: u8 = 3;
    /// Stopped with work left that re-running as is will not resume: a checkpoint could
    /// not be written, or a job made no progress in several runs in a row.
    pub const STUCK: u8 = 4;
    /// Interrupted by Ctrl-C (128 + SIGINT, the shell's convention).
    pub const INTERRUPTED: u8 = 130;
}

#[derive(Parser)]
#[command(
    name = "abq-bench",
    version,
    about = "Benchmark harness for RL in large action spaces (ABQ, BDQ, DDPG, TD3 on Gymnasium v4)"
)]
struct Cli {
    /// Load the MuJoCo XML models from DIR instead of the copies embedded in the binary.
    #[arg(long, global = true, value_name = "DIR")]
    models: Option<PathBuf>,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Environments: list them, replay Gymnasium traces, score the random policy.
    #[command(subcommand)]
    Env(EnvCommand),
    /// Throughput benchmarks.
    #[command(subcommand)]
    Bench(BenchCommand),
    /// Run a YAML sweep: train and test every (env, algorithm, seed) job.
    Run(RunArgs),
    /// Check an experiment file without running it.
    Validate {
        /// The experiment file.
        file: PathBuf,
        /// Also list every job with its index (for `run --job-index`).
        #[arg(long)]
        jobs: bool,
    },
    /// The paper's Table 2 from a results folder, and its learning-curve plots.
    Report(ReportArgs),
    /// Regression gate: compare final test returns with a stored baseline.
    Check(CheckArgs),
    /// What every job of a results folder is doing, and what is left of the sweep.
    Status(StatusArgs),
    /// Load a finished job's agent and run greedy episodes (by default its own test
    /// episodes, which reproduce test.csv); optionally record a video.
    Play(PlayArgs),
    /// Write TensorBoard event files (`<job>/tb/`) for the finished jobs of a results
    /// folder from their train.csv and test.csv (e.g. the committed results/paper).
    Tensorboard {
        /// Results folder.
        dir: PathBuf,
    },
    /// Write (and with --submit, submit) a Slurm job array running the sweep's jobs not
    /// done yet, one job per task, into the same results folder as `run`.
    Slurm(SlurmArgs),
}

#[derive(Args)]
struct PlayArgs {
    /// A job folder: RESULTS/<env>/<algo>/seed-<k> (config.yaml and agent.safetensors).
    job_dir: PathBuf,
    /// Greedy episodes (default: the job's test episodes; 1 with --video).
    #[arg(long)]
    episodes: Option<usize>,
    /// Seed of the first reset (default: the job's test seed, which reproduces test.csv).
    #[arg(long)]
    seed: Option<u64>,
    /// Exit 1 unless the episodes reproduce test.csv bit for bit.
    #[arg(long, conflicts_with = "seed")]
    verify: bool,
    /// Record the episodes to FILE (.mp4 through ffmpeg, or .gif).
    #[arg(long, value_name = "FILE")]
    video: Option<PathBuf>,
    /// Frame size (default: Gymnasium's, 480x480 for MuJoCo, 600x400 BipedalWalker).
    #[arg(long, value_name = "WxH", value_parser = parse_size, requires = "video")]
    size: Option<(usize, usize)>,
    /// Frames per second of the video (default: the env's render_fps over --every).
    #[arg(long, requires = "video")]
    fps: Option<f64>,
    /// Keep every k-th frame only (smaller files).
    #[arg(long, value_name = "K", default_value_t = 1, requires = "video")]
    every: usize,
    /// Stop recording after N frames (the episodes still run to their end).
    #[arg(long, value_name = "N", requires = "video")]
    max_frames: Option<usize>,
}

/// `640x480` -> (640, 480).
fn parse_size(s: &str) -> Result<(usize, usize), String> {
    let bad = || format!("{s:?}: expected WIDTHxHEIGHT, e.g. 480x480");
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    let (w, h): (usize, usize) = (w.parse().map_err(|_| bad())?, h.parse().map_err(|_| bad())?);
    if w == 0 || h == 0 || w > 4096 || h > 4096 {
        return Err(format!("{s:?}: each side must be 1 to 4096 pixels"));
    }
    Ok((w, h))
}

#[derive(Args)]
struct StatusArgs {
    /// Results folder (as written by `abq-bench run`).
    dir: PathBuf,
    /// Where the checkpoints are, if `run --checkpoint-dir` put them elsewhere.
    #[arg(long, value_name = "DIR")]
    checkpoint_dir: Option<PathBuf>,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

#[derive(Args)]
struct SlurmArgs {
    /// The experiment file.
    file: PathBuf,
    /// Results folder (default: results/<name of the sweep>); the array is written to
    /// DIR/slurm/.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Only jobs whose `env/algo/seed-k` matches (as `run --only`).
    #[arg(long, value_name = "PATTERN")]
    only: Option<String>,
    #[command(flatten)]
    resources: slurm::Resources,
    /// Submit the array with sbatch and print its job id.
    #[arg(long)]
    submit: bool,
}

#[derive(Args)]
struct ReportArgs {
    /// Results folders (as written by `abq-bench run`); several are reported side by side
    /// in one table (e.g. `results/paper results/decqn`).
    #[arg(required = true, value_name = "DIR")]
    dirs: Vec<PathBuf>,
    /// Table format.
    #[arg(long, value_enum, default_value = "md")]
    format: Format,
    /// Also write one PNG per env (against episodes and against env steps) into DIR.
    #[arg(long, value_name = "DIR")]
    plots: Option<PathBuf>,
    /// Print the paper's published Table 2 numbers beside ours.
    #[arg(long)]
    paper: bool,
    /// Moving-average window of the plots, in episodes.
    #[arg(long, default_value_t = 100)]
    window: usize,
    /// Random-policy and reference scores for the normalised aggregates (default: the
    /// embedded results/normalization.yaml).
    #[arg(long, value_name = "FILE")]
    normalization: Option<PathBuf>,
}

#[derive(Args)]
struct CheckArgs {
    /// Results folder.
    dir: PathBuf,
    /// Baseline file (YAML list of {env, algo, seed, test_mean}, one per seed).
    #[arg(long, required_unless_present = "write_baseline")]
    baseline: Option<PathBuf>,
    /// The statistical gate's minimum effect δ: a cell regresses when the 95% interval of
    /// its normalised IQM difference lies below −δ (0: random policy, 1: the baseline's
    /// mean). Default: the baseline file's `min_effect`, else 0.1.
    #[arg(long, value_name = "DELTA", conflicts_with_all = ["exact", "rel_tol", "abs_tol"])]
    min_effect: Option<f64>,
    /// Random-policy scores for the normalisation (default: the embedded
    /// results/normalization.yaml).
    #[arg(long, value_name = "FILE")]
    normalization: Option<PathBuf>,
    /// Bit-for-bit equality of every baseline job's test mean (same binary, same machine
    /// kind) instead of the statistical gate.
    #[arg(long, conflicts_with_all = ["rel_tol", "abs_tol"])]
    exact: bool,
    /// Per-job tolerance mode: allowed drop relative to |baseline| (default 0 when only
    /// --abs-tol is given).
    #[arg(long)]
    rel_tol: Option<f64>,
    /// Per-job tolerance mode: allowed absolute drop (the larger of the two applies;
    /// default 0 when only --rel-tol is given).
    #[arg(long)]
    abs_tol: Option<f64>,
    /// Write a baseline from DIR's finished jobs to FILE instead of checking (with the
    /// random policy's return per env from the normalisation, and --min-effect if given).
    #[arg(long, value_name = "FILE")]
    write_baseline: Option<PathBuf>,
    /// Only jobs whose `env/algo/seed-k` matches, in the results and in the baseline
    /// (`*` wildcards, else substring; as `run --only`).
    #[arg(long, value_name = "PATTERN")]
    only: Option<String>,
    /// Print the verdicts as JSON.
    #[arg(long)]
    json: bool,
}

#[derive(Args)]
struct RunArgs {
    /// The experiment file (e.g. experiments/quick.yaml).
    file: PathBuf,
    /// Results folder (default: results/<name of the sweep>).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Jobs run at a time (default: the number of cores).
    #[arg(long)]
    jobs: Option<usize>,
    /// Only jobs whose `env/algo/seed-k` matches (`*` wildcards, else substring).
    #[arg(long)]
    only: Option<String>,
    /// Redo jobs that are done or were made by a different config.
    #[arg(long)]
    force: bool,
    /// No progress output, only failures and the final summary.
    #[arg(long)]
    quiet: bool,
    /// Do not save the trained agents' weights (agent.safetensors).
    #[arg(long)]
    no_weights: bool,
    /// Do not write the TensorBoard event files (`<job>/tb/`, on by default).
    #[arg(long)]
    no_tensorboard: bool,
    /// Stop every job at its next episode boundary once this much wall time is spent
    /// (`90s`, `45m`, `2h30m`), write checkpoints, exit 3; the next run resumes. Each job
    /// a run starts finishes at least one episode first, so every run makes progress.
    #[arg(long, value_name = "DURATION", value_parser = parse_duration, allow_hyphen_values = true)]
    max_time: Option<Duration>,
    /// Wall time between checkpoints of a running job (default: the file's
    /// `checkpoint_every`, else 10m; `0`: only when stopping).
    #[arg(long, value_name = "DURATION", value_parser = parse_duration, allow_hyphen_values = true)]
    checkpoint_every: Option<Duration>,
    /// Keep checkpoints under DIR/<env>/<algo>/seed-<k> instead of inside each job's folder.
    #[arg(long, value_name = "DIR")]
    checkpoint_dir: Option<PathBuf>,
    /// Run at most N episodes (training or test) of each job in this run, then checkpoint
    /// and exit 3.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..))]
    max_episodes: Option<u64>,
    /// Run only job K of the file (0-based, in `validate --jobs` order: env, then
    /// algorithm, then seed; --only does not renumber); a done job exits 0 at once.
    #[arg(long, value_name = "K", conflicts_with = "only")]
    job_index: Option<usize>,
}

#[derive(Subcommand)]
enum EnvCommand {
    /// Every env with obs dim, action dim, bounds, dt, time limit and |A| (the paper's Table 1).
    List {
        /// Bins per action dimension for |A|.
        #[arg(long, default_value_t = 25)]
        bins: usize,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// Replay Gymnasium traces as episodes and compare every field step by step.
    Replay {
        /// Trace files (JSON, as recorded by scripts/record_traces.py).
        #[arg(required = true)]
        traces: Vec<PathBuf>,
        /// Loosen every tolerance to at least this (relative to max(1, |expected|)).
        #[arg(long)]
        tolerance: Option<f64>,
        /// Print the report as JSON.
        #[arg(long)]
        json: bool,
    },
    /// The uniform random policy's mean return per env (the 0 of normalised scores).
    RandomScore(RandomScoreArgs),
}

#[derive(Args)]
struct RandomScoreArgs {
    /// Episodes per env.
    #[arg(long, default_value_t = 50)]
    episodes: usize,
    /// Seed of the first reset and of the actions.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Only these envs (default: all).
    #[arg(long = "env")]
    envs: Vec<String>,
    /// Gymnasium kwargs for every env, as JSON (e.g. '{"max_episode_steps": 200}',
    /// `gym.make`'s time limit); default: none.
    #[arg(long, value_name = "JSON")]
    kwargs: Option<String>,
    /// Store the scores in this normalisation file (its references are kept).
    #[arg(long, value_name = "FILE")]
    write: Option<PathBuf>,
}

#[derive(Subcommand)]
enum BenchCommand {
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
struct BenchSweepArgs {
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
    #[arg(long, default_value_t = 500)]
    steps: usize,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

#[derive(Args)]
struct BenchCheckpointArgs {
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
struct BenchAgentArgs {
    #[command(flatten)]
    opts: abq_bench::bench::agent::AgentBenchOptions,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

#[derive(Args)]
struct BenchEnvArgs {
    /// Env steps per repetition.
    #[arg(long, default_value_t = 20_000)]
    steps: usize,
    /// Alternating env/raw repetitions (the best of each is kept).
    #[arg(long, default_value_t = 3)]
    reps: usize,
    /// Only these envs (default: all).
    #[arg(long = "env")]
    envs: Vec<String>,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

fn models(cli_models: &Option<PathBuf>) -> ModelSource {
    cli_models.clone().map(ModelSource::Dir).unwrap_or_default()
}

fn env_list(models: &ModelSource, bins: usize, json: bool) -> Result<ExitCode> {
    if bins < 2 {
        anyhow::bail!("--bins must be at least 2, got {bins}");
    }
    let mut rows = Vec::new();
    for id in env::ENV_IDS {
        let e = env::make(id, &serde_json::Value::Null, models)
            .with_context(|| format!("making {id}"))?;
        rows.push(EnvInfo::of(e.spec(), bins));
    }
    if json {
        outln!("{}", serde_json::to_string_pretty(&rows)?)?;
    } else {
        out!("{}", tables::EnvList { rows: &rows, bins })?;
    }
    Ok(ExitCode::SUCCESS)
}

fn env_replay(
    models: &ModelSource,
    traces: &[PathBuf],
    tolerance: Option<f64>,
    json: bool,
) -> Result<ExitCode> {
    let tol = match tolerance {
        Some(t) if !(t >= 0.0 && t.is_finite()) => {
            anyhow::bail!("--tolerance must be a finite number >= 0, got {t}")
        }
        Some(t) => replay::Tolerance::loosened(t),
        None => replay::Tolerance::default(),
    };
    // A trace that cannot be replayed is reported, and the others still are.
    let mut reports = Vec::new();
    let mut unusable = 0;
    for path in traces {
        match replay::replay_file(path, models, tol) {
            Ok(r) => reports.push(r),
            Err(e) => {
                errln!("error: {e}");
                unusable += 1;
            }
        }
    }
    let all_ok = reports.iter().all(|r| r.conforms());
    if json {
        outln!(
            "{}",
            serde_json::to_string_pretty(
                &serde_json::json!({ "tolerance": tol, "conforms": all_ok, "traces": reports })
            )?
        )?;
    } else {
        let text = tables::ReplayReports {
            reports: &reports,
            tol,
        };
        out!("{text}")?;
    }
    Ok(if unusable > 0 {
        errln!(
            "{unusable} of {} traces could not be replayed",
            traces.len()
        );
        ExitCode::from(exit::UNUSABLE)
    } else if all_ok {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(exit::FAILED)
    })
}

fn random_score(models: &ModelSource, a: &RandomScoreArgs) -> Result<ExitCode> {
    if a.episodes == 0 {
        anyhow::bail!("--episodes must be at least 1");
    }
    let ids: Vec<String> = if a.envs.is_empty() {
        env::ENV_IDS.iter().map(|s| s.to_string()).collect()
    } else {
        a.envs.clone()
    };
    let kwargs: serde_json::Value = match &a.kwargs {
        None => serde_json::Value::Null,
        Some(text) => serde_json::from_str(text)
            .map_err(|e| anyhow::anyhow!("--kwargs {text:?}: not JSON: {e}"))?,
    };
    let mut scores = Vec::new();
    for id in &ids {
        match env::random_policy::random_score(id, &kwargs, a.episodes, a.seed, models) {
            Ok(s) => scores.push(s),
            Err(e) => {
                anyhow::bail!("{e}");
            }
        }
    }
    out!("{}", tables::RandomScores(&scores))?;
    let Some(path) = &a.write else {
        return Ok(ExitCode::SUCCESS);
    };
    let mut norm = if path.exists() {
        Normalization::load(path)?
    } else {
        Normalization {
            random_command: String::new(),
            random_policy: String::new(),
            envs: Vec::new(),
        }
    };
    let mut only: String = a.envs.iter().map(|e| format!(" --env {e}")).collect();
    if let Some(k) = &a.kwargs {
        only.push_str(&format!(" --kwargs '{k}'"));
    }
    norm.random_command = format!(
        "abq-bench env random-score --episodes {} --seed {}{only} --write {}",
        a.episodes,
        a.seed,
        path.display()
    );
    let kwargs_text = match &a.kwargs {
        None => "default env kwargs".to_string(),
        Some(k) => format!("env kwargs {k}"),
    };
    norm.random_policy = format!(
        "uniform random actions in the action bounds, {kwargs_text}; {} episodes per \
         env, the first reset seeded with {} (later resets continue the env's RNG), actions \
         from ChaCha8 seeded with {}",
        a.episodes, a.seed, a.seed
    );
    for s in &scores {
        norm.set_random(&s.env, s.mean, s.std, s.returns.len());
    }
    if let Err(e) = norm.save(path) {
        anyhow::bail!("{e}");
    }
    outln!("wrote {}", path.display())?;
    Ok(ExitCode::SUCCESS)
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
        out.push(bench_env(id, models, a.steps.max(1), a.reps)?);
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

fn validate(models: &ModelSource, file: &std::path::Path, list: bool) -> Result<ExitCode> {
    match Sweep::load_with(file, models) {
        Ok(s) => {
            if list {
                for (i, j) in s.jobs.iter().enumerate() {
                    outln!("{i}\t{}\t{}", j.key(), j.hash())?;
                }
            }
            let envs: std::collections::BTreeSet<&str> =
                s.jobs.iter().map(|j| j.env.as_str()).collect();
            let algos: std::collections::BTreeSet<&str> =
                s.jobs.iter().map(|j| j.algo.as_str()).collect();
            let episodes: usize = s
                .jobs
                .iter()
                .map(|j| j.train_episodes + j.test_episodes)
                .sum();
            let seeds: std::collections::BTreeSet<u64> = s.jobs.iter().map(|j| j.seed).collect();
            outln!(
                "{}: valid; sweep '{}' has {} jobs ({} envs, {} algorithms, {} seeds), {} episodes in all",
                file.display(),
                s.name,
                s.jobs.len(),
                envs.len(),
                algos.len(),
                seeds.len(),
                episodes
            )?;
            Ok(ExitCode::SUCCESS)
        }
        Err(e) => Err(e.into()),
    }
}

fn run_sweep(models: ModelSource, a: &RunArgs) -> Result<ExitCode> {
    if a.jobs == Some(0) {
        anyhow::bail!("--jobs 0: at least one job must run at a time");
    }
    if a.only.as_deref().is_some_and(|p| p.trim().is_empty()) {
        anyhow::bail!("--only '': empty pattern (give a pattern such as 'Ant-v4/*', or leave --only out to run every job)");
    }
    if a.max_time.is_some_and(|t| t.is_zero()) {
        anyhow::bail!("--max-time 0: no time to run anything (leave --max-time out for no budget)");
    }
    let sweep = Sweep::load_with(&a.file, &models)?;
    let jobs = match (&a.only, a.job_index) {
        (Some(p), _) => sweep.filter(p),
        (None, Some(k)) => match sweep.jobs.get(k) {
            Some(j) => vec![j.clone()],
            None => {
                anyhow::bail!(
                    "--job-index {k}: {} has {} jobs (0..{})",
                    a.file.display(),
                    sweep.jobs.len(),
                    sweep.jobs.len().saturating_sub(1)
                );
            }
        },
        (None, None) => sweep.jobs.clone(),
    };
    if jobs.is_empty() {
        anyhow::bail!(
            "no job of {} matches --only {:?}",
            a.file.display(),
            a.only.as_deref().unwrap_or("")
        );
    }
    let cores = std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1);
    let mut opts = RunOptions::new(
        a.out
            .clone()
            .unwrap_or_else(|| PathBuf::from("results").join(&sweep.name)),
        models,
    );
    opts.jobs = a.jobs.unwrap_or(cores);
    opts.force = a.force;
    opts.save_weights = !a.no_weights;
    opts.tensorboard = !a.no_tensorboard;
    opts.checkpoint_dir = a.checkpoint_dir.clone();
    opts.max_episodes = a.max_episodes.map(|n| n as usize);
    opts.checkpoint_every = match (a.checkpoint_every, sweep.checkpoint_every) {
        (Some(d), _) => (!d.is_zero()).then_some(d),
        (None, Some(from_file)) => from_file,
        (None, None) => Some(runner::DEFAULT_CHECKPOINT_EVERY),
    };
    if let Err(e) = abq_bench::sweep::config::check_memory(&jobs, opts.jobs, &opts.models) {
        anyhow::bail!("{}: {e}", a.file.display());
    }
    let planned = match runner::plan(&jobs, &opts) {
        Ok(p) => p,
        Err(e) => {
            anyhow::bail!("cannot run into {}:\n{e}", opts.out.display());
        }
    };
    if let Err(e) = status::record_jobs(&opts.out, &sweep.jobs) {
        anyhow::bail!("cannot write into {}: {e}", opts.out.display());
    }
    let stop = Arc::new(match a.max_time {
        Some(t) => StopSignal::with_budget(t),
        None => StopSignal::new(),
    });
    watch_signals(stop.clone())?;
    let mode = if a.quiet {
        Mode::Quiet
    } else if std::io::stderr().is_terminal() {
        Mode::Bars
    } else {
        Mode::Lines
    };
    let progress = CliProgress::new(mode, opts.jobs, Duration::from_secs(10));
    let outcome = runner::run(&planned, &opts, &progress, &stop);
    progress.finish();
    Ok(summarise(&sweep.name, &opts, &outcome))
}

/// SIGTERM or SIGHUP: stop at the next episode boundary with checkpoints (exit 3).
/// Ctrl-C: the same, exit 130; a second Ctrl-C leaves at once (every file is written atomically, so
/// nothing is torn either way; the jobs resume from their last checkpoints).
fn watch_signals(stop: Arc<StopSignal>) -> Result<()> {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
    let mut signals = signal_hook::iterator::Signals::new([SIGINT, SIGTERM, SIGHUP])
        .context("installing the signal handlers")?;
    std::thread::spawn(move || {
        let mut interrupts = 0;
        for sig in signals.forever() {
            // A closed terminal (SIGHUP) is a request to terminate like SIGTERM.
            if sig == SIGTERM || sig == SIGHUP {
                let name = if sig == SIGTERM { "SIGTERM" } else { "SIGHUP" };
                errln!("\n{name}: stopping every job at its next episode boundary, writing checkpoints");
                stop.request(StopReason::Terminated);
                continue;
            }
            interrupts += 1;
            if interrupts > 1 {
                // `_exit`, not `std::process::exit`: the latter runs the C libraries'
                // exit handlers (MuJoCo's, OpenBLAS's buffers) under the workers still
                // stepping and updating, which crashed the process (SIGSEGV) instead of
                // leaving with 130.
                signal_hook::low_level::exit(exit::INTERRUPTED.into());
            }
            errln!("\ninterrupt: stopping after the current episodes, writing checkpoints (Ctrl-C again to quit now)");
            stop.request(StopReason::Interrupted);
        }
    });
    Ok(())
}

/// Prints what happened and picks the exit code: 130 interrupted, 1 a job failed, 3
/// stopped with work left, 2 nothing could run (every job busy or conflicting), else 0.
fn summarise(name: &str, opts: &RunOptions, outcome: &runner::SweepOutcome) -> ExitCode {
    let count = |f: fn(&JobOutcome) -> bool| outcome.count(f);
    let done = count(|o| matches!(o, JobOutcome::Done(_)));
    let skipped = count(|o| matches!(o, JobOutcome::Skipped(_)));
    let failed = count(|o| matches!(o, JobOutcome::Failed(_)));
    let stopped = count(|o| matches!(o, JobOutcome::Stopped { .. }));
    let not_started = count(|o| matches!(o, JobOutcome::NotStarted));
    let busy = count(|o| matches!(o, JobOutcome::Busy(_) | JobOutcome::Conflict(_)));
    let mut stuck = 0;
    for (key, o) in &outcome.jobs {
        match o {
            JobOutcome::Failed(f) => errln!("failed: {key}: {}", f.error),
            JobOutcome::Busy(who) => errln!("busy: {key}: being run by {who}; skipped"),
            JobOutcome::Conflict(e) => errln!("skipped: {key}: {e}"),
            JobOutcome::Stopped {
                episode,
                of,
                checkpoint: false,
                ..
            } => {
                stuck += 1;
                errln!("stopped: {key} at episode {episode} of {of} WITHOUT a checkpoint (see the note above): it starts over next time");
            }
            JobOutcome::Stopped { stalled_runs, .. } if *stalled_runs >= runner::STALL_LIMIT => {
                stuck += 1;
                errln!("stopped: {key} made no progress in {stalled_runs} runs in a row: each run's time (--max-time, or the Slurm allocation's --time less --grace) ends before it can load its checkpoint and finish one episode; give it more time");
            }
            _ => {}
        }
    }
    sayln!("{name}: {done} done, {skipped} skipped (already done), {failed} failed, {stopped} stopped, {not_started} not started, {busy} busy; results in {}", opts.out.display());
    let left = stopped + not_started;
    if outcome.stopped == Some(StopReason::Interrupted) {
        sayln!("interrupted: re-run the same command to resume the {left} unfinished jobs");
        return ExitCode::from(exit::INTERRUPTED);
    }
    if failed > 0 {
        return ExitCode::from(exit::FAILED);
    }
    if stuck > 0 {
        return ExitCode::from(exit::STUCK);
    }
    if left > 0 {
        let why = match outcome.stopped {
            Some(StopReason::TimeBudget) => "time budget spent",
            Some(StopReason::Terminated) => "signal to terminate",
            _ => "episode budget reached",
        };
        let (train_left, test_left) = outcome
            .jobs
            .iter()
            .map(|(_, o)| match o {
                JobOutcome::Stopped {
                    episode,
                    of,
                    test_episode,
                    tests_of,
                    ..
                } => (of - episode, tests_of - test_episode),
                _ => (0, 0),
            })
            .fold((0, 0), |a, b| (a.0 + b.0, a.1 + b.1));
        sayln!("stopped ({why}), resumable: {stopped} jobs stopped with {train_left} training and {test_left} test episodes left, {not_started} not started; re-run the same command to continue (`abq-bench status {}` shows where each is)", opts.out.display());
        return ExitCode::from(exit::STOPPED);
    }
    if busy > 0 && done + skipped == 0 {
        errln!("error: none of the jobs could run: all are busy or conflicting");
        return ExitCode::from(exit::UNUSABLE);
    }
    ExitCode::SUCCESS
}

fn play_cmd(models: &ModelSource, a: &PlayArgs) -> Result<ExitCode> {
    use abq_bench::play::{
        self, Job, PlayError, PlayOptions, Recorder, Reproduction, VideoOptions,
    };
    if let Some(path) = &a.video {
        play::video::Format::of(path).map_err(anyhow::Error::msg)?;
    }
    let mut job = Job::open(&a.job_dir, models)?;
    let episodes = a.episodes.unwrap_or(match a.video {
        Some(_) => 1,
        None => job.cfg.test_episodes,
    });
    if episodes == 0 {
        anyhow::bail!("--episodes must be at least 1");
    }
    if a.fps.is_some_and(|f| !(f.is_finite() && f > 0.0)) {
        anyhow::bail!("--fps must be a positive number");
    }
    if a.every == 0 {
        anyhow::bail!("--every must be at least 1");
    }
    let opts = PlayOptions {
        episodes,
        seed: a.seed.unwrap_or(job.test_seed()),
    };
    let mut recorder = match &a.video {
        None => None,
        Some(path) => {
            let v = VideoOptions {
                path: path.clone(),
                size: a.size,
                fps: a.fps,
                every: a.every,
                max_frames: a.max_frames,
            };
            match Recorder::new(&job, &v, models) {
                Ok(r) => Some(r),
                Err(e) => {
                    errln!("error: {e}");
                    return Ok(ExitCode::from(exit::FAILED));
                }
            }
        }
    };
    let (env, algo, seed) = (job.cfg.env.clone(), job.cfg.algo.clone(), job.cfg.seed);
    outln!(
        "{env} {algo} seed {seed}: {episodes} greedy episodes from env seed {}",
        opts.seed
    )?;
    outln!("episode,return,length")?;
    let played = play::play(&mut job, &opts, models, recorder.as_mut(), |row| {
        let _ = outln!("{},{},{}", row.episode, row.ret, row.length);
    });
    let rows = match played {
        Ok(rows) => rows,
        Err(e @ (PlayError::Episode { .. } | PlayError::Video(_))) => {
            errln!("error: {e}");
            return Ok(ExitCode::from(exit::FAILED));
        }
        Err(e) => return Err(e.into()),
    };
    let mean = rows.iter().map(|r| r.ret).sum::<f64>() / rows.len() as f64;
    outln!("mean return {mean:.3} over {} episodes", rows.len())?;
    if let Some(r) = recorder.as_mut() {
        let name = r.renderer_name();
        match r.finish() {
            Ok((path, frames)) => errln!("video: {} ({frames} frames, {name})", path.display()),
            Err(e) => {
                errln!("error: {e}");
                return Ok(ExitCode::from(exit::FAILED));
            }
        }
    }
    match play::compare(&job, &opts, &rows) {
        Reproduction::Same { episodes } => {
            outln!(
                "test.csv reproduced: {episodes} of {episodes} returns and lengths bit for bit"
            )?;
        }
        Reproduction::Differs {
            episode,
            played,
            recorded,
        } => {
            let msg = format!(
                "differs from test.csv at episode {episode}: return {} length {} here, {} and {} there (a binary built with another matrix backend, or another CPU kind, rounds differently: see summary.json)",
                played.0, played.1, recorded.0, recorded.1
            );
            if a.verify {
                errln!("error: {msg}");
                return Ok(ExitCode::from(exit::FAILED));
            }
            errln!("note: {msg}");
        }
        Reproduction::NotCompared(why) if a.verify => {
            errln!("error: cannot verify: {why}");
            return Ok(ExitCode::from(exit::FAILED));
        }
        Reproduction::NotCompared(_) => {}
    }
    Ok(ExitCode::SUCCESS)
}

fn status_cmd(a: &StatusArgs) -> Result<ExitCode> {
    match status::status(&a.dir, a.checkpoint_dir.as_deref()) {
        Ok(r) => {
            if a.json {
                outln!("{}", serde_json::to_string_pretty(&r)?)?;
            } else {
                out!("{}", r.render())?;
            }
            Ok(ExitCode::SUCCESS)
        }
        Err(e) => Err(e.into()),
    }
}

fn report_cmd(a: &ReportArgs) -> Result<ExitCode> {
    if a.window == 0 {
        anyhow::bail!("--window must be at least 1");
    }
    let opts = ReportOptions {
        format: a.format,
        paper: a.paper,
        plots: a.plots.clone(),
        window: a.window,
        normalization: a.normalization.clone(),
    };
    match report::report_many(&a.dirs, &opts) {
        Ok(out) => {
            out!("{}", out.text)?;
            for p in &out.plots {
                errln!("plot: {}", p.display());
            }
            for n in &out.notes {
                errln!("note: {n}");
            }
            Ok(ExitCode::SUCCESS)
        }
        Err(e) => Err(e.into()),
    }
}

fn check_cmd(a: &CheckArgs) -> Result<ExitCode> {
    use abq_bench::sweep::config::matches_pattern;
    if a.only.as_deref().is_some_and(|p| p.trim().is_empty()) {
        anyhow::bail!("--only '': empty pattern (give a pattern such as 'Pendulum-v1/*', or leave --only out to check every job)");
    }
    let selected = |env: &str, algo: &str, seed: u64| {
        a.only
            .as_deref()
            .is_none_or(|p| matches_pattern(&format!("{env}/{algo}/seed-{seed}"), p))
    };
    let norm = match &a.normalization {
        Some(p) => Normalization::load(p)?,
        None => Normalization::embedded()?,
    };
    let mut jobs = abq_bench::results::scan(&a.dir)?;
    jobs.retain(|j| selected(&j.env, &j.algo, j.seed));
    if let Some(out) = &a.write_baseline {
        let mut baseline = report::baseline_from(&jobs);
        baseline.min_effect = a.min_effect;
        for e in &baseline.entries {
            if let Some(n) = norm.envs.iter().find(|n| n.env == e.env) {
                baseline.random.insert(e.env.clone(), n.random);
            }
        }
        return match baseline.save(out) {
            Ok(()) => {
                outln!("wrote baseline {} from {}", out.display(), a.dir.display())?;
                Ok(ExitCode::SUCCESS)
            }
            Err(e) => Err(e.into()),
        };
    }
    let Some(baseline_path) = &a.baseline else {
        anyhow::bail!("--baseline FILE is required");
    };
    let mut baseline = report::Baseline::load(baseline_path)?;
    baseline
        .entries
        .retain(|e| selected(&e.env, &e.algo, e.seed));
    if baseline.entries.is_empty() {
        anyhow::bail!(
            "--only {:?}: no job of the baseline {} matches",
            a.only.as_deref().unwrap_or(""),
            baseline_path.display()
        );
    }
    let (regressed, table, json) = if a.exact {
        let r = report::check_exact(&jobs, &baseline);
        (r.regressed(), r.render_table(), r.to_json())
    } else if a.rel_tol.is_some() || a.abs_tol.is_some() {
        let opts = CheckOptions::new(a.rel_tol.unwrap_or(0.0), a.abs_tol.unwrap_or(0.0))
            .map_err(anyhow::Error::msg)?;
        let r = report::check(&jobs, &baseline, &opts);
        (r.regressed(), r.render_table(), r.to_json())
    } else {
        let delta = a
            .min_effect
            .or(baseline.min_effect)
            .unwrap_or(report::DEFAULT_MIN_EFFECT);
        if !(delta.is_finite() && delta >= 0.0) {
            anyhow::bail!("--min-effect: expected a finite number >= 0, found {delta}");
        }
        let r = report::gate(
            &jobs,
            &baseline,
            &norm,
            delta,
            &report::Bootstrap::default(),
        );
        (r.regressed(), r.render_table(), r.to_json())
    };
    if a.json {
        out!("{json}")?;
    } else {
        out!("{table}")?;
    }
    Ok(if regressed {
        ExitCode::from(exit::FAILED)
    } else {
        ExitCode::SUCCESS
    })
}

/// An absolute form of `p` (made absolute against the working directory; not resolved).
fn absolute(p: &std::path::Path) -> Result<PathBuf> {
    std::path::absolute(p).with_context(|| format!("making {} absolute", p.display()))
}

fn slurm_cmd(cli_models: &Option<PathBuf>, a: &SlurmArgs) -> Result<ExitCode> {
    let bytes = match std::fs::read(&a.file) {
        Ok(b) => b,
        Err(e) => {
            anyhow::bail!("{}: cannot read: {e}", a.file.display());
        }
    };
    let sweep = Sweep::load_with(&a.file, &models(cli_models))?;
    let out = a
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("results").join(&sweep.name));
    let opts = SlurmOptions {
        file: std::fs::canonicalize(&a.file)
            .with_context(|| format!("resolving {}", a.file.display()))?,
        out: absolute(&out)?,
        binary: std::env::current_exe().context("finding the abq-bench binary")?,
        models_dir: cli_models.as_deref().map(absolute).transpose()?,
        only: a.only.clone(),
        resources: a.resources.clone(),
    };
    let plan = slurm::plan(&sweep, &bytes, &opts)?;
    let written = slurm::write(&plan, &opts)?;
    let queued = plan.queued().count();
    let done = plan
        .rows
        .iter()
        .filter(|r| r.state == slurm::TaskState::Done)
        .count();
    outln!(
        "{}: {} jobs in the file, {done} done, {queued} to run; task index -> job in {}",
        sweep.name,
        plan.rows.len(),
        written.jobs_tsv.display()
    )?;
    let Some(script) = written.script else {
        outln!("nothing to submit: every selected job is done")?;
        return Ok(ExitCode::SUCCESS);
    };
    if let Some(big) = plan.largest() {
        let explained = if a.resources.mem_mib.is_some() {
            "as given".to_string()
        } else {
            format!(
                "the largest job, {}: {} replay buffer + {} networks + base and margin",
                big.config.key(),
                abq_bench::agent::memory::human_bytes(big.memory.buffer_bytes),
                abq_bench::agent::memory::human_bytes(big.memory.nets_bytes)
            )
        };
        outln!("memory per task: {}M ({explained})", plan.mem_mib)?;
    }
    outln!("wrote {}", script.display())?;
    if !a.submit {
        outln!("submit with: sbatch {}", script.display())?;
        return Ok(ExitCode::SUCCESS);
    }
    match slurm::submit(&script) {
        Ok(id) => {
            outln!(
                "submitted array {id} ({queued} tasks); logs in {}",
                written.logs.display()
            )?;
            outln!(
                "watch with: squeue -j {id}   or   abq-bench status {}",
                opts.out.display()
            )?;
            Ok(ExitCode::SUCCESS)
        }
        Err(e @ SubmitError::Missing) => Err(e.into()),
        Err(e) => {
            errln!("error: {e}");
            Ok(ExitCode::from(exit::FAILED))
        }
    }
}

fn bench_agents(a: &BenchAgentArgs) -> Result<ExitCode> {
    let gemm_size = a.opts.gemm_size;
    // Three n x n f32 matrices; past 16384 (3 GB) the reference GEMM is the benchmark.
    if gemm_size > 16384 {
        anyhow::bail!(
            "--gemm-size {gemm_size}: at most 16384 (three {gemm_size}x{gemm_size} f32 matrices would need {:.1} GB)",
            3.0 * 4.0 * (gemm_size as f64).powi(2) / 1e9
        );
    }
    let report = abq_bench::bench::agent::run_agent_bench(&a.opts)?;
    if a.json {
        outln!("{}", serde_json::to_string_pretty(&report)?)?;
    } else {
        out!("{report}")?;
    }
    Ok(ExitCode::SUCCESS)
}

fn bench_checkpoints(models: &ModelSource, a: &BenchCheckpointArgs) -> Result<ExitCode> {
    let sweep = Sweep::load_with(&a.file, models)?;
    let min_seed = sweep.jobs.iter().map(|j| j.seed).min().unwrap_or(0);
    let jobs: Vec<_> = sweep
        .jobs
        .iter()
        .filter(|j| j.seed == min_seed)
        .filter(|j| {
            a.only
                .as_deref()
                .is_none_or(|p| abq_bench::sweep::config::matches_pattern(&j.key(), p))
        })
        .collect();
    let every = sweep
        .checkpoint_every
        .unwrap_or(Some(runner::DEFAULT_CHECKPOINT_EVERY));
    let mut out = Vec::new();
    for j in jobs {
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
    let jobs = match &a.only {
        Some(p) => sweep.filter(p),
        None => sweep.jobs.clone(),
    };
    if jobs.is_empty() {
        anyhow::bail!(
            "no job of {} matches --only {:?}",
            a.file.display(),
            a.only.as_deref().unwrap_or("")
        );
    }
    let mut opts = SweepBenchOptions {
        steps: a.steps.max(1),
        results: a.results.clone(),
        ..SweepBenchOptions::default()
    };
    if let Some(n) = a.jobs {
        if n == 0 {
            anyhow::bail!("--jobs must be at least 1");
        }
        opts.jobs = n;
    }
    let report = sweep_bench::bench_sweep(&sweep.name, &jobs, models, &opts)
        .map_err(|e| anyhow::anyhow!(e))?;
    if a.json {
        outln!("{}", serde_json::to_string_pretty(&report)?)?;
    } else {
        out!("{report}")?;
    }
    Ok(ExitCode::SUCCESS)
}

fn run(cli: Cli) -> Result<ExitCode> {
    let models = models(&cli.models);
    match cli.command {
        Command::Env(EnvCommand::List { bins, json }) => env_list(&models, bins, json),
        Command::Env(EnvCommand::Replay {
            traces,
            tolerance,
            json,
        }) => env_replay(&models, &traces, tolerance, json),
        Command::Env(EnvCommand::RandomScore(a)) => random_score(&models, &a),
        Command::Bench(BenchCommand::Env(a)) => bench_envs(&models, &a),
        Command::Bench(BenchCommand::Agent(a)) => bench_agents(&a),
        Command::Bench(BenchCommand::Checkpoint(a)) => bench_checkpoints(&models, &a),
        Command::Bench(BenchCommand::Sweep(a)) => bench_sweep(&models, &a),
        Command::Run(a) => run_sweep(models, &a),
        Command::Validate { file, jobs } => validate(&models, &file, jobs),
        Command::Report(a) => report_cmd(&a),
        Command::Check(a) => check_cmd(&a),
        Command::Status(a) => status_cmd(&a),
        Command::Slurm(a) => slurm_cmd(&cli.models, &a),
        Command::Play(a) => play_cmd(&models, &a),
        Command::Tensorboard { dir } => {
            let files = abq_bench::run::tensorboard::write_from_results(&dir)
                .map_err(anyhow::Error::msg)?;
            if files.is_empty() {
                anyhow::bail!("{}: no finished job", dir.display());
            }
            outln!(
                "wrote {} event files; watch them with `tensorboard --logdir {}`",
                files.len(),
                dir.display()
            )?;
            Ok(ExitCode::SUCCESS)
        }
    }
}

/// The error and the causes its message does not already contain (library errors print
/// their source themselves; anyhow contexts do not).
fn describe(e: &anyhow::Error) -> String {
    let mut out = e.to_string();
    for cause in e.chain().skip(1) {
        let c = cause.to_string();
        if !out.contains(&c) {
            out.push_str(": ");
            out.push_str(&c);
        }
    }
    out
}

/// Every unusable input comes back here as an error: exit 2, said once. Outcomes (a
/// failed check 1, stopped 3, interrupted 130) are exit codes the commands return.
/// Output errors are the exception: a closed stdout (`| head`) ends the command quietly
/// with 0, a full one with 1.
fn main() -> ExitCode {
    let cli = Cli::parse();
    // A sweep's own lines may be lost (its exit code says how it went); any other
    // command's output is what it is for.
    let lossy = matches!(cli.command, Command::Run(_));
    let result = run(cli);
    // Whatever is still buffered is written now, where a full disk can be reported; a
    // command that already chose its exit code keeps it.
    let flushed = match std::io::Write::flush(&mut std::io::stdout()) {
        Err(_) if lossy => Ok(()),
        f => f,
    };
    match result {
        Ok(code) => match flushed {
            Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe && code == ExitCode::SUCCESS => {
                errln!("error: {}", cli::output::StdoutError(e));
                ExitCode::from(exit::FAILED)
            }
            _ => code,
        },
        Err(e) => match e.downcast_ref::<cli::output::StdoutError>() {
            Some(out) if out.is_broken_pipe() => ExitCode::SUCCESS,
            Some(out) => {
                errln!("error: {out}");
                ExitCode::from(exit::FAILED)
            }
            None => {
                errln!("error: {}", describe(&e));
                ExitCode::from(exit::UNUSABLE)
            }
        },
    }
}
