//! `run` and `validate`: check an experiment file, run its jobs, watch for signals and
//! sum up how the run went in its exit code.

use crate::exit;
use abq_bench::env::ModelSource;
use abq_bench::run::options;
use abq_bench::run::progress::{CliProgress, Mode};
use abq_bench::run::runner::{self, JobOutcome, RunOptions, StopReason, StopSignal};
use abq_bench::run::status;
use abq_bench::run::summary::{Stuck, Tally};
use abq_bench::sweep::config::{parse_duration, Sweep};
use abq_bench::sweep::Selection;
use anyhow::{Context, Result};
use clap::Args;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;
use std::time::Duration;

#[derive(Args)]
pub struct ValidateArgs {
    /// The experiment file.
    file: PathBuf,
    /// Also list every job with its index (for `run --job-index`).
    #[arg(long)]
    jobs: bool,
}

#[derive(Args)]
pub struct RunArgs {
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
    /// Also resume checkpoints written by another build of this version (refused by
    /// default: another build may round differently); the job's summary.json then lists
    /// the other builds under `other_builds`.
    #[arg(long)]
    resume_any_build: bool,
}

pub fn validate(models: &ModelSource, a: &ValidateArgs) -> Result<ExitCode> {
    let file = &a.file;
    match Sweep::load_with(file, models) {
        Ok(s) => {
            if a.jobs {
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
            // Seeds per (env, algorithm) cell: an env entry can run more for some.
            let mut per_cell: std::collections::BTreeMap<(&str, &str), usize> =
                std::collections::BTreeMap::new();
            for j in &s.jobs {
                *per_cell
                    .entry((j.env.as_str(), j.algo.as_str()))
                    .or_default() += 1;
            }
            let (lo, hi) = per_cell
                .values()
                .fold((usize::MAX, 0), |(lo, hi), &n| (lo.min(n), hi.max(n)));
            let seeds = if lo == hi {
                format!("{lo} seeds")
            } else {
                format!("{lo}-{hi} seeds a cell")
            };
            outln!(
                "{}: valid; sweep '{}' has {} jobs ({} envs, {} algorithms, {}), {} episodes in all",
                file.display(),
                s.name,
                s.jobs.len(),
                envs.len(),
                algos.len(),
                seeds,
                episodes
            )?;
            Ok(ExitCode::SUCCESS)
        }
        Err(e) => Err(e.into()),
    }
}

pub fn run_sweep(models: ModelSource, a: &RunArgs) -> Result<ExitCode> {
    if a.jobs == Some(0) {
        anyhow::bail!("--jobs 0: at least one job must run at a time");
    }
    let selection = Selection {
        only: a.only.clone(),
        job_index: a.job_index,
        lowest_seed: false,
    };
    selection.check()?;
    if a.max_time.is_some_and(|t| t.is_zero()) {
        anyhow::bail!("--max-time 0: no time to run anything (leave --max-time out for no budget)");
    }
    let sweep = Sweep::load_with(&a.file, &models)?;
    let jobs = selection.jobs(&sweep, &a.file)?;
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
    opts.resume_any_build = a.resume_any_build;
    opts.checkpoint_every = options::checkpoint_every(a.checkpoint_every, sweep.checkpoint_every);
    if let Err(e) = sweep.check_memory(&jobs, opts.jobs, &opts.models) {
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
    // The job list is gone if the results folder was removed while the jobs ran (they
    // write their own files again): `status` lists the sweep from it.
    if !opts.out.join(status::INDEX).is_file() {
        if let Err(e) = status::record_jobs(&opts.out, &sweep.jobs) {
            errln!("cannot write the job list into {}: {e}", opts.out.display());
        }
    }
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
/// stopped with work left, 2 a job was refused for what its folder holds or nothing could
/// run (every job busy), else 0.
fn summarise(name: &str, opts: &RunOptions, outcome: &runner::SweepOutcome) -> ExitCode {
    let Tally {
        done,
        skipped,
        failed,
        stopped,
        not_started,
        busy,
        refused,
        stuck,
        train_left,
        test_left,
    } = Tally::of(outcome);
    for (key, o) in &outcome.jobs {
        match o {
            JobOutcome::Failed(f) => errln!("failed: {key}: {}", f.error),
            JobOutcome::Busy(who) => errln!("busy: {key}: being run by {who}; skipped"),
            JobOutcome::Conflict(e) => errln!("skipped: {key}: {e}"),
            _ => match Stuck::of(o) {
                Some(Stuck::NoCheckpoint { episode, of }) => {
                    errln!("stopped: {key} at episode {episode} of {of} WITHOUT a checkpoint (see the note above): it starts over next time");
                }
                Some(Stuck::Stalled { runs: stalled_runs }) => {
                    errln!("stopped: {key} made no progress in {stalled_runs} runs in a row: each run's time (--max-time, or the Slurm allocation's --time less --grace) ends before it can load its checkpoint and finish one episode; give it more time");
                }
                None => {}
            },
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
        sayln!("stopped ({why}), resumable: {stopped} jobs stopped with {train_left} training and {test_left} test episodes left, {not_started} not started; re-run the same command to continue (`abq-bench status {}` shows where each is)", opts.out.display());
        return ExitCode::from(exit::STOPPED);
    }
    if refused > 0 {
        errln!("error: {refused} jobs not run: their folders hold what this run will not write over (see above)");
        return ExitCode::from(exit::UNUSABLE);
    }
    if busy > 0 && done + skipped == 0 {
        errln!("error: none of the jobs could run: all are busy or conflicting");
        return ExitCode::from(exit::UNUSABLE);
    }
    ExitCode::SUCCESS
}
