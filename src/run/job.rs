//! One job: the paper's Algorithm 1 for its training episodes, then its greedy test
//! episodes, as a state machine over one owned [`JobState`] that stops at episode
//! boundaries into a checkpoint and resumes from one; its result files, `summary.json`
//! last. The env and the agent run beside the state, made through a [`Maker`] (the
//! registry's in a run, fakes in this module's tests).

use crate::agent::{make_agent_for, Agent};
use crate::env::{self, Env, EnvSpec, ModelSource};
use crate::results::{self, mean_std, write_atomic, Failure, Summary, TestRow, TrainRow};
use crate::rng::JobStreams;
use crate::run::checkpoint;
use crate::run::lock::LockError;
use crate::run::plan::RunOptions;
use crate::run::rollout::{run_episode, run_random_episode, run_training_episode, RolloutError};
use crate::run::runner::{
    self, stop_before_episode, EpisodeEvent, JobOutcome, Progress, StopReason, StopSignal,
};
use crate::run::state::{JobState, Phase};
use crate::run::tensorboard::Board;
use crate::sweep::config::{JobConfig, TrainBudget};
use rand_chacha::ChaCha8Rng;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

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

pub(super) fn fail_job(
    cfg: &JobConfig,
    dir: &Path,
    episode: Option<usize>,
    error: JobError,
) -> JobOutcome {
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
pub(super) fn check_job_files(dir: &Path, opts: &RunOptions) -> Result<(), String> {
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

/// How a job makes what runs beside its state: a fresh env (one for each phase) and the
/// agent. A run makes them from the registry and the agent config ([`Registry`]); the
/// state machine's tests make fakes.
pub(crate) trait Maker {
    /// A fresh env of the job's env id and kwargs.
    fn env(&self, cfg: &JobConfig) -> Result<Box<dyn Env>, JobError>;
    /// The job's agent for an env of `spec`, its initial weights drawn from `init`.
    fn agent(
        &self,
        cfg: &JobConfig,
        spec: &EnvSpec,
        init: &mut ChaCha8Rng,
    ) -> Result<Box<dyn Agent>, JobError>;
}

/// The registry's envs (models from `models`) and the agents of [`make_agent_for`].
struct Registry<'a> {
    models: &'a ModelSource,
}

impl Maker for Registry<'_> {
    fn env(&self, cfg: &JobConfig) -> Result<Box<dyn Env>, JobError> {
        Ok(env::make(&cfg.env, &cfg.env_kwargs, self.models)?)
    }

    fn agent(
        &self,
        cfg: &JobConfig,
        spec: &EnvSpec,
        init: &mut ChaCha8Rng,
    ) -> Result<Box<dyn Agent>, JobError> {
        Ok(make_agent_for(&cfg.agent, spec.spaces(), init)?)
    }
}

/// What runs beside a job's state: the agent, and the env of the current phase. Each
/// phase runs on an env fresh from the [`Maker`] (a resumed job's is fresh too); the env
/// holds its reset RNG, which is the state's, only for the episode it runs ([`lent`]).
struct Parts {
    env: Box<dyn Env>,
    agent: Box<dyn Agent>,
}

impl Parts {
    /// A fresh env and agent (its weights from the job's streams), and the fresh state of
    /// the job that goes with them.
    fn fresh(maker: &dyn Maker, cfg: &JobConfig) -> Result<(JobState, Parts), JobError> {
        let streams = JobStreams::of(cfg.seed, cfg.rng_streams);
        let env = maker.env(cfg)?;
        let mut init = streams.agent_init();
        let agent = maker.agent(cfg, env.spec(), &mut init)?;
        Ok((JobState::fresh(&streams, init), Parts { env, agent }))
    }
}

/// Runs `episode` on `env` with its reset noise drawn from `reset_rng` (the state's): the
/// env holds the stream for that episode only and hands it back where the episode left
/// it, so between episodes the state alone says where every stream is. (The first reset
/// then passes no seed: the same draws as `reset(seed)` under stream layout 1.)
fn lent<T>(
    env: &mut dyn Env,
    reset_rng: &mut ChaCha8Rng,
    episode: impl FnOnce(&mut dyn Env) -> T,
) -> T {
    env.set_reset_rng(reset_rng.clone());
    let out = episode(env);
    *reset_rng = env.reset_rng().clone();
    out
}

