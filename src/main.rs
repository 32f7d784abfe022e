//! The abq-bench command line: parses arguments, calls the library, maps outcomes to
//! exit codes (0 ok, 1 a check failed, 2 unusable input, 130 interrupted).

use abq_bench::env::{self, bench::bench_env, replay, EnvInfo, ModelSource};
use anyhow::{Context, Result};
use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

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
    /// Environments: list them, replay Gymnasium traces.
    #[command(subcommand)]
    Env(EnvCommand),
    /// Throughput benchmarks.
    #[command(subcommand)]
    Bench(BenchCommand),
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
}

#[derive(Subcommand)]
enum BenchCommand {
    /// Env steps per second with random actions, next to raw physics in the same process.
    Env(BenchEnvArgs),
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

fn run(cli: Cli) -> Result<ExitCode> {
    let models = models(&cli.models);
    match cli.command {
        Command::Env(EnvCommand::List { bins, json }) => env_list(&models, bins, json),
        Command::Env(EnvCommand::Replay {
            traces,
            tolerance,
            json,
        }) => env_replay(&models, &traces, tolerance, json),
        Command::Bench(BenchCommand::Env(a)) => bench_envs(&models, &a),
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
