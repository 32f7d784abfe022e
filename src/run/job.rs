//! One job: the paper's Algorithm 1 for its training episodes, then its greedy test
//! episodes, as a state machine that stops at episode boundaries into a checkpoint and
//! resumes from one; its result files, `summary.json` last.

use crate::agent::{make_agent, Agent};
use crate::env::{self, Env};
use crate::results::{self, mean_std, write_atomic, Failure, Summary, TestRow, TrainRow};
use crate::rng::JobStreams;
use crate::run::checkpoint;
use crate::run::lock::LockError;
use crate::run::plan::RunOptions;
use crate::run::rollout::{run_episode, run_random_episode, RolloutError};
use crate::run::runner::{
    stop_before_episode, EpisodeEvent, JobOutcome, Phase, Progress, StopReason, StopSignal,
};
use crate::run::tensorboard::Board;
use crate::sweep::config::JobConfig;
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
pub(super) fn run_job(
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
        kind: Some(cfg.agent.kind()),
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
