//! The plan of a sweep: how to run ([`RunOptions`]), and what each job's folder says
//! about it (done with the same config, incomplete, or another config's: refused).

use crate::env::ModelSource;
use crate::results::{self, job_dir, JobStatus, Summary};
use crate::sweep::config::JobConfig;
use std::path::PathBuf;
use std::time::Duration;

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
