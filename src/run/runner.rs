//! Runs a sweep: N jobs at a time, each on one thread and reproducible from its seed;
//! every result file written atomically, `summary.json` last; done jobs are skipped,
//! unfinished and failed ones redone; a folder made by another config is refused.

use crate::agent::{make_agent, Agent};
use crate::env::{self, Env, ModelSource};
use crate::results::{
    self, job_dir, mean_std, write_atomic, Failure, JobStatus, Summary, TestRow, TrainRow,
};
use crate::rng::JobStreams;
use crate::run::checkpoint;
use crate::run::lock::{JobLock, LockError};
use crate::run::rollout::{run_episode, run_random_episode, RolloutError};
use crate::run::tensorboard::Board;
use crate::sweep::config::JobConfig;
use rand_chacha::ChaCha8Rng;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU8, AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

pub use crate::rng::TEST_SEED_OFFSET;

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
    /// Write each job's TensorBoard event file (`<job>/tb/`), live.
    pub tensorboard: bool,
    /// Wall time between checkpoints of a training job (None: only when stopping).
    pub checkpoint_every: Option<Duration>,
    /// Root of the checkpoint folders (None: `checkpoint/` inside each job's folder).
    pub checkpoint_dir: Option<PathBuf>,
    /// Train at most this many episodes per job in this run, then checkpoint and stop.
    pub max_episodes: Option<usize>,
    /// Resume checkpoints written by another build of this version too (their rounding
    /// may differ; the job's summary then lists the other builds).
    pub resume_any_build: bool,
}

impl RunOptions {
    /// Options for `out` with the defaults of `abq-bench run` (one job at a time).
    pub fn new(out: PathBuf, models: ModelSource) -> RunOptions {
        RunOptions {
            out,
            jobs: 1,
            force: false,
            models,
            save_weights: true,
            tensorboard: true,
            checkpoint_every: Some(DEFAULT_CHECKPOINT_EVERY),
            checkpoint_dir: None,
            max_episodes: None,
            resume_any_build: false,
        }
    }
}

/// Checkpoint interval when neither the YAML nor the CLI sets one.
pub const DEFAULT_CHECKPOINT_EVERY: Duration = Duration::from_secs(600);

/// Why jobs stop before they finish.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum StopReason {
    /// `--max-episodes` reached (per job).
    EpisodeBudget,
    /// `--max-time` spent.
    TimeBudget,
    /// SIGTERM (schedulers send it before a kill).
    Terminated,
    /// Ctrl-C (SIGINT).
    Interrupted,
}

/// The stop request shared by the CLI's signal handlers and the running jobs; jobs poll
/// it at episode boundaries.
#[derive(Debug, Default)]
pub struct StopSignal {
    reason: AtomicU8,
    deadline: Option<Instant>,
}

impl StopSignal {
    /// No deadline.
    pub fn new() -> StopSignal {
        StopSignal::default()
    }

    /// Stops once `budget` from now has passed.
    pub fn with_budget(budget: Duration) -> StopSignal {
        StopSignal {
            reason: AtomicU8::new(0),
            deadline: Some(Instant::now() + budget),
        }
    }

    /// Asks every job to stop; the strongest reason asked for wins (Ctrl-C over SIGTERM
    /// over the time budget).
    pub fn request(&self, r: StopReason) {
        self.reason.fetch_max(r as u8 + 1, Ordering::SeqCst);
    }

    /// The reason to stop, if any.
    pub fn requested(&self) -> Option<StopReason> {
        let r = match self.reason.load(Ordering::SeqCst) {
            0 => None,
            1 => Some(StopReason::EpisodeBudget),
            2 => Some(StopReason::TimeBudget),
            3 => Some(StopReason::Terminated),
            _ => Some(StopReason::Interrupted),
        };
        r.or_else(|| {
            self.deadline
                .filter(|d| Instant::now() >= *d)
                .map(|_| StopReason::TimeBudget)
        })
    }
}

/// The progress rule, written once: whether a stop for `reason` is honoured by a worker
/// or a job that has finished `done` units in this run (jobs for a worker, episodes for a
/// job). A signal is honoured at once; a time budget only once one unit is done, so that
/// no budget, however short, keeps a sweep from progressing; the episode budget is per
/// job ([`stop_before_episode`]), never a reason to stop the sweep.
pub fn honoured(reason: StopReason, done: usize) -> bool {
    match reason {
        StopReason::EpisodeBudget => false,
        StopReason::TimeBudget => done > 0,
        StopReason::Terminated | StopReason::Interrupted => true,
    }
}

/// Why a job stops before its next episode, if at all: its `--max-episodes` budget
/// (`max_episodes`) spent by the `done` episodes of this run, else the sweep's request
/// (`requested`) when the progress rule ([`honoured`]) lets it.
pub fn stop_before_episode(
    max_episodes: Option<usize>,
    requested: Option<StopReason>,
    done: usize,
) -> Option<StopReason> {
    if max_episodes.is_some_and(|n| done >= n) {
        return Some(StopReason::EpisodeBudget);
    }
    requested.filter(|&r| honoured(r, done))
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
    /// Stopped at an episode boundary; resumable from its checkpoint.
    Stopped {
        /// Why.
        reason: StopReason,
        /// Training episodes done.
        episode: usize,
        /// Training episodes of the job.
        of: usize,
        /// Test episodes done.
        test_episode: usize,
        /// Test episodes of the job.
        tests_of: usize,
        /// A checkpoint holds the job's position (false: it could not be written, and
        /// the next run starts the job over).
        checkpoint: bool,
        /// Writing this run's checkpoint failed but an older one remains, which the next
        /// run resumes from: its position ("episode 25 of 200"); `checkpoint` is then true.
        older_checkpoint: Option<String>,
        /// Runs in a row, this one included, that stopped the job without it finishing
        /// an episode (0: this run made progress); at [`STALL_LIMIT`] re-running as is
        /// will not help.
        stalled_runs: u32,
    },
    /// Not started: the sweep was stopped first.
    NotStarted,
    /// Another run holds the job's lock.
    Busy(String),
    /// After the lock was taken the folder turned out to hold another config's job.
    Conflict(String),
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
    /// Something the user should know about a job (resumed, checkpoint refused, lock
    /// taken over).
    fn note(&self, _job: &JobConfig, _text: &str) {}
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
    /// summary.json is there but a file every run writes is not (the folder was damaged
    /// after or while the job ran): the job is run again, and this says why.
    pub incomplete: Option<String>,
}

