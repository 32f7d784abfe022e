//! The abq-bench command line: parses arguments, calls the library, maps outcomes to
//! exit codes (0 ok, 1 a check failed, 2 unusable input, 130 interrupted).

use abq_bench::env::{self, bench::bench_env, replay, EnvInfo, ModelSource};
use abq_bench::experiment::config::Sweep;
use abq_bench::experiment::progress::{CliProgress, Mode};
use abq_bench::experiment::runner::{self, JobOutcome, RunOptions};
use abq_bench::report::{self, CheckOptions, Format, Normalization, ReportOptions};
use anyhow::{Context, Result};
use clap::{Args, Parser, Subcommand};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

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
    },
    /// The paper's Table 2 from a results folder, and its learning-curve plots.
    Report(ReportArgs),
    /// Regression gate: compare final test returns with a stored baseline.
    Check(CheckArgs),
}

#[derive(Args)]
struct ReportArgs {
    /// Results folder (as written by `abq-bench run`).
    dir: PathBuf,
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
    /// Baseline file (YAML list of {env, algo, seed, test_mean}).
    #[arg(long, required_unless_present = "write_baseline")]
    baseline: Option<PathBuf>,
    /// Allowed drop relative to |baseline|.
    #[arg(long, default_value_t = 0.05)]
    rel_tol: f64,
    /// Allowed absolute drop (the larger of the two applies).
    #[arg(long, default_value_t = 1.0)]
    abs_tol: f64,
    /// Write a baseline from DIR's finished jobs to FILE instead of checking.
    #[arg(long, value_name = "FILE")]
    write_baseline: Option<PathBuf>,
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
}

