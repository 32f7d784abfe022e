//! Runs a sweep: N jobs at a time, each on one thread and reproducible from its seed;
//! every result file written atomically, `summary.json` last; done jobs are skipped,
//! unfinished and failed ones redone; a folder made by another config is refused.

use super::config::JobConfig;
use super::rollout::{run_episode, RolloutError};
use crate::agent::make_agent;
use crate::env::{self, ModelSource};
use crate::results::{
    self, job_dir, mean_std, write_atomic, Failure, JobStatus, Summary, TestRow, TrainRow,
};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// Offset between a job's seed and the seed of its test env, so that test episodes start
/// from states the training never saw and the test stream is its own.
pub const TEST_SEED_OFFSET: u64 = 1_000_000;

/// How to run.
#[derive(Debug, Clone)]
pub struct RunOptions {
    /// Results root.
    pub out: PathBuf,
    /// Jobs at a time.
    pub jobs: usize,
    /// Redo jobs whose folder was made by another config (and done ones).
    pub force: bool,
    /// Where the MuJoCo models come from.
    pub models: ModelSource,
    /// Save the trained agent's weights next to the summary.
    pub save_weights: bool,
}

/// Why a sweep cannot start.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// Job folders made by another config, or unreadable.
    #[error("{}", .0.join("\n"))]
    Conflicts(Vec<String>),
    /// Writing the results root failed.
    #[error(transparent)]
    Results(#[from] results::ResultsError),
}

/// What happened to one job.
#[derive(Debug, Clone)]
pub enum JobOutcome {
    /// Trained and tested; summary written.
    Done(Summary),
    /// Already done with the same config.
    Skipped(Summary),
    /// Failed; failure.json written.
    Failed(Failure),
    /// Stopped by an interrupt before it finished.
    Interrupted,
}

/// Train or test phase, for progress reports.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    Train,
    Test,
}

/// One finished episode, as progress reports see it.
#[derive(Debug, Clone, Copy)]
pub struct EpisodeEvent {
    /// Training or test.
    pub phase: Phase,
    /// Episode index within the phase.
    pub episode: usize,
    /// Its return.
    pub ret: f64,
    /// Mean return of the last 100 episodes of the phase.
    pub moving_avg: f64,
    /// Env steps per second of the job so far (in this phase).
    pub steps_per_s: f64,
}

/// Receives progress events from the running jobs (implemented by the CLI; every
/// method defaults to doing nothing).
pub trait Progress: Sync {
    /// Before the first job: the jobs to run and the episodes they will take in all.
    fn sweep_started(&self, _to_run: &[JobConfig], _skipped: usize, _total_episodes: u64) {}
    /// A job began on worker `slot`.
    fn job_started(&self, _slot: usize, _job: &JobConfig) {}
    /// An episode of a job ended.
    fn episode_done(&self, _slot: usize, _job: &JobConfig, _event: &EpisodeEvent) {}
    /// A job ended.
    fn job_finished(&self, _slot: usize, _job: &JobConfig, _outcome: &JobOutcome) {}
}

/// Progress that shows nothing (tests, library use).
pub struct Silent;

impl Progress for Silent {}

/// A job of the plan with what was found in its folder.
#[derive(Debug, Clone)]
pub struct PlannedJob {
    /// The config.
    pub config: JobConfig,
    /// Its folder.
    pub dir: PathBuf,
    /// Done already (same config hash): the summary found.
    pub done: Option<Summary>,
}