/// Checks every job's folder and decides what to run.
pub fn plan(jobs: &[JobConfig], opts: &RunOptions) -> Result<Vec<PlannedJob>, RunError> {
    let mut out = Vec::new();
    let mut conflicts = Vec::new();
    for cfg in jobs {
        let dir = job_dir(&opts.out, &cfg.env, &cfg.algo, cfg.seed);
        let hash = cfg.hash();
        let mut done = None;
        let mut incomplete = None;
        let before = conflicts.len();
        let cfg_path = dir.join("config.yaml");
        if cfg_path.exists() && !opts.force {
            let found = crate::fsafe::read_to_string(&cfg_path)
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
                Ok(JobStatus::Done(s)) if s.config_hash == hash => {
                    match results::missing_run_files(&dir).as_slice() {
                        [] => done = Some(s),
                        missing => {
                            incomplete = Some(format!(
                                "summary.json is there but {} is missing: the folder is incomplete, so the job runs again",
                                missing.join(", ")
                            ))
                        }
                    }
                }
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
            incomplete,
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
    /// Why the sweep stopped early, if it did.
    pub stopped: Option<StopReason>,
}

impl SweepOutcome {
    /// Count of jobs with the given outcome kind.
    pub fn count(&self, f: impl Fn(&JobOutcome) -> bool) -> usize {
        self.jobs.iter().filter(|(_, o)| f(o)).count()
    }
}

/// Runs the planned jobs, `opts.jobs` at a time; `stop` is polled between episodes.
pub fn run(
    planned: &[PlannedJob],
    opts: &RunOptions,
    progress: &dyn Progress,
    stop: &StopSignal,
) -> SweepOutcome {
    let to_run: Vec<&PlannedJob> = planned.iter().filter(|p| p.done.is_none()).collect();
    let configs: Vec<JobConfig> = to_run.iter().map(|p| p.config.clone()).collect();
    let total: u64 = configs
        .iter()
        .map(|c| (c.train_episodes + c.test_episodes) as u64)
        .sum();
    progress.sweep_started(&configs, planned.len() - to_run.len(), total);
    for p in &to_run {
        if let Some(why) = &p.incomplete {
            progress.note(&p.config, why);
        }
    }
    let results: Mutex<Vec<Option<JobOutcome>>> = Mutex::new(vec![None; to_run.len()]);
    let next = AtomicUsize::new(0);
    let workers = opts.jobs.max(1).min(to_run.len().max(1));
    std::thread::scope(|s| {
        for slot in 0..workers {
            let (next, results, to_run) = (&next, &results, &to_run);
            s.spawn(move || {
                let mut ran = 0usize;
                loop {
                    // A worker takes no new job once the rule says stop: a time budget after
                    // it has run one (which finished an episode), a signal at once.
                    let sweep_stopped = stop.requested().is_some_and(|r| honoured(r, ran));
                    if sweep_stopped {
                        break;
                    }
                    let i = next.fetch_add(1, Ordering::SeqCst);
                    if i >= to_run.len() {
                        break;
                    }
                    ran += 1;
                    let job = to_run[i];
                    progress.job_started(slot, &job.config);
                    let outcome = run_locked(job, opts, slot, progress, stop);
                    progress.job_finished(slot, &job.config, &outcome);
                    if let Ok(mut r) = results.lock() {
                        r[i] = Some(outcome);
                    }
                }
            });
        }
    });
    let mut ran = results.into_inner().unwrap_or_default().into_iter();
    let jobs: Vec<(String, JobOutcome)> = planned
        .iter()
        .map(|p| {
            let o = match &p.done {
                Some(s) => JobOutcome::Skipped(s.clone()),
                None => ran.next().flatten().unwrap_or(JobOutcome::NotStarted),
            };
            (p.config.key(), o)
        })
        .collect();
    let stopped = jobs
        .iter()
        .filter_map(|(_, o)| match o {
            JobOutcome::Stopped { reason, .. } => Some(*reason),
            _ => None,
        })
        .chain(stop.requested())
        .max();
    SweepOutcome { jobs, stopped }
}

/// Takes the job's lock, checks the folder again (another run may have finished it or
/// written another config meanwhile), then runs it; a panic becomes a failure.
fn run_locked(
    job: &PlannedJob,
    opts: &RunOptions,
    slot: usize,
    progress: &dyn Progress,
    stop: &StopSignal,
) -> JobOutcome {
    let lock = match JobLock::acquire(&job.dir) {
        Ok(l) => l,
        Err(LockError::Busy(h)) => {
            return JobOutcome::Busy(h.map_or("another process".into(), |h| h.to_string()))
        }
        // Unusable input, like a folder of another config: nothing of the job is touched.
        Err(e @ LockError::NotAFile { .. }) => return JobOutcome::Conflict(e.to_string()),
        Err(e) => return fail_job(&job.config, &job.dir, None, JobError::Lock(e)),
    };
    if let Some(h) = &lock.stale {
        progress.note(
            &job.config,
            &format!("took over the lock of a run that is gone ({h})"),
        );
    }
    match plan(std::slice::from_ref(&job.config), opts) {
        Ok(p) => {
            if let Some(s) = p.into_iter().next().and_then(|p| p.done) {
                return JobOutcome::Skipped(s);
            }
        }
        Err(e) => return JobOutcome::Conflict(e.to_string()),
    }
    if let Err(e) = check_job_files(&job.dir, opts) {
        return JobOutcome::Conflict(e);
    }
    let cfg = &job.config;
    let place = checkpoint::place(
        &job.dir,
        opts.checkpoint_dir.as_deref(),
        (&cfg.env, &cfg.algo, cfg.seed),
        &cfg.hash(),
    );
    // Under a shared --checkpoint-dir another sweep (another --out) may run this very job:
    // one writer per checkpoint too.
    let ckpt_lock = match &place.legacy {
        None => None,
        Some(_) => match JobLock::acquire(&place.dir) {
            Ok(l) => Some(l),
            Err(LockError::Busy(h)) => {
                let who = h.map_or("another process".into(), |h| h.to_string());
                return JobOutcome::Busy(format!(
                    "{who} (it holds the checkpoint {})",
                    place.dir.display()
                ));
            }
            Err(e @ LockError::NotAFile { .. }) => return JobOutcome::Conflict(e.to_string()),
            // A checkpoint folder that cannot be made at all: the job runs, and its first
            // checkpoint says that none could be written.
            Err(_) => None,
        },
    };
    let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        run_job(&job.config, &job.dir, &place, opts, slot, progress, stop)
    }))
    .unwrap_or_else(|panic| {
        let what = panic
            .downcast_ref::<String>()
            .cloned()
            .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_default();
        fail_job(&job.config, &job.dir, None, JobError::Panic(what))
    });
    drop(ckpt_lock);
    drop(lock);
    outcome
}