#[derive(Args)]
struct BenchAgentArgs {
    /// Timed updates per (agent, shape).
    #[arg(long, default_value_t = 300)]
    updates: usize,
    /// Untimed warm-up updates.
    #[arg(long, default_value_t = 20)]
    warmup: usize,
    /// Timed greedy actions per (agent, shape).
    #[arg(long, default_value_t = 2000)]
    acts: usize,
    /// Side of the square reference GEMM.
    #[arg(long, default_value_t = 1024)]
    gemm_size: usize,
    /// Env steps of TD3 training timed on HalfCheetah-v4 (0 skips it).
    #[arg(long, default_value_t = 2000)]
    td3_train_steps: usize,
    /// Only these agents (abq, bdq, ddpg, td3).
    #[arg(long = "agent")]
    agents: Vec<String>,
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
        println!("{}", serde_json::to_string_pretty(&rows)?);
        return Ok(ExitCode::SUCCESS);
    }
    println!(
        "{:<18} {:>5} {:>5} {:>10} {:>7} {:>6} {:>9}",
        "env",
        "n_S",
        "n_A",
        format!("|A|@{bins}"),
        "dt",
        "limit",
        "bounds"
    );
    for r in &rows {
        let (lo, hi) = (
            r.action_low.iter().cloned().fold(f64::INFINITY, f64::min),
            r.action_high
                .iter()
                .cloned()
                .fold(f64::NEG_INFINITY, f64::max),
        );
        println!(
            "{:<18} {:>5} {:>5} {:>10} {:>7} {:>6} [{lo}, {hi}]",
            r.id,
            r.obs_dim,
            r.action_dim,
            format!("{:.1e}", r.joint_actions),
            r.dt,
            r.time_limit
        );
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
    let mut reports = Vec::new();
    for path in traces {
        match replay::replay_file(path, models, tol) {
            Ok(r) => reports.push(r),
            Err(e) => {
                eprintln!("error: {e}");
                return Ok(ExitCode::from(2));
            }
        }
    }
    let all_ok = reports.iter().all(|r| r.conforms());
    if json {
        println!(
            "{}",
            serde_json::to_string_pretty(
                &serde_json::json!({ "tolerance": tol, "conforms": all_ok, "traces": reports })
            )?
        );
    } else {
        for r in &reports {
            let verdict = if r.conforms() { "CONFORMS" } else { "DIFFERS" };
            println!("{} ({}, {} steps): {verdict}", r.file, r.env, r.steps);
            if let Some(s) = r.first_violation {
                println!("  first step over tolerance: {s}");
            }
            if let Some(e) = &r.error {
                println!("  env error: {e}");
            }
            for (name, f) in &r.fields {
                let mark = if f.first_violation.is_some() {
                    "  <-- over tolerance"
                } else {
                    ""
                };
                println!(
                    "  {name:<28} n={:<7} max_abs={:<10.3e} max_rel={:<10.3e}{mark}",
                    f.count, f.max_abs, f.max_rel
                );
            }
        }
        println!(
            "{} of {} traces conform (state/obs tolerance {:e}, reward/info {:e})",
            reports.iter().filter(|r| r.conforms()).count(),
            reports.len(),
            tol.state,
            tol.reward
        );
    }
    Ok(if all_ok {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

fn random_score(models: &ModelSource, a: &RandomScoreArgs) -> Result<ExitCode> {
    if a.episodes == 0 {
        eprintln!("error: --episodes must be at least 1");
        return Ok(ExitCode::from(2));
    }
    let ids: Vec<String> = if a.envs.is_empty() {
        env::ENV_IDS.iter().map(|s| s.to_string()).collect()
    } else {
        a.envs.clone()
    };
    let mut scores = Vec::new();
    for id in &ids {
        match env::random_policy::random_score(id, a.episodes, a.seed, models) {
            Ok(s) => scores.push(s),
            Err(e) => {
                eprintln!("error: {e}");
                return Ok(ExitCode::from(2));
            }
        }
    }
    println!(
        "{:<18} {:>12} {:>10} {:>9}",
        "env", "random mean", "std", "episodes"
    );
    for s in &scores {
        println!(
            "{:<18} {:>12.3} {:>10.3} {:>9}",
            s.env,
            s.mean,
            s.std,
            s.returns.len()
        );
    }
    let Some(path) = &a.write else {
        return Ok(ExitCode::SUCCESS);
    };
    let mut norm = if path.exists() {
        match Normalization::load(path) {
            Ok(n) => n,
            Err(e) => {
                eprintln!("error: {e}");
                return Ok(ExitCode::from(2));
            }
        }
    } else {
        Normalization {
            random_command: String::new(),
            random_policy: String::new(),
            envs: Vec::new(),
        }
    };
    let only: String = a.envs.iter().map(|e| format!(" --env {e}")).collect();
    norm.random_command = format!(
        "abq-bench env random-score --episodes {} --seed {}{only} --write {}",
        a.episodes,
        a.seed,
        path.display()
    );
    norm.random_policy = format!(
        "uniform random actions in the action bounds, default env kwargs; {} episodes per \
         env, the first reset seeded with {} (later resets continue the env's RNG), actions \
         from ChaCha8 seeded with {}",
        a.episodes, a.seed, a.seed
    );
    for s in &scores {
        norm.set_random(&s.env, s.mean, s.std, s.returns.len());
    }
    if let Err(e) = norm.save(path) {
        eprintln!("error: {e}");
        return Ok(ExitCode::from(2));
    }
    println!("wrote {}", path.display());
    Ok(ExitCode::SUCCESS)
}

fn bench_envs(models: &ModelSource, a: &BenchEnvArgs) -> Result<ExitCode> {
    let ids: Vec<String> = if a.envs.is_empty() {
        env::ENV_IDS.iter().map(|s| s.to_string()).collect()
    } else {
        a.envs.clone()
    };
    let mut out = Vec::new();
    for id in &ids {
        out.push(bench_env(id, models, a.steps.max(1), a.reps)?);
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&out)?);
    } else {
        println!(
            "{:<18} {:>12} {:>14} {:>12} {:>16}",
            "env", "env steps/s", "raw steps/s", "overhead", "overhead(+rne)"
        );
        for b in &out {
            let pct = |x: Option<f64>| x.map_or("-".to_string(), |v| format!("{:+.1}%", 100.0 * v));
            println!(
                "{:<18} {:>12.0} {:>14} {:>12} {:>16}   raw = {}",
                b.env,
                b.env_steps_per_s,
                b.raw_steps_per_s.map_or("-".into(), |v| format!("{v:.0}")),
                pct(b.overhead_vs_mj_step),
                pct(b.overhead_vs_mj_step_rne),
                b.raw_kind
            );
        }
    }
    Ok(ExitCode::SUCCESS)
}

fn validate(file: &std::path::Path) -> Result<ExitCode> {
    match Sweep::load(file) {
        Ok(s) => {
            let envs: std::collections::BTreeSet<&str> =
                s.jobs.iter().map(|j| j.env.as_str()).collect();
            let algos: std::collections::BTreeSet<&str> =
                s.jobs.iter().map(|j| j.algo.as_str()).collect();
            let episodes: usize = s
                .jobs
                .iter()
                .map(|j| j.train_episodes + j.test_episodes)
                .sum();
            println!("{}: valid; sweep '{}' has {} jobs ({} envs x {} algorithms x seeds), {} episodes in all", file.display(), s.name, s.jobs.len(), envs.len(), algos.len(), episodes);
            Ok(ExitCode::SUCCESS)
        }
        Err(e) => {
            eprintln!("error: {e}");
            Ok(ExitCode::from(2))
        }
    }
}

fn run_sweep(models: ModelSource, a: &RunArgs) -> Result<ExitCode> {
    let sweep = match Sweep::load(&a.file) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("error: {e}");
            return Ok(ExitCode::from(2));
        }
    };
    let jobs = match &a.only {
        Some(p) => sweep.filter(p),
        None => sweep.jobs.clone(),
    };
    if jobs.is_empty() {
        eprintln!(
            "error: no job of {} matches --only {:?}",
            a.file.display(),
            a.only.as_deref().unwrap_or("")
        );
        return Ok(ExitCode::from(2));
    }
    let cores = std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1);
    let opts = RunOptions {
        out: a
            .out
            .clone()
            .unwrap_or_else(|| PathBuf::from("results").join(&sweep.name)),
        jobs: a.jobs.unwrap_or(cores).max(1),
        force: a.force,
        models,
        save_weights: !a.no_weights,
    };
    let planned = match runner::plan(&jobs, &opts) {
        Ok(p) => p,
        Err(e) => {
            eprintln!("error: cannot run into {}:\n{e}", opts.out.display());
            return Ok(ExitCode::from(2));
        }
    };
    let stop = Arc::new(AtomicBool::new(false));
    let handler_stop = stop.clone();
    // First Ctrl-C: finish the current episodes and stop cleanly; second: leave at once
    // (every file is written atomically, so nothing is torn either way).
    ctrlc::set_handler(move || {
        if handler_stop.swap(true, Ordering::SeqCst) {
            std::process::exit(130);
        }
        eprintln!("\ninterrupt: stopping after the current episodes (Ctrl-C again to quit now)");
    })
    .context("installing the Ctrl-C handler")?;
    let mode = if a.quiet {
        Mode::Quiet
    } else if std::io::stderr().is_terminal() {
        Mode::Bars
    } else {
        Mode::Lines
    };
    let progress = CliProgress::new(mode, opts.jobs, std::time::Duration::from_secs(10));
    let outcome = runner::run(&planned, &opts, &progress, &stop);
    progress.finish();
    let done = outcome.count(|o| matches!(o, JobOutcome::Done(_)));
    let skipped = outcome.count(|o| matches!(o, JobOutcome::Skipped(_)));
    let failed = outcome.count(|o| matches!(o, JobOutcome::Failed(_)));
    let unfinished = outcome.count(|o| matches!(o, JobOutcome::Interrupted));
    for (key, o) in &outcome.jobs {
        if let JobOutcome::Failed(f) = o {
            eprintln!("failed: {key}: {}", f.error);
        }
    }
    println!("{}: {done} done, {skipped} skipped (already done), {failed} failed, {unfinished} unfinished; results in {}", sweep.name, opts.out.display());
    if outcome.interrupted {
        println!("interrupted: re-run the same command to finish the remaining jobs");
        return Ok(ExitCode::from(130));
    }
    Ok(if failed > 0 {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    })
}

