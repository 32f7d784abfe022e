//! `env list`, `env replay` and `env random-score`: the environments' facts, their
//! conformance with Gymnasium's traces, the random policy's scores.

use crate::exit;
use abq_bench::env::{self, conformance, tables, EnvInfo, ModelSource};
use abq_bench::report::Normalization;
use anyhow::{Context, Result};
use clap::{Args, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Subcommand)]
pub enum EnvCommand {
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
        /// Trace files (JSON, as recorded by tools/reference/record_traces.py).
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
pub struct RandomScoreArgs {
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

/// Runs one `env` subcommand.
pub fn run(models: &ModelSource, command: EnvCommand) -> Result<ExitCode> {
    match command {
        EnvCommand::List { bins, json } => env_list(models, bins, json),
        EnvCommand::Replay {
            traces,
            tolerance,
            json,
        } => env_replay(models, &traces, tolerance, json),
        EnvCommand::RandomScore(a) => random_score(models, &a),
    }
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
        Some(t) => conformance::Tolerance::loosened(t),
        None => conformance::Tolerance::default(),
    };
    // A trace that cannot be replayed is reported, and the others still are.
    let mut reports = Vec::new();
    let mut unusable = 0;
    for path in traces {
        match conformance::replay_file(path, models, tol) {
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
    abq_bench::sweep::config::check_episodes("--episodes", a.episodes)
        .map_err(anyhow::Error::msg)?;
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