/// Checks every job's folder and decides what to run.
pub fn plan(jobs: &[JobConfig], opts: &RunOptions) -> Result<Vec<PlannedJob>, RunError> {
    let mut out = Vec::new();
    let mut conflicts = Vec::new();
    for cfg in jobs {
        let dir = job_dir(&opts.out, &cfg.env, &cfg.algo, cfg.seed);
        let hash = cfg.hash();
        let mut done = None;
        let before = conflicts.len();
        let cfg_path = dir.join("config.yaml");
        if cfg_path.exists() && !opts.force {
            let found = std::fs::read_to_string(&cfg_path)
                .map_err(|e| e.to_string())
                .and_then(|t| serde_yaml::from_str::<JobConfig>(&t).map_err(|e| e.to_string()));
            match found {
                Ok(c) if c.hash() == hash => {}
                Ok(c) => conflicts.push(format!(
                    "{}: made by a different config (hash {} there, {hash} now); use --force to redo it or --out another folder",
                    dir.display(),
                    c.hash()
                )),
                Err(e) => conflicts.push(format!("{}: unreadable ({e}); use --force to redo the job", cfg_path.display())),
            }
        }
        if !opts.force && conflicts.len() == before {
            match results::job_status(&dir) {
                Ok(JobStatus::Done(s)) if s.config_hash == hash => done = Some(s),
                Ok(JobStatus::Done(s)) => conflicts.push(format!(
                    "{}: summary.json was made by a different config (hash {}, now {hash}); use --force to redo it",
                    dir.display(),
                    s.config_hash
                )),
                Ok(_) => {}
                Err(e) => conflicts.push(format!("{e}; use --force to redo the job")),
            }
        }
        out.push(PlannedJob {
            config: cfg.clone(),
            dir,
            done,
        });
    }
    if !conflicts.is_empty() {
        return Err(RunError::Conflicts(conflicts));
    }
    Ok(out)
}

/// The outcome of a whole sweep, in plan order.
#[derive(Debug)]
pub struct SweepOutcome {
    /// Per job: its key and outcome.
    pub jobs: Vec<(String, JobOutcome)>,
    /// An interrupt stopped the sweep.
    pub interrupted: bool,
}

impl SweepOutcome {
    /// Count of jobs with the given outcome kind.
    pub fn count(&self, f: impl Fn(&JobOutcome) -> bool) -> usize {
        self.jobs.iter().filter(|(_, o)| f(o)).count()
    }
}

/// Runs the planned jobs, `opts.jobs` at a time. `stop` is polled between episodes.
pub fn run(
    planned: &[PlannedJob],
    opts: &RunOptions,
    progress: &dyn Progress,
    stop: &AtomicBool,
) -> SweepOutcome {
    let to_run: Vec<&PlannedJob> = planned.iter().filter(|p| p.done.is_none()).collect();
    let configs: Vec<JobConfig> = to_run.iter().map(|p| p.config.clone()).collect();
    let total: u64 = configs
        .iter()
        .map(|c| (c.train_episodes + c.test_episodes) as u64)
        .sum();
    progress.sweep_started(&configs, planned.len() - to_run.len(), total);
    let results: Mutex<Vec<Option<JobOutcome>>> = Mutex::new(vec![None; to_run.len()]);
    let next = AtomicUsize::new(0);
    let workers = opts.jobs.max(1).min(to_run.len().max(1));
    std::thread::scope(|s| {
        for slot in 0..workers {
            let (next, results, to_run) = (&next, &results, &to_run);
            s.spawn(move || loop {
                let i = next.fetch_add(1, Ordering::SeqCst);
                if i >= to_run.len() || stop.load(Ordering::SeqCst) {
                    break;
                }
                let job = to_run[i];
                progress.job_started(slot, &job.config);
                let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                    run_job(&job.config, &job.dir, opts, slot, progress, stop)
                }))
                .unwrap_or_else(|panic| {
                    let what = panic
                        .downcast_ref::<String>()
                        .cloned()
                        .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
                        .unwrap_or_default();
                    fail_job(
                        &job.config,
                        &job.dir,
                        None,
                        format!("internal error (panic): {what}"),
                    )
                });
                progress.job_finished(slot, &job.config, &outcome);
                if let Ok(mut r) = results.lock() {
                    r[i] = Some(outcome);
                }
            });
        }
    });
    let mut ran = results.into_inner().unwrap_or_default().into_iter();
    let jobs = planned
        .iter()
        .map(|p| {
            let o = match &p.done {
                Some(s) => JobOutcome::Skipped(s.clone()),
                None => ran.next().flatten().unwrap_or(JobOutcome::Interrupted),
            };
            (p.config.key(), o)
        })
        .collect();
    SweepOutcome {
        jobs,
        interrupted: stop.load(Ordering::SeqCst),
    }
}