fn report_cmd(a: &ReportArgs) -> Result<ExitCode> {
    if a.window == 0 {
        eprintln!("error: --window must be at least 1");
        return Ok(ExitCode::from(2));
    }
    let opts = ReportOptions {
        format: a.format,
        paper: a.paper,
        plots: a.plots.clone(),
        window: a.window,
        normalization: a.normalization.clone(),
    };
    match report::report(&a.dir, &opts) {
        Ok(out) => {
            print!("{}", out.text);
            for p in &out.plots {
                eprintln!("plot: {}", p.display());
            }
            Ok(ExitCode::SUCCESS)
        }
        Err(e) => {
            eprintln!("error: {e}");
            Ok(ExitCode::from(2))
        }
    }
}

fn check_cmd(a: &CheckArgs) -> Result<ExitCode> {
    if let Some(out) = &a.write_baseline {
        let jobs = match abq_bench::results::scan(&a.dir) {
            Ok(j) => j,
            Err(e) => {
                eprintln!("error: {e}");
                return Ok(ExitCode::from(2));
            }
        };
        return match report::baseline_from(&jobs).save(out) {
            Ok(()) => {
                println!("wrote baseline {} from {}", out.display(), a.dir.display());
                Ok(ExitCode::SUCCESS)
            }
            Err(e) => {
                eprintln!("error: {e}");
                Ok(ExitCode::from(2))
            }
        };
    }
    let opts = match CheckOptions::new(a.rel_tol, a.abs_tol) {
        Ok(o) => o,
        Err(e) => {
            eprintln!("error: {e}");
            return Ok(ExitCode::from(2));
        }
    };
    let Some(baseline) = &a.baseline else {
        eprintln!("error: --baseline FILE is required");
        return Ok(ExitCode::from(2));
    };
    match report::check_dir(&a.dir, baseline, &opts) {
        Ok(r) => {
            if a.json {
                println!("{}", r.to_json());
            } else {
                print!("{}", r.render_table());
            }
            Ok(if r.regressed() {
                ExitCode::from(1)
            } else {
                ExitCode::SUCCESS
            })
        }
        Err(e) => {
            eprintln!("error: {e}");
            Ok(ExitCode::from(2))
        }
    }
}

fn bench_agents(a: &BenchAgentArgs) -> Result<ExitCode> {
    let opts = abq_bench::experiment::agent_bench::AgentBenchOptions {
        updates: a.updates,
        warmup: a.warmup,
        acts: a.acts,
        gemm_size: a.gemm_size,
        td3_train_steps: a.td3_train_steps,
        agents: a.agents.clone(),
    };
    let report = abq_bench::experiment::agent_bench::run_agent_bench(&opts)?;
    if a.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        print!("{report}");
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
        Command::Run(a) => run_sweep(models, &a),
        Command::Validate { file } => validate(&file),
        Command::Report(a) => report_cmd(&a),
        Command::Check(a) => check_cmd(&a),
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
    }
}