/// One job: the paper's Algorithm 1 for `train_episodes`, then greedy test episodes with
/// no updates and an env and RNG stream of their own; either phase resumes from a
/// checkpoint when there is one.
pub(super) fn run_job(
    cfg: &JobConfig,
    dir: &Path,
    place: &checkpoint::Place,
    opts: &RunOptions,
    slot: usize,
    progress: &dyn Progress,
    stop: &StopSignal,
) -> JobOutcome {
    let maker = Registry {
        models: &opts.models,
    };
    run_job_with(&maker, cfg, dir, place, opts, slot, progress, stop)
}

/// [`run_job`] with the env and agent made by `maker`.
#[allow(clippy::too_many_arguments)]
fn run_job_with(
    maker: &dyn Maker,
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
        maker,
        slot,
        progress,
        stop,
        ckpt_dir: place.resolve(&cfg.key(), &cfg.hash()),
        started: Instant::now(),
        wall_before: 0.0,
        on_disk: false,
        episodes_this_run: 0,
        saved_at: None,
        board: None,
    };
    if let Err(e) = prepare_dir(cfg, dir) {
        return fail_job(cfg, dir, None, e);
    }
    let (mut t, mut parts) = match job.start(place) {
        Ok(x) => x,
        Err(e) => return fail_job(cfg, dir, None, e),
    };
    job.wall_before = t.wall_seconds;
    if opts.tensorboard {
        job.open_board(&t);
    }
    if matches!(t.phase, Phase::Train) {
        match job.train(&mut t, &mut parts) {
            Ok(None) => {}
            Ok(Some(reason)) => return job.stopped(&mut t, &parts, reason),
            Err((episode, e)) => return fail_job(cfg, dir, episode, e),
        }
    }
    match job.test(&mut t, &mut parts) {
        Ok(None) => {}
        Ok(Some(reason)) => return job.stopped(&mut t, &parts, reason),
        Err(e) => return fail_job(cfg, dir, Some(t.episode()), e),
    }
    if let Err(e) = job.restore_missing(&t) {
        return fail_job(cfg, dir, None, e);
    }
    let wall = job.clock(&mut t);
    job.log(|b| b.tests_done(wall, t.env_steps, t.test_rows()));
    let wall = job.clock(&mut t);
    let outcome = finish_job(cfg, dir, opts, &t, parts.agent.as_ref(), wall);
    if matches!(outcome, JobOutcome::Done(_)) {
        place.remove(&job.ckpt_dir);
    }
    outcome
}

/// What one run of a job works with: its config and folders, the run's options, what
/// makes its env and agent, and where it reports; the job's state itself is passed in.
struct JobRun<'a> {
    cfg: &'a JobConfig,
    dir: &'a Path,
    opts: &'a RunOptions,
    maker: &'a dyn Maker,
    slot: usize,
    progress: &'a dyn Progress,
    stop: &'a StopSignal,
    ckpt_dir: PathBuf,
    started: Instant,
    /// Wall seconds of the job's earlier runs (its checkpoint's).
    wall_before: f64,
    /// The state was resumed from the checkpoint in `ckpt_dir`, which is still there.
    on_disk: bool,
    /// Episodes (training or test) this run has finished.
    episodes_this_run: usize,
    /// The position (episodes done) of the last checkpoint this run wrote.
    saved_at: Option<usize>,
    /// The job's TensorBoard event file, when it is written.
    board: Option<Board>,
}