fn fail_job(cfg: &JobConfig, dir: &Path, episode: Option<usize>, error: String) -> JobOutcome {
    let f = Failure {
        env: cfg.env.clone(),
        algo: cfg.algo.clone(),
        seed: cfg.seed,
        error,
        episode,
        config_hash: cfg.hash(),
    };
    let json = serde_json::to_vec_pretty(&f).unwrap_or_default();
    // If even the failure record cannot be written, the job stays unfinished and is redone.
    let _ = write_atomic(&dir.join("failure.json"), &json);
    JobOutcome::Failed(f)
}

/// Moving average of the last `w` returns.
fn moving_avg(rows: &[f64], w: usize) -> f64 {
    let tail = &rows[rows.len().saturating_sub(w)..];
    tail.iter().sum::<f64>() / tail.len().max(1) as f64
}

/// One job: the paper's Algorithm 1 for `train_episodes`, then greedy test episodes with
/// no updates and an RNG stream of their own.
fn run_job(
    cfg: &JobConfig,
    dir: &Path,
    opts: &RunOptions,
    slot: usize,
    progress: &dyn Progress,
    stop: &AtomicBool,
) -> JobOutcome {
    let started = Instant::now();
    let hash = cfg.hash();
    // A redo starts clean: the old summary/failure must not outlive the new attempt.
    for stale in ["summary.json", "failure.json", "test.csv"] {
        let _ = std::fs::remove_file(dir.join(stale));
    }
    // Temp files of a writer killed mid-write (kill -9) are never results; drop them.
    if let Ok(entries) = std::fs::read_dir(dir) {
        for e in entries.flatten() {
            let name = e.file_name().to_string_lossy().to_string();
            if name.starts_with('.') && name.ends_with(".tmp") {
                let _ = std::fs::remove_file(e.path());
            }
        }
    }
    let yaml = match serde_yaml::to_string(cfg) {
        Ok(y) => y,
        Err(e) => return fail_job(cfg, dir, None, format!("cannot serialise the config: {e}")),
    };
    if let Err(e) = write_atomic(&dir.join("config.yaml"), yaml.as_bytes()) {
        return fail_job(cfg, dir, None, e.to_string());
    }
    let make = || env::make(&cfg.env, &cfg.env_kwargs, &opts.models);
    let (mut train_env, mut test_env) = match (make(), make()) {
        (Ok(a), Ok(b)) => (a, b),
        (Err(e), _) | (_, Err(e)) => return fail_job(cfg, dir, None, e.to_string()),
    };
    let mut rng = ChaCha8Rng::seed_from_u64(cfg.seed);
    let spec = train_env.spec().clone();
    let mut agent = match make_agent(
        &cfg.agent,
        spec.obs_dim,
        &spec.action_low,
        &spec.action_high,
        &mut rng,
    ) {
        Ok(a) => a,
        Err(e) => return fail_job(cfg, dir, None, e.to_string()),
    };
    let mut rows: Vec<TrainRow> = Vec::with_capacity(cfg.train_episodes);
    let mut returns = Vec::with_capacity(cfg.train_episodes);
    let mut env_steps: u64 = 0;
    let mut last_flush = Instant::now();
    // No rows yet: no file (a CSV without rows would not even have its header).
    let write_train = |rows: &[TrainRow]| match rows.is_empty() {
        true => Ok(()),
        false => write_atomic(&dir.join("train.csv"), &results::to_csv(rows)),
    };
    for ep in 0..cfg.train_episodes {
        if stop.load(Ordering::SeqCst) {
            let _ = write_train(&rows);
            return JobOutcome::Interrupted;
        }
        let seed = (ep == 0).then_some(cfg.seed);
        let stats = match run_episode(train_env.as_mut(), agent.as_mut(), true, seed, &mut rng) {
            Ok(s) => s,
            Err(e) => {
                let _ = write_train(&rows);
                let what = match e {
                    RolloutError::Env(e) => format!("env error: {e}"),
                    RolloutError::Agent(e) => format!("agent error: {e}"),
                };
                return fail_job(cfg, dir, Some(ep), what);
            }
        };
        env_steps += stats.length as u64;
        returns.push(stats.ret);
        let wall = started.elapsed().as_secs_f64();
        rows.push(TrainRow {
            episode: ep,
            env_steps,
            ret: stats.ret,
            length: stats.length,
            exploration: stats.exploration,
            loss: stats.loss,
            wall_seconds: wall,
        });
        progress.episode_done(
            slot,
            cfg,
            &EpisodeEvent {
                phase: Phase::Train,
                episode: ep,
                ret: stats.ret,
                moving_avg: moving_avg(&returns, 100),
                steps_per_s: env_steps as f64 / wall.max(1e-9),
            },
        );
        // Flush the curve now and then, so an interrupted job still shows how far it got.
        if last_flush.elapsed() > Duration::from_secs(20) {
            if let Err(e) = write_train(&rows) {
                return fail_job(cfg, dir, Some(ep), e.to_string());
            }
            last_flush = Instant::now();
        }
    }
    if let Err(e) = write_train(&rows) {
        return fail_job(cfg, dir, None, e.to_string());
    }
    let mut test_rng = ChaCha8Rng::seed_from_u64(cfg.seed);
    test_rng.set_stream(1);
    let mut tests = Vec::with_capacity(cfg.test_episodes);
    let test_started = Instant::now();
    let mut test_steps = 0u64;
    for ep in 0..cfg.test_episodes {
        if stop.load(Ordering::SeqCst) {
            return JobOutcome::Interrupted;
        }
        let seed = (ep == 0).then_some(cfg.seed + TEST_SEED_OFFSET);
        match run_episode(
            test_env.as_mut(),
            agent.as_mut(),
            false,
            seed,
            &mut test_rng,
        ) {
            Ok(s) => {
                test_steps += s.length as u64;
                tests.push(TestRow {
                    episode: ep,
                    ret: s.ret,
                    length: s.length,
                });
                let r: Vec<f64> = tests.iter().map(|t| t.ret).collect();
                progress.episode_done(
                    slot,
                    cfg,
                    &EpisodeEvent {
                        phase: Phase::Test,
                        episode: ep,
                        ret: s.ret,
                        moving_avg: moving_avg(&r, 100),
                        steps_per_s: test_steps as f64
                            / test_started.elapsed().as_secs_f64().max(1e-9),
                    },
                );
            }
            Err(e) => {
                return fail_job(
                    cfg,
                    dir,
                    Some(cfg.train_episodes),
                    format!("test episode {ep}: {e}"),
                )
            }
        }
    }
    if let Err(e) = write_atomic(&dir.join("test.csv"), &results::to_csv(&tests)) {
        return fail_job(cfg, dir, None, e.to_string());
    }
    if opts.save_weights {
        if let Err(e) = agent.save(&dir.join("agent.safetensors")) {
            return fail_job(cfg, dir, None, format!("saving weights: {e}"));
        }
    }
    let test_returns: Vec<f64> = tests.iter().map(|t| t.ret).collect();
    let (test_mean, test_std) = mean_std(&test_returns);
    let summary = Summary {
        env: cfg.env.clone(),
        algo: cfg.algo.clone(),
        kind: Some(cfg.agent.kind_name().to_string()),
        seed: cfg.seed,
        train_episodes: cfg.train_episodes,
        env_steps,
        test_returns,
        test_mean,
        test_std,
        wall_seconds: started.elapsed().as_secs_f64(),
        abq_bench_version: env!("CARGO_PKG_VERSION").to_string(),
        mujoco_version: crate::mujoco::version_string(),
        config_hash: hash,
    };
    let json = serde_json::to_vec_pretty(&summary).unwrap_or_default();
    if let Err(e) = write_atomic(&dir.join("summary.json"), &json) {
        return fail_job(cfg, dir, None, e.to_string());
    }
    JobOutcome::Done(summary)
}