/// Why a job failed: the one error of the run path; its message is the `error` of the
/// job's failure.json.
#[derive(Debug, thiserror::Error)]
pub enum JobError {
    /// The env could not be made.
    #[error(transparent)]
    Env(#[from] env::EnvError),
    /// The agent could not be built.
    #[error(transparent)]
    Agent(#[from] crate::agent::AgentError),
    /// A training episode failed.
    #[error("{}", train_failure(.0))]
    TrainEpisode(RolloutError),
    /// A test episode failed.
    #[error("test episode {episode}: {source}")]
    TestEpisode {
        /// Test episode index.
        episode: usize,
        /// What failed.
        source: RolloutError,
    },
    /// A result file could not be written.
    #[error(transparent)]
    Results(#[from] results::ResultsError),
    /// The config could not be written as YAML.
    #[error("cannot serialise the config: {0}")]
    Config(serde_yaml::Error),
    /// The checkpoint exists but cannot be read (permission, I/O): it is kept.
    #[error("cannot read the checkpoint (kept as it is; fix the error and run again): {0}")]
    CheckpointUnreadable(checkpoint::CheckpointError),
    /// The trained agent's weights could not be saved.
    #[error("saving weights: {0}")]
    SaveWeights(crate::agent::AgentError),
    /// The job's lock could not be taken (other than by a live run).
    #[error(transparent)]
    Lock(LockError),
    /// A state the job's code cannot reach.
    #[error("internal error: {0}")]
    Internal(&'static str),
    /// The job's code panicked (the panic's message).
    #[error("internal error (panic): {0}")]
    Panic(String),
}

/// A training episode's failure as failure.json words it.
fn train_failure(e: &RolloutError) -> String {
    match e {
        RolloutError::Env(e) => format!("env error: {e}"),
        RolloutError::Agent(e) => format!("agent error: {e}"),
        RolloutError::Watcher(e) => e.clone(),
    }
}

fn fail_job(cfg: &JobConfig, dir: &Path, episode: Option<usize>, error: JobError) -> JobOutcome {
    let f = Failure {
        env: cfg.env.clone(),
        algo: cfg.algo.clone(),
        seed: cfg.seed,
        error: error.to_string(),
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

/// The files a job writes into its folder, besides its checkpoint.
fn job_files(opts: &RunOptions) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = [
        "config.yaml",
        "train.csv",
        "test.csv",
        "summary.json",
        "failure.json",
    ]
    .iter()
    .map(PathBuf::from)
    .collect();
    if opts.save_weights {
        files.push("agent.safetensors".into());
    }
    if opts.tensorboard {
        files.push(Path::new(crate::run::tensorboard::DIR).join(crate::run::tensorboard::FILE));
    }
    files
}

/// Refuses, before anything is trained, a job folder where a file the job will write is a
/// symlink, a FIFO or a folder (each write would refuse it anyway, but only once the
/// training it would hold had been spent).
fn check_job_files(dir: &Path, opts: &RunOptions) -> Result<(), String> {
    let tb = dir.join(crate::run::tensorboard::DIR);
    let tb_is_dir = std::fs::symlink_metadata(&tb).map_or(true, |m| m.is_dir());
    if opts.tensorboard && !tb_is_dir {
        return Err(format!(
            "{}: not a folder; refusing to write into it (remove it, and run again)",
            tb.display()
        ));
    }
    for f in job_files(opts) {
        let p = dir.join(f);
        crate::fsafe::check_target(&p).map_err(|e| format!("{}: {e}", p.display()))?;
    }
    Ok(())
}

/// Clears what a previous attempt left that must not outlive this one, and writes
/// `config.yaml`.
fn prepare_dir(cfg: &JobConfig, dir: &Path) -> Result<(), JobError> {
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
    write_config(cfg, dir)
}

/// Writes the job's `config.yaml`.
fn write_config(cfg: &JobConfig, dir: &Path) -> Result<(), JobError> {
    let yaml = serde_yaml::to_string(cfg).map_err(JobError::Config)?;
    Ok(write_atomic(&dir.join("config.yaml"), yaml.as_bytes())?)
}

/// With `--resume-any-build`: the checkpoint moved aside (as another build's) that holds
/// this job and config further along than the one in `ckpt_dir`, if any.
fn further_aside(cfg: &JobConfig, ckpt_dir: &Path, place: &checkpoint::Place) -> Option<PathBuf> {
    let (key, hash) = (cfg.key(), cfg.hash());
    let done = |d: &Path| {
        checkpoint::read_manifest(d)
            .ok()
            .flatten()
            .filter(|m| m.job == key && m.config_hash == hash)
            .filter(|m| m.abq_bench_version == env!("CARGO_PKG_VERSION"))
            .map(|m| m.episodes_done())
    };
    let here = done(ckpt_dir);
    checkpoint::asides(&place.dir)
        .into_iter()
        .filter_map(|d| done(&d).map(|n| (n, d)))
        .filter(|(n, _)| here.is_none_or(|h| *n > h))
        .max_by_key(|(n, _)| *n)
        .map(|(_, d)| d)
}

/// Runs in a row that may stop a job without it finishing an episode before a run says
/// so and exits [`JobOutcome::Stopped`] with `stalled` set: a loop of requeues or re-runs
/// that never gets through one episode ends instead of going on for ever.
pub const STALL_LIMIT: u32 = 3;

/// A job's state between episodes (of training or of the test phase): what a checkpoint
/// holds.
struct Training {
    train_env: Box<dyn Env>,
    agent: Box<dyn Agent>,
    rng: ChaCha8Rng,
    rows: Vec<TrainRow>,
    env_steps: u64,
    /// Wall seconds of earlier runs of this job (resumed from a checkpoint).
    wall_before: f64,
    /// The test phase, once training is done.
    test: Option<Testing>,
    /// Resumed from a checkpoint that is still on disk.
    resumed: bool,
    /// Runs in a row before this one that stopped the job without finishing an episode.
    stalled_runs: u32,
    /// Other builds that ran earlier parts of the job, oldest first.
    other_builds: Vec<String>,
}

/// The greedy test phase's own env, RNG stream and rows.
struct Testing {
    env: Box<dyn Env>,
    rng: ChaCha8Rng,
    rows: Vec<TestRow>,
}

impl Testing {
    /// The test env and stream of a job that has just finished training.
    fn fresh(cfg: &JobConfig, opts: &RunOptions) -> Result<Testing, JobError> {
        let mut env = env::make(&cfg.env, &cfg.env_kwargs, &opts.models)?;
        let streams = JobStreams::of(cfg.seed, cfg.rng_streams);
        env.set_reset_rng(streams.test_env());
        Ok(Testing {
            env,
            rng: streams.test_loop(),
            // Grown as episodes end: a capacity from the count is an allocation that a
            // large count turns into an abort (the sweep checks the count, not this).
            rows: Vec::new(),
        })
    }
}

impl Training {
    /// Fresh envs, RNG and agent from the job's seed.
    fn fresh(cfg: &JobConfig, opts: &RunOptions) -> Result<Training, JobError> {
        let mut train_env = env::make(&cfg.env, &cfg.env_kwargs, &opts.models)?;
        let streams = JobStreams::of(cfg.seed, cfg.rng_streams);
        // The env's reset noise is set here, before its first reset, which then passes no
        // seed (the same draws as `reset(seed)` under layout 1).
        train_env.set_reset_rng(streams.train_env());
        let mut init = streams.agent_init();
        let spec = train_env.spec().clone();
        let agent = make_agent(
            &cfg.agent,
            spec.obs_dim,
            &spec.action_low,
            &spec.action_high,
            &mut init,
        )?;
        Ok(Training {
            train_env,
            agent,
            rng: streams.train_loop(init),
            rows: Vec::new(), // grown as episodes end, as Testing's
            env_steps: 0,
            wall_before: 0.0,
            test: None,
            resumed: false,
            stalled_runs: 0,
            other_builds: Vec::new(),
        })
    }

    /// The job's state from its checkpoint when there is a good one, else fresh; a
    /// refused checkpoint is reported and the job starts over (one refused only as another
    /// build's is first moved aside); one that cannot be read (permission, I/O) is kept
    /// and the job fails with the reason.
    fn start(
        cfg: &JobConfig,
        opts: &RunOptions,
        ckpt_dir: &Path,
        place: &checkpoint::Place,
        progress: &dyn Progress,
    ) -> Result<Training, JobError> {
        let aside = match opts.resume_any_build {
            true => further_aside(cfg, ckpt_dir, place),
            false => None,
        };
        if let Some(from) = aside {
            let mut t = Training::fresh(cfg, opts)?;
            match checkpoint::read(&from, cfg, t.agent.as_mut(), true) {
                Ok(Some(r)) => {
                    progress.note(
                        cfg,
                        &format!(
                            "the checkpoint moved aside to {} is further",
                            from.display()
                        ),
                    );
                    t.resume(cfg, opts, r, progress)?;
                    // Its position is written to the job's own folder from now on.
                    t.resumed = false;
                    return Ok(t);
                }
                Ok(None) => {}
                Err(e) => progress.note(
                    cfg,
                    &format!("the checkpoint moved aside is refused too: {e}"),
                ),
            }
        }
        let mut t = Training::fresh(cfg, opts)?;
        match checkpoint::read(ckpt_dir, cfg, t.agent.as_mut(), opts.resume_any_build) {
            Ok(None) => Ok(t),
            Ok(Some(r)) => {
                t.resume(cfg, opts, r, progress)?;
                Ok(t)
            }
            Err(e) if e.io => Err(JobError::CheckpointUnreadable(e)),
            Err(e) if e.other_build => {
                let build = checkpoint::read_manifest(ckpt_dir)
                    .ok()
                    .flatten()
                    .map(|m| m.build_id)
                    .unwrap_or_default();
                let kept = match checkpoint::move_aside(ckpt_dir, &place.dir, &build) {
                    Ok(to) => format!(
                        "; it is kept, moved aside to {}, until the job is done (`run --resume-any-build` resumes it)",
                        to.display()
                    ),
                    Err(me) => format!("; moving it aside failed ({me}), so it is replaced"),
                };
                progress.note(
                    cfg,
                    &format!("checkpoint refused, starting over: {e}{kept}"),
                );
                Training::fresh(cfg, opts)
            }
            Err(e) => {
                progress.note(cfg, &format!("checkpoint refused, starting over: {e}"));
                Training::fresh(cfg, opts)
            }
        }
    }

    /// Continues from the checkpoint `r` read into this state's agent.
    fn resume(
        &mut self,
        cfg: &JobConfig,
        opts: &RunOptions,
        r: checkpoint::Resumed,
        progress: &dyn Progress,
    ) -> Result<(), JobError> {
        let t = self;
        let m = &r.manifest;
        let at = position(cfg, m);
        progress.note(
            cfg,
            &format!(
                "resuming at {at} (checkpoint written {})",
                crate::run::status::ago(m.written_unix)
            ),
        );
        t.train_env.set_reset_rng(r.env_rng);
        t.rng = r.rng;
        t.env_steps = m.env_steps;
        t.wall_before = m.wall_seconds;
        t.stalled_runs = m.stalled_runs;
        t.other_builds = m.other_builds.clone();
        if m.build_id != checkpoint::build_id() {
            progress.note(
                cfg,
                &format!(
                    "the checkpoint was written by another build ({}); from here on the job runs on this one's rounding",
                    &m.build_id[..m.build_id.len().min(12)]
                ),
            );
            t.other_builds.push(m.build_id.clone());
        }
        t.resumed = true;
        t.rows = r.rows;
        if let Some(rt) = r.test {
            let mut test = Testing::fresh(cfg, opts)?;
            test.env.set_reset_rng(rt.env_rng);
            test.rng = rt.rng;
            test.rows = rt.rows;
            t.test = Some(test);
        }
        Ok(())
    }

    fn episode(&self) -> usize {
        self.rows.len()
    }

    /// Training plus test episodes done: a checkpoint's position.
    fn episodes_done(&self) -> usize {
        self.rows.len() + self.test.as_ref().map_or(0, |t| t.rows.len())
    }

    fn checkpoint(
        &self,
        cfg: &JobConfig,
        dir: &Path,
        wall: f64,
        stalled_runs: u32,
    ) -> Result<checkpoint::Written, checkpoint::CheckpointError> {
        checkpoint::write(
            dir,
            cfg,
            &checkpoint::JobState {
                episode: self.episode(),
                env_steps: self.env_steps,
                wall_seconds: wall,
                rows: &self.rows,
                rng: &self.rng,
                env_rng: self.train_env.reset_rng(),
                test: self.test.as_ref().map(|t| checkpoint::TestState {
                    rows: &t.rows,
                    rng: &t.rng,
                    env_rng: t.env.reset_rng(),
                }),
                stalled_runs,
                other_builds: &self.other_builds,
            },
            self.agent.as_ref(),
        )
    }
}

/// One job: the paper's Algorithm 1 for `train_episodes`, then greedy test episodes with
/// no updates and an env and RNG stream of their own; either phase resumes from a
/// checkpoint when there is one.
fn run_job(
    cfg: &JobConfig,
    dir: &Path,
    place: &checkpoint::Place,
    opts: &RunOptions,
    slot: usize,
    progress: &dyn Progress,
    stop: &StopSignal,
) -> JobOutcome {
    let mut job = JobRun {
        cfg,
        dir,
        opts,
        slot,
        progress,
        stop,
        ckpt_dir: place.resolve(&cfg.key(), &cfg.hash()),
        started: Instant::now(),
        episodes_this_run: 0,
        saved_at: None,
        board: None,
    };
    if let Err(e) = prepare_dir(cfg, dir) {
        return fail_job(cfg, dir, None, e);
    }
    let mut t = match Training::start(cfg, opts, &job.ckpt_dir, place, progress) {
        Ok(t) => t,
        Err(e) => return fail_job(cfg, dir, None, e),
    };
    if opts.tensorboard {
        job.open_board(&t);
    }
    if t.test.is_none() {
        match job.train(&mut t) {
            Ok(None) => {}
            Ok(Some(reason)) => return job.stopped(&t, reason),
            Err((episode, e)) => return fail_job(cfg, dir, episode, e),
        }
    }
    match job.test(&mut t) {
        Ok(None) => {}
        Ok(Some(reason)) => return job.stopped(&t, reason),
        Err(e) => return fail_job(cfg, dir, Some(cfg.train_episodes), e),
    }
    if let Err(e) = job.restore_missing(&t) {
        return fail_job(cfg, dir, None, e);
    }
    let tests = t.test.as_ref().map_or(&[][..], |x| &x.rows[..]);
    let wall = job.wall(&t);
    job.log(|b| b.tests_done(wall, t.env_steps, tests));
    let outcome = finish_job(cfg, dir, opts, &t, job.wall(&t));
    if matches!(outcome, JobOutcome::Done(_)) {
        place.remove(&job.ckpt_dir);
    }
    outcome
}

/// What one run of a job works with: its config and folders, the run's options, and
/// where it reports.
struct JobRun<'a> {
    cfg: &'a JobConfig,
    dir: &'a Path,
    opts: &'a RunOptions,
    slot: usize,
    progress: &'a dyn Progress,
    stop: &'a StopSignal,
    ckpt_dir: PathBuf,
    started: Instant,
    /// Episodes (training or test) this run has finished.
    episodes_this_run: usize,
    /// The position (episodes done) of the last checkpoint this run wrote.
    saved_at: Option<usize>,
    /// The job's TensorBoard event file, when it is written.
    board: Option<Board>,
}

impl JobRun<'_> {
    /// (Re)writes the job's event file from the rows it starts from (a checkpoint's, or
    /// none); a failure is said once and the job goes on without it.
    fn open_board(&mut self, t: &Training) {
        match Board::open(self.dir, self.cfg.agent.kind(), &t.rows, t.wall_before) {
            Ok(b) => self.board = Some(b),
            Err(e) => self.progress.note(
                self.cfg,
                &format!("TensorBoard file not written ({e}); the job goes on without it"),
            ),
        }
    }

    /// Appends to the event file; on an error says so and stops writing it (results
    /// never depend on it).
    fn log(&mut self, f: impl FnOnce(&mut Board) -> std::io::Result<()>) {
        let Some(b) = self.board.as_mut() else { return };
        if let Err(e) = f(b) {
            let path = b.path().display().to_string();
            self.board = None;
            self.progress.note(
                self.cfg,
                &format!("TensorBoard file {path} not written any more ({e}); the job goes on"),
            );
        }
    }

    /// Wall seconds of the job so far, earlier runs included.
    fn wall(&self, t: &Training) -> f64 {
        t.wall_before + self.started.elapsed().as_secs_f64()
    }

    /// Why to stop before the next episode, if at all. A time budget is honoured only
    /// once this run has finished an episode of the job, so that no budget, however
    /// short, can keep a sweep from progressing; signals are honoured at once.
    fn stop_now(&self) -> Option<StopReason> {
        stop_before_episode(
            self.opts.max_episodes,
            self.stop.requested(),
            self.episodes_this_run,
        )
    }

    /// One more episode finished: count it, and checkpoint when one is due (not after
    /// the last test episode: the job is about to write its results).
    fn finished_episode(&mut self, t: &Training, last_ckpt: &mut Instant) {
        self.episodes_this_run += 1;
        let cfg = self.cfg;
        let last = t
            .test
            .as_ref()
            .is_some_and(|x| x.rows.len() >= cfg.test_episodes);
        let due = self
            .opts
            .checkpoint_every
            .is_some_and(|every| last_ckpt.elapsed() >= every);
        if due && !last {
            match t.checkpoint(cfg, &self.ckpt_dir, self.wall(t), 0) {
                Ok(_) => self.saved_at = Some(t.episodes_done()),
                Err(e) => self
                    .progress
                    .note(cfg, &format!("could not write the checkpoint: {e}")),
            }
            *last_ckpt = Instant::now();
        }
    }

    /// Writes again, from the job's state, the files of its folder that were deleted
    /// while it ran (the whole results folder removed, say), and says so: summary.json,
    /// written next, commits a job only with every file of it there.
    fn restore_missing(&mut self, t: &Training) -> Result<(), JobError> {
        let mut gone = Vec::new();
        if !self.dir.join("config.yaml").is_file() {
            write_config(self.cfg, self.dir)?;
            gone.push("config.yaml");
        }
        if !t.rows.is_empty() && !self.dir.join("train.csv").is_file() {
            self.write_train(&t.rows)?;
            gone.push("train.csv");
        }
        let tb = self
            .dir
            .join(crate::run::tensorboard::DIR)
            .join(crate::run::tensorboard::FILE);
        // (Also when opening it failed earlier: the folder may have gone in between.)
        if self.opts.tensorboard && !tb.is_file() {
            self.open_board(t);
            gone.push("the TensorBoard file");
        }
        if !gone.is_empty() {
            self.progress.note(
                self.cfg,
                &format!(
                    "{} of {} deleted while the job ran; written again from the job's state",
                    gone.join(", "),
                    self.dir.display()
                ),
            );
        }
        Ok(())
    }

    fn write_train(&self, rows: &[TrainRow]) -> Result<(), results::ResultsError> {
        match rows.is_empty() {
            // No rows yet: no file (a CSV without rows would not even have its header).
            true => Ok(()),
            false => write_atomic(&self.dir.join("train.csv"), &results::to_csv(rows)),
        }
    }

    /// The training episodes left: `Ok(None)` when all are done (the test phase is then
    /// set up), `Ok(Some(reason))` when a stop came first (the caller checkpoints),
    /// `Err((episode, message))` on failure. Flushes train.csv every 20 s.
    fn train(&mut self, t: &mut Training) -> Result<Option<StopReason>, (Option<usize>, JobError)> {
        let cfg = self.cfg;
        // A resumed curve replaces whatever a killed run flushed after its checkpoint.
        self.write_train(&t.rows)
            .map_err(|e| (Some(t.episode()), e.into()))?;
        let mut returns: Vec<f64> = t.rows.iter().map(|r| r.ret).collect();
        let (mut last_flush, mut last_ckpt) = (Instant::now(), Instant::now());
        while t.episode() < cfg.train_episodes {
            let ep = t.episode();
            if let Some(reason) = self.stop_now() {
                return Ok(Some(reason));
            }
            if let Err(e) = self.train_episode(t, &mut returns) {
                let _ = self.write_train(&t.rows);
                return Err((Some(ep), e));
            }
            // Flush the curve now and then, so an interrupted job still shows how far it got.
            if last_flush.elapsed() > Duration::from_secs(20) {
                self.write_train(&t.rows)
                    .map_err(|e| (Some(ep), e.into()))?;
                last_flush = Instant::now();
            }
            if t.episode() < cfg.train_episodes {
                self.finished_episode(t, &mut last_ckpt);
            } else {
                self.episodes_this_run += 1;
            }
        }
        self.write_train(&t.rows).map_err(|e| (None, e.into()))?;
        t.test = Some(Testing::fresh(cfg, self.opts).map_err(|e| (None, e))?);
        Ok(None)
    }

    /// One training episode (the env's reset stream was set from the job's streams),
    /// its row and its progress line.
    fn train_episode(&mut self, t: &mut Training, returns: &mut Vec<f64>) -> Result<(), JobError> {
        let ep = t.episode();
        let stats = run_episode(
            t.train_env.as_mut(),
            t.agent.as_mut(),
            true,
            None,
            &mut t.rng,
        )
        .map_err(JobError::TrainEpisode)?;
        t.env_steps += stats.length as u64;
        returns.push(stats.ret);
        let w = self.wall(t);
        t.rows.push(TrainRow {
            episode: ep,
            env_steps: t.env_steps,
            ret: stats.ret,
            length: stats.length,
            exploration: stats.exploration,
            loss: stats.loss,
            wall_seconds: w,
            mean_q: stats.mean_q,
        });
        if let Some(row) = t.rows.last() {
            self.log(|b| b.train_episode(row));
        }
        self.progress.episode_done(
            self.slot,
            self.cfg,
            &EpisodeEvent {
                phase: Phase::Train,
                episode: ep,
                ret: stats.ret,
                moving_avg: moving_avg(returns, 100),
                steps_per_s: t.env_steps as f64 / w.max(1e-9),
            },
        );
        Ok(())
    }

    /// The greedy test episodes left (the test env's own stream): `Ok(None)`
    /// when all are done, `Ok(Some(reason))` when a stop came first.
    fn test(&mut self, t: &mut Training) -> Result<Option<StopReason>, JobError> {
        let cfg = self.cfg;
        if t.test.is_none() {
            t.test = Some(Testing::fresh(cfg, self.opts)?);
        }
        let mut returns: Vec<f64> = t.test.iter().flat_map(|x| &x.rows).map(|r| r.ret).collect();
        let (test_started, mut test_steps) = (Instant::now(), 0u64);
        let mut last_ckpt = Instant::now();
        loop {
            let Some(x) = t.test.as_mut() else {
                return Err(JobError::Internal("no test phase"));
            };
            let ep = x.rows.len();
            if ep >= cfg.test_episodes {
                return Ok(None);
            }
            if let Some(reason) = self.stop_now() {
                return Ok(Some(reason));
            }
            // The test env's reset stream was set from the job's streams (Testing::fresh).
            let seed = None;
            let s = match crate::planted::weakened_test_episode(cfg.seed, ep) {
                Some(mut r) => run_random_episode(x.env.as_mut(), seed, &mut r),
                None => run_episode(x.env.as_mut(), t.agent.as_mut(), false, seed, &mut x.rng),
            }
            .map_err(|source| JobError::TestEpisode {
                episode: ep,
                source,
            })?;
            test_steps += s.length as u64;
            x.rows.push(TestRow {
                episode: ep,
                ret: s.ret,
                length: s.length,
            });
            returns.push(s.ret);
            self.progress.episode_done(
                self.slot,
                cfg,
                &EpisodeEvent {
                    phase: Phase::Test,
                    episode: ep,
                    ret: s.ret,
                    moving_avg: moving_avg(&returns, 100),
                    steps_per_s: test_steps as f64 / test_started.elapsed().as_secs_f64().max(1e-9),
                },
            );
            self.finished_episode(t, &mut last_ckpt);
        }
    }

    /// Stopped on purpose: flush the curve, make sure a checkpoint holds the job's
    /// position, say how far it got. A run that finished no episode of the job leaves its
    /// checkpoint's data as it is and counts the stall in its manifest.
    fn stopped(&self, t: &Training, reason: StopReason) -> JobOutcome {
        let _ = self.write_train(&t.rows);
        let progressed = self.episodes_this_run > 0;
        let stalled_runs = if progressed { 0 } else { t.stalled_runs + 1 };
        let saved = if !progressed && t.resumed {
            checkpoint::mark_stalled(&self.ckpt_dir).map(|_| ())
        } else if self.saved_at == Some(t.episodes_done()) {
            Ok(())
        } else {
            t.checkpoint(self.cfg, &self.ckpt_dir, self.wall(t), stalled_runs)
                .map(|_| ())
        };
        let (checkpoint, older_checkpoint) = match saved {
            Ok(()) => (true, None),
            Err(e) => {
                // The write leaves the previous checkpoint as it was: say which it is.
                let older = checkpoint::read_manifest(&self.ckpt_dir)
                    .ok()
                    .flatten()
                    .map(|m| position(self.cfg, &m));
                let then = match &older {
                    Some(at) => format!(
                        "; the checkpoint at {at} remains, and the next run resumes from it"
                    ),
                    None => String::new(),
                };
                self.progress.note(
                    self.cfg,
                    &format!("could not write the checkpoint: {e}{then}"),
                );
                (older.is_some(), older)
            }
        };
        JobOutcome::Stopped {
            reason,
            episode: t.episode(),
            of: self.cfg.train_episodes,
            test_episode: t.test.as_ref().map_or(0, |x| x.rows.len()),
            tests_of: self.cfg.test_episodes,
            checkpoint,
            older_checkpoint,
            stalled_runs,
        }
    }
}

/// Where a checkpoint stands, as people read it: "episode 25 of 200" in training,
/// "test episode 3 of 100" in the test phase.
fn position(cfg: &JobConfig, m: &checkpoint::Manifest) -> String {
    match &m.test {
        None => format!("episode {} of {}", m.episode, cfg.train_episodes),
        Some(p) => format!("test episode {} of {}", p.episode, cfg.test_episodes),
    }
}

/// Writes test.csv, the weights and, last, summary.json.
fn finish_job(
    cfg: &JobConfig,
    dir: &Path,
    opts: &RunOptions,
    t: &Training,
    wall_seconds: f64,
) -> JobOutcome {
    let (agent, env_steps) = (t.agent.as_ref(), t.env_steps);
    let tests = t.test.as_ref().map_or(&[][..], |x| &x.rows[..]);
    if let Err(e) = write_atomic(&dir.join("test.csv"), &results::to_csv(tests)) {
        return fail_job(cfg, dir, None, e.into());
    }
    if opts.save_weights {
        if let Err(e) = agent.save(&dir.join("agent.safetensors")) {
            return fail_job(cfg, dir, None, JobError::SaveWeights(e));
        }
    }
    let test_returns: Vec<f64> = tests.iter().map(|t| t.ret).collect();
    let (test_mean, test_std) = mean_std(&test_returns);
    let summary = Summary {
        env: cfg.env.clone(),
        algo: cfg.algo.clone(),
        kind: Some(cfg.agent.kind().name().to_string()),
        seed: cfg.seed,
        train_episodes: cfg.train_episodes,
        env_steps,
        test_returns,
        test_mean,
        test_std,
        wall_seconds,
        abq_bench_version: env!("CARGO_PKG_VERSION").to_string(),
        mujoco_version: crate::mujoco::version_string(),
        blas: Some(crate::nn::gemm::provenance()),
        config_hash: cfg.hash(),
        other_builds: t.other_builds.clone(),
    };
    let json = serde_json::to_vec_pretty(&summary).unwrap_or_default();
    if let Err(e) = write_atomic(&dir.join("summary.json"), &json) {
        return fail_job(cfg, dir, None, e.into());
    }
    JobOutcome::Done(summary)
}

#[cfg(test)]
mod tests {
    use super::*;
    use StopReason::*;

    /// One tiny Pendulum job (3 training, 2 test episodes): in-process, no binary spawned.
    fn job() -> JobConfig {
        let yaml = "name: unit
seeds: [0]
train_episodes: 3
test_episodes: 2
algorithms:
  abq: {kind: abq, trunk: [8], value_hidden: 4, branch_hidden: 4, learning_starts: 50, batch_size: 4, buffer_size: 500}
envs:
  - id: Pendulum-v1
";
        let sweep = crate::sweep::config::Sweep::parse(yaml, "unit.yaml").unwrap();
        sweep.jobs.into_iter().next().unwrap()
    }

    fn options(out: &Path, max_episodes: Option<usize>) -> RunOptions {
        let mut o = RunOptions::new(out.to_path_buf(), ModelSource::Embedded);
        o.save_weights = false;
        o.tensorboard = false;
        o.checkpoint_every = None;
        o.max_episodes = max_episodes;
        o
    }

    /// Runs the job once into `out`; its outcome.
    fn once(out: &Path, max_episodes: Option<usize>, stop: &StopSignal) -> JobOutcome {
        let opts = options(out, max_episodes);
        let planned = plan(&[job()], &opts).unwrap();
        let mut o = run(&planned, &opts, &Silent, stop);
        o.jobs.pop().unwrap().1
    }

    /// train.csv without its wall-clock column, and test.csv.
    fn files(out: &Path) -> (Vec<String>, String) {
        let dir = job_dir(out, "Pendulum-v1", "abq", 0);
        let train = std::fs::read_to_string(dir.join("train.csv")).unwrap();
        let train = train
            .lines()
            .map(|l| {
                let cells: Vec<&str> = l.split(',').collect();
                // wall_seconds is the one column that differs run to run.
                let wall = train
                    .lines()
                    .next()
                    .unwrap()
                    .split(',')
                    .position(|c| c == "wall_seconds")
                    .unwrap();
                cells
                    .iter()
                    .enumerate()
                    .filter(|(i, _)| *i != wall)
                    .map(|(_, c)| *c)
                    .collect::<Vec<_>>()
                    .join(",")
            })
            .collect();
        (
            train,
            std::fs::read_to_string(dir.join("test.csv")).unwrap(),
        )
    }

    #[test]
    fn stopped_at_every_episode_boundary_of_both_phases_a_job_ends_in_the_uninterrupted_files() {
        let d = tempfile::tempdir().unwrap();
        let (whole, parts) = (d.path().join("whole"), d.path().join("parts"));
        assert!(matches!(
            once(&whole, None, &StopSignal::new()),
            JobOutcome::Done(_)
        ));
        let mut positions = Vec::new();
        loop {
            match once(&parts, Some(1), &StopSignal::new()) {
                JobOutcome::Stopped {
                    reason: EpisodeBudget,
                    episode,
                    test_episode,
                    checkpoint: true,
                    stalled_runs: 0,
                    ..
                } => positions.push((episode, test_episode)),
                JobOutcome::Done(_) => break,
                other => panic!("{other:?}"),
            }
            assert!(positions.len() < 10, "{positions:?}");
        }
        // One episode a run: three boundaries in training, two in the test phase (the
        // last test episode ends the job); each resume continued where the last stopped.
        assert_eq!(positions, [(1, 0), (2, 0), (3, 0), (3, 1)]);
        assert_eq!(files(&whole), files(&parts));
        let ck = job_dir(&parts, "Pendulum-v1", "abq", 0).join("checkpoint");
        assert!(!ck.exists(), "a done job keeps no checkpoint");
    }

    #[test]
    fn a_time_budget_spent_before_the_first_episode_still_finishes_one_and_checkpoints_it() {
        let d = tempfile::tempdir().unwrap();
        for n in 1..=2 {
            match once(d.path(), None, &StopSignal::with_budget(Duration::ZERO)) {
                JobOutcome::Stopped {
                    reason: TimeBudget,
                    episode,
                    checkpoint: true,
                    stalled_runs: 0,
                    ..
                } => assert_eq!(episode, n),
                other => panic!("{other:?}"),
            }
        }
    }

    #[test]
    fn a_signal_before_the_start_runs_nothing() {
        let d = tempfile::tempdir().unwrap();
        let stop = StopSignal::new();
        stop.request(Terminated);
        assert!(matches!(
            once(d.path(), None, &stop),
            JobOutcome::NotStarted
        ));
        assert!(!job_dir(d.path(), "Pendulum-v1", "abq", 0)
            .join("config.yaml")
            .exists());
    }

    #[test]
    fn a_time_budget_spent_before_the_first_episode_still_lets_one_run() {
        assert_eq!(stop_before_episode(None, Some(TimeBudget), 0), None);
        assert_eq!(
            stop_before_episode(None, Some(TimeBudget), 1),
            Some(TimeBudget)
        );
        // A worker likewise takes its first job, and no other.
        assert!(!honoured(TimeBudget, 0) && honoured(TimeBudget, 1));
    }

    #[test]
    fn signals_stop_at_once_and_the_episode_budget_is_per_job() {
        for r in [Terminated, Interrupted] {
            assert!(honoured(r, 0));
            assert_eq!(stop_before_episode(None, Some(r), 0), Some(r));
        }
        // The sweep-wide episode budget request never stops a worker or a job by itself.
        assert!(!honoured(EpisodeBudget, 5));
        assert_eq!(stop_before_episode(None, Some(EpisodeBudget), 5), None);
        // A job's own budget does, once this run has finished that many episodes.
        assert_eq!(stop_before_episode(Some(2), None, 1), None);
        assert_eq!(stop_before_episode(Some(2), None, 2), Some(EpisodeBudget));
        assert_eq!(
            stop_before_episode(Some(2), Some(Interrupted), 2),
            Some(EpisodeBudget)
        );
        assert_eq!(stop_before_episode(None, None, 1000), None);
    }

    #[test]
    fn the_strongest_reason_asked_for_wins() {
        let s = StopSignal::new();
        assert_eq!(s.requested(), None);
        s.request(TimeBudget);
        s.request(Interrupted);
        s.request(Terminated);
        assert_eq!(s.requested(), Some(Interrupted));
        let spent = StopSignal::with_budget(Duration::ZERO);
        assert_eq!(spent.requested(), Some(TimeBudget));
    }
}