impl JobRun<'_> {
    /// The job's state from its checkpoint when there is a good one, else fresh, with the
    /// env and agent beside it; a refused checkpoint is reported and the job starts over
    /// (one refused only as another build's is first moved aside); one that cannot be read
    /// (permission, I/O) is kept and the job fails with the reason.
    fn start(&mut self, place: &checkpoint::Place) -> Result<(JobState, Parts), JobError> {
        let (cfg, opts, progress) = (self.cfg, self.opts, self.progress);
        let aside = match opts.resume_any_build {
            true => further_aside(cfg, &self.ckpt_dir, place),
            false => None,
        };
        if let Some(from) = aside {
            let (_, mut parts) = Parts::fresh(self.maker, cfg)?;
            match checkpoint::read(&from, cfg, parts.agent.as_mut(), true) {
                Ok(Some((state, m))) => {
                    progress.note(
                        cfg,
                        &format!(
                            "the checkpoint moved aside to {} is further",
                            from.display()
                        ),
                    );
                    let state = self.resumed(state, &m);
                    // Its position is written to the job's own folder from now on.
                    self.on_disk = false;
                    return Ok((state, parts));
                }
                Ok(None) => {}
                Err(e) => progress.note(
                    cfg,
                    &format!("the checkpoint moved aside is refused too: {e}"),
                ),
            }
        }
        let (fresh, mut parts) = Parts::fresh(self.maker, cfg)?;
        match checkpoint::read(
            &self.ckpt_dir,
            cfg,
            parts.agent.as_mut(),
            opts.resume_any_build,
        ) {
            Ok(None) => Ok((fresh, parts)),
            Ok(Some((state, m))) => {
                let state = self.resumed(state, &m);
                self.on_disk = true;
                Ok((state, parts))
            }
            Err(e) if e.io => Err(JobError::CheckpointUnreadable(e)),
            Err(e) if e.other_build => {
                let build = checkpoint::read_manifest(&self.ckpt_dir)
                    .ok()
                    .flatten()
                    .map(|m| m.build_id)
                    .unwrap_or_default();
                let kept = match checkpoint::move_aside(&self.ckpt_dir, &place.dir, &build) {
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
                Parts::fresh(self.maker, cfg)
            }
            Err(e) => {
                progress.note(cfg, &format!("checkpoint refused, starting over: {e}"));
                Parts::fresh(self.maker, cfg)
            }
        }
    }

    /// The state read from the checkpoint `m`, said where it resumes; a checkpoint of
    /// another build adds that build to the job's.
    fn resumed(&self, mut state: JobState, m: &checkpoint::Manifest) -> JobState {
        let cfg = self.cfg;
        self.progress.note(
            cfg,
            &format!(
                "resuming at {} (checkpoint written {})",
                state.position(cfg),
                crate::run::status::ago(m.written_unix)
            ),
        );
        if m.build_id != checkpoint::build_id() {
            self.progress.note(
                cfg,
                &format!(
                    "the checkpoint was written by another build ({}); from here on the job runs on this one's rounding",
                    &m.build_id[..m.build_id.len().min(12)]
                ),
            );
            state.other_builds.push(m.build_id.clone());
        }
        state
    }

    /// (Re)writes the job's event file from the rows it starts from (a checkpoint's, or
    /// none); a failure is said once and the job goes on without it.
    fn open_board(&mut self, t: &JobState) {
        match Board::open(self.dir, self.cfg.agent.kind(), &t.rows, self.wall_before) {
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

    /// Brings the state's wall clock to now (earlier runs included) and returns it.
    fn clock(&self, t: &mut JobState) -> f64 {
        t.wall_seconds = self.wall_before + self.started.elapsed().as_secs_f64();
        t.wall_seconds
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

    /// Writes a checkpoint of the job's state as of now.
    fn checkpoint(
        &self,
        t: &mut JobState,
        parts: &Parts,
    ) -> Result<checkpoint::Written, checkpoint::CheckpointError> {
        self.clock(t);
        checkpoint::write(&self.ckpt_dir, self.cfg, t, parts.agent.as_ref())
    }

    /// One more episode finished: count it (the job is no longer stalled), and checkpoint
    /// when one is due, except after the last episode of a phase (the test phase or the
    /// results come next, at once).
    fn finished_episode(&mut self, t: &mut JobState, parts: &Parts, last_ckpt: &mut Instant) {
        self.episodes_this_run += 1;
        t.stalled_runs = 0;
        let due = self
            .opts
            .checkpoint_every
            .is_some_and(|every| last_ckpt.elapsed() >= every);
        if due && !t.phase_done(self.cfg) {
            match self.checkpoint(t, parts) {
                Ok(_) => self.saved_at = Some(t.episodes_done()),
                Err(e) => self
                    .progress
                    .note(self.cfg, &format!("could not write the checkpoint: {e}")),
            }
            *last_ckpt = Instant::now();
        }
    }

    /// Writes again, from the job's state, the files of its folder that were deleted
    /// while it ran (the whole results folder removed, say), and says so: summary.json,
    /// written next, commits a job only with every file of it there.
    fn restore_missing(&mut self, t: &JobState) -> Result<(), JobError> {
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
            false => write_atomic(&self.dir.join("train.csv"), &results::train_csv(rows)),
        }
    }

    /// The training episodes left: `Ok(None)` when all are done (the test phase is then
    /// begun, on a fresh env), `Ok(Some(reason))` when a stop came first (the caller
    /// checkpoints), `Err((episode, message))` on failure. Flushes train.csv every 20 s.
    fn train(
        &mut self,
        t: &mut JobState,
        parts: &mut Parts,
    ) -> Result<Option<StopReason>, (Option<usize>, JobError)> {
        let cfg = self.cfg;
        // A resumed curve replaces whatever a killed run flushed after its checkpoint.
        self.write_train(&t.rows)
            .map_err(|e| (Some(t.episode()), e.into()))?;
        let mut returns: Vec<f64> = t.rows.iter().map(|r| r.ret).collect();
        let (mut last_flush, mut last_ckpt) = (Instant::now(), Instant::now());
        while !cfg.budget().reached(t.episode(), t.env_steps) {
            let ep = t.episode();
            if let Some(reason) = self.stop_now() {
                return Ok(Some(reason));
            }
            if let Err(e) = self.train_episode(t, parts, &mut returns) {
                let _ = self.write_train(&t.rows);
                return Err((Some(ep), e));
            }
            // Flush the curve now and then, so an interrupted job still shows how far it got.
            if last_flush.elapsed() > Duration::from_secs(20) {
                self.write_train(&t.rows)
                    .map_err(|e| (Some(ep), e.into()))?;
                last_flush = Instant::now();
            }
            self.finished_episode(t, parts, &mut last_ckpt);
        }
        self.write_train(&t.rows).map_err(|e| (None, e.into()))?;
        t.begin_tests(&JobStreams::of(cfg.seed, cfg.rng_streams));
        parts.env = self.maker.env(cfg).map_err(|e| (None, e))?;
        Ok(None)
    }

    /// One training episode, its row and its progress line.
    fn train_episode(
        &mut self,
        t: &mut JobState,
        parts: &mut Parts,
        returns: &mut Vec<f64>,
    ) -> Result<(), JobError> {
        let ep = t.episode();
        let agent = parts.agent.as_mut();
        // A step budget cuts the episode at its last step.
        let max_steps = self.cfg.budget().steps_left(t.env_steps);
        let stats = lent(parts.env.as_mut(), &mut t.env_rng, |env| {
            run_training_episode(env, agent, &mut t.rng, max_steps)
        })
        .map_err(JobError::TrainEpisode)?;
        t.env_steps += stats.length as u64;
        returns.push(stats.ret);
        let w = self.clock(t);
        t.rows.push(TrainRow {
            episode: ep,
            env_steps: t.env_steps,
            ret: stats.ret,
            length: stats.length,
            exploration: stats.exploration,
            loss: stats.loss,
            wall_seconds: w,
            mean_q: stats.mean_q,
            metrics: stats
                .metrics
                .iter()
                .map(|&(name, v)| (name.to_string(), v))
                .collect(),
        });
        if let Some(row) = t.rows.last() {
            self.log(|b| b.train_episode(row));
        }
        self.progress.episode_done(
            self.slot,
            self.cfg,
            &EpisodeEvent {
                phase: runner::Phase::Train,
                episode: ep,
                ret: stats.ret,
                moving_avg: moving_avg(returns, 100),
                steps_per_s: t.env_steps as f64 / w.max(1e-9),
            },
        );
        Ok(())
    }

    /// The greedy test episodes left (the test phase's own streams): `Ok(None)` when all
    /// are done, `Ok(Some(reason))` when a stop came first.
    fn test(
        &mut self,
        t: &mut JobState,
        parts: &mut Parts,
    ) -> Result<Option<StopReason>, JobError> {
        let cfg = self.cfg;
        let mut returns: Vec<f64> = t.test_rows().iter().map(|r| r.ret).collect();
        let (test_started, mut test_steps) = (Instant::now(), 0u64);
        let mut last_ckpt = Instant::now();
        loop {
            let Phase::Test(x) = &mut t.phase else {
                return Err(JobError::Internal("no test phase"));
            };
            let ep = x.rows.len();
            if ep >= cfg.test_episodes {
                return Ok(None);
            }
            if let Some(reason) = self.stop_now() {
                return Ok(Some(reason));
            }
            let agent = parts.agent.as_mut();
            let s = lent(parts.env.as_mut(), &mut x.env_rng, |env| {
                match crate::planted::weakened_test_episode(cfg.seed, ep) {
                    Some(mut r) => run_random_episode(env, None, &mut r),
                    None => run_episode(env, agent, false, None, &mut x.rng),
                }
            })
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
                    phase: runner::Phase::Test,
                    episode: ep,
                    ret: s.ret,
                    moving_avg: moving_avg(&returns, 100),
                    steps_per_s: test_steps as f64 / test_started.elapsed().as_secs_f64().max(1e-9),
                },
            );
            self.finished_episode(t, parts, &mut last_ckpt);
        }
    }

    /// Stopped on purpose: flush the curve, make sure a checkpoint holds the job's
    /// position, say how far it got. A run that finished no episode of the job counts the
    /// stall, and leaves the data of a checkpoint it resumed from as they are (only its
    /// manifest counts the stall).
    fn stopped(&self, t: &mut JobState, parts: &Parts, reason: StopReason) -> JobOutcome {
        let _ = self.write_train(&t.rows);
        let progressed = self.episodes_this_run > 0;
        if !progressed {
            t.stalled_runs += 1;
        }
        let saved = if !progressed && self.on_disk {
            checkpoint::mark_stalled(&self.ckpt_dir).map(|_| ())
        } else if self.saved_at == Some(t.episodes_done()) {
            Ok(())
        } else {
            self.checkpoint(t, parts).map(|_| ())
        };
        let (checkpoint, older_checkpoint) = match saved {
            Ok(()) => (true, None),
            Err(e) => {
                // The write leaves the previous checkpoint as it was: say which it is.
                let older = checkpoint::read_manifest(&self.ckpt_dir)
                    .ok()
                    .flatten()
                    .map(|m| m.position(self.cfg));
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
            of: match self.cfg.budget() {
                TrainBudget::Episodes(n) => n,
                // Not known before the budget is spent: at least one more while training.
                TrainBudget::Steps(_) if matches!(t.phase, Phase::Train) => t.episode() + 1,
                TrainBudget::Steps(_) => t.episode(),
            },
            test_episode: t.test_rows().len(),
            tests_of: self.cfg.test_episodes,
            checkpoint,
            older_checkpoint,
            stalled_runs: t.stalled_runs,
        }
    }
}

/// Writes test.csv, the weights and, last, summary.json.
fn finish_job(
    cfg: &JobConfig,
    dir: &Path,
    opts: &RunOptions,
    t: &JobState,
    agent: &dyn Agent,
    wall_seconds: f64,
) -> JobOutcome {
    let tests = t.test_rows();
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
        kind: Some(cfg.agent.kind()),
        seed: cfg.seed,
        train_episodes: t.episode(),
        env_steps: t.env_steps,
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
mod tests;
