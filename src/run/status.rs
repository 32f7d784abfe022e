//! `abq-bench status DIR`: what each job of a results folder is doing (done, running,
//! resumable, failed, not started) and what is left of the sweep, with the remaining
//! core-hours projected from the per-step times measured so far.
//!
//! The sweep's job list comes from `DIR/jobs.json`, which `run` writes (every job of
//! the experiment file, whatever `--only` selected), so jobs not yet started are listed.

use crate::results::{self, write_atomic, JobStatus, TrainRow};
use crate::run::checkpoint;
use crate::run::lock::{Holder, JobLock};
use crate::sweep::config::{JobConfig, TrainBudget};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;
use std::time::{SystemTime, UNIX_EPOCH};

/// File name of the sweep's job list in a results root.
pub const INDEX: &str = "jobs.json";

/// One job of the sweep's list.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IndexEntry {
    /// `env/algo/seed-k`.
    pub key: String,
    /// Env id.
    pub env: String,
    /// Algorithm name.
    pub algo: String,
    /// Seed.
    pub seed: u64,
    /// Training episodes (0 under a step budget).
    pub train_episodes: usize,
    /// Training env steps, when they are the budget.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub train_steps: Option<u64>,
    /// Test episodes.
    pub test_episodes: usize,
    /// Config hash.
    pub config_hash: String,
}

impl IndexEntry {
    /// What ends the job's training.
    fn budget(&self) -> TrainBudget {
        TrainBudget::of(self.train_episodes, self.train_steps)
    }
}

#[derive(Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Index {
    jobs: Vec<IndexEntry>,
}

/// Adds `jobs` to the root's job list (same key: the new entry wins).
pub fn record_jobs(root: &Path, jobs: &[JobConfig]) -> Result<(), results::ResultsError> {
    let path = root.join(INDEX);
    let mut index: Index = if path.exists() {
        results::read_json(&path).unwrap_or_default()
    } else {
        Index::default()
    };
    for j in jobs {
        let e = IndexEntry {
            key: j.key(),
            env: j.env.clone(),
            algo: j.algo.clone(),
            seed: j.seed,
            train_episodes: j.train_episodes,
            train_steps: j.train_steps,
            test_episodes: j.test_episodes,
            config_hash: j.hash(),
        };
        match index.jobs.iter_mut().find(|x| x.key == e.key) {
            Some(x) => *x = e,
            None => index.jobs.push(e),
        }
    }
    let json = serde_json::to_vec_pretty(&index).unwrap_or_default();
    write_atomic(&path, &json)
}

/// "3m 12s ago" for a Unix time.
pub fn ago(unix: u64) -> String {
    let now = SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map(|d| d.as_secs())
        .unwrap_or(0);
    format!("{} ago", duration(now.saturating_sub(unix) as f64))
}

/// "2h 05m", "3m 12s", "45s".
pub fn duration(secs: f64) -> String {
    let s = secs.max(0.0).round() as u64;
    match s {
        0..=59 => format!("{s}s"),
        60..=3599 => format!("{}m {:02}s", s / 60, s % 60),
        _ => format!("{}h {:02}m", s / 3600, (s % 3600) / 60),
    }
}

/// Where a job is.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "state", rename_all = "snake_case")]
pub enum JobState {
    /// summary.json written.
    Done {
        /// Mean test return.
        test_mean: f64,
        /// Wall seconds of the job.
        wall_seconds: f64,
    },
    /// A run holds its lock.
    Running {
        /// Training episodes done (train.csv rows flushed so far, or the checkpoint's count
        /// when it is ahead).
        episode: usize,
        /// Test episodes done, as far as the last checkpoint knows.
        test_episode: usize,
        /// Who runs it.
        holder: Option<Holder>,
    },
    /// Stopped with a checkpoint: the next run continues from it.
    Resumable {
        /// Training episodes in the checkpoint.
        episode: usize,
        /// Test episodes in the checkpoint (0 before the test phase).
        test_episode: usize,
        /// Env steps in the checkpoint.
        #[serde(skip)]
        env_steps: u64,
        /// When the checkpoint was written (Unix seconds).
        checkpoint_unix: u64,
    },
    /// failure.json written.
    Failed {
        /// Why.
        reason: String,
    },
    /// Started before but without a checkpoint the next run can use: it starts over.
    Interrupted {
        /// Training episodes that will be redone.
        episode: usize,
        /// Why a checkpoint that is there cannot be used (unreadable, or written by
        /// another build), when there is one.
        #[serde(skip_serializing_if = "Option::is_none")]
        unusable: Option<String>,
    },
    /// summary.json is there, but a file every run writes is not (the folder was damaged
    /// while or after the job ran): `run` runs the job again.
    Incomplete {
        /// The files missing.
        missing: Vec<String>,
    },
    /// Nothing yet.
    NotStarted,
}

/// One job's line.
#[derive(Debug, Clone, Serialize)]
pub struct JobLine {
    /// `env/algo/seed-k`.
    pub key: String,
    /// Training episodes of the job (0 under a step budget).
    pub train_episodes: usize,
    /// Training env steps of the job, when they are its budget.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub train_steps: Option<u64>,
    /// Training episodes done.
    pub episodes_done: usize,
    /// Test episodes of the job.
    pub test_episodes: usize,
    /// Env steps trained so far.
    pub env_steps: u64,
    /// Estimated env steps left, test episodes included (None: nothing measured for this
    /// env).
    pub steps_left: Option<u64>,
    /// Projected seconds left on one core, test episodes included (None: nothing
    /// measured).
    pub seconds_left: Option<f64>,
    /// Its state.
    #[serde(flatten)]
    pub state: JobState,
}

/// The whole folder.
#[derive(Debug, Clone, Serialize)]
pub struct StatusReport {
    /// The results root.
    pub dir: String,
    /// Every job.
    pub jobs: Vec<JobLine>,
    /// Training episodes done.
    pub episodes_done: usize,
    /// Training episodes in all.
    pub episodes_total: usize,
    /// Test episodes done.
    pub test_episodes_done: usize,
    /// Test episodes in all.
    pub test_episodes_total: usize,
    /// Env steps trained so far.
    pub env_steps_done: u64,
    /// Estimated env steps left (jobs with a measurement only).
    pub env_steps_left: u64,
    /// Projected core-hours left (jobs with a measurement only).
    pub core_hours_left: f64,
    /// Jobs whose remaining time could not be projected (no finished episode of their env).
    pub unprojected: usize,
    /// Jobs with a TensorBoard event file (`<job>/tb/`).
    pub tensorboard_jobs: usize,
}

/// How far a job's training got, and in what time: from train.csv or from the job's
/// checkpoint, whichever is further (train.csv is flushed only every 20 s, so a running
/// or killed job's checkpoint may be ahead of it).
struct Measured {
    episodes: usize,
    steps: u64,
    wall: f64,
}

impl Measured {
    fn of(rows: &[TrainRow], manifest: Option<&checkpoint::Manifest>) -> Option<Measured> {
        let csv = rows.last().map(|r| Measured {
            episodes: rows.len(),
            steps: r.env_steps,
            wall: r.wall_seconds,
        });
        let ckpt = manifest.filter(|m| m.episode > 0).map(|m| Measured {
            episodes: m.episode,
            steps: m.env_steps,
            wall: m.wall_seconds,
        });
        match (csv, ckpt) {
            (Some(c), Some(k)) if k.episodes > c.episodes => Some(k),
            (c, k) => c.or(k),
        }
    }
    fn steps(&self) -> u64 {
        self.steps
    }
    fn wall(&self) -> f64 {
        self.wall
    }
}

/// Reads the state of every job under `dir` (checkpoints under `checkpoint_dir` when
/// given, else inside the job folders).
pub fn status(
    dir: &Path,
    checkpoint_dir: Option<&Path>,
) -> Result<StatusReport, results::ResultsError> {
    let index_path = dir.join(INDEX);
    let mut entries: Vec<IndexEntry> = if index_path.exists() {
        results::read_json::<Index>(&index_path)?.jobs
    } else {
        Vec::new()
    };
    // Job folders not in the index (older runs) are listed from their config.yaml.
    if let Ok(found) = results::scan(dir) {
        for j in found {
            let key = j.key().to_string();
            if entries.iter().any(|e| e.key == key) {
                continue;
            }
            let cfg: Option<JobConfig> = crate::fsafe::read_to_string(&j.dir.join("config.yaml"))
                .ok()
                .and_then(|t| serde_yaml::from_str(&t).ok());
            // Without config.yaml a summary still says what the job was (and the job is
            // listed as incomplete).
            let (train_episodes, train_steps, test_episodes, config_hash) = match (cfg, &j.status) {
                (Some(cfg), _) => (
                    cfg.train_episodes,
                    cfg.train_steps,
                    cfg.test_episodes,
                    cfg.hash(),
                ),
                (None, JobStatus::Done(s)) => (
                    s.train_episodes,
                    None,
                    s.test_returns.len(),
                    s.config_hash.clone(),
                ),
                (None, _) => continue,
            };
            entries.push(IndexEntry {
                key,
                env: j.env,
                algo: j.algo,
                seed: j.seed,
                train_episodes,
                train_steps,
                test_episodes,
                config_hash,
            });
        }
    } else if entries.is_empty() {
        return Err(results::ResultsError::Empty {
            path: dir.display().to_string(),
        });
    }
    let mut states = Vec::new();
    let mut measured: Vec<Option<Measured>> = Vec::new();
    for e in &entries {
        let jd = results::job_dir(dir, &e.env, &e.algo, e.seed);
        let rows: Vec<TrainRow> =
            results::read_train_csv(&jd.join("train.csv")).unwrap_or_default();
        let ckpt = checkpoint::place(
            &jd,
            checkpoint_dir,
            (&e.env, &e.algo, e.seed),
            &e.config_hash,
        )
        .resolve(&e.key, &e.config_hash);
        let read = checkpoint::read_manifest(&ckpt);
        let m = Measured::of(&rows, read.as_ref().ok().and_then(Option::as_ref));
        let state = job_state(&jd, read, m.as_ref().map_or(0, |m| m.episodes))?;
        measured.push(m);
        states.push(state);
    }
    Ok(project(dir, &entries, states, measured))
}

/// A job's state from its folder and its checkpoint's manifest; `rows`: the training
/// episodes known done (train.csv or the checkpoint, whichever is further).
fn job_state(
    jd: &Path,
    read: Result<Option<checkpoint::Manifest>, checkpoint::CheckpointError>,
    rows: usize,
) -> Result<JobState, results::ResultsError> {
    // What `run` would refuse, and so start over from (it says why when it does).
    let unusable = match &read {
        Err(e) => Some(format!("checkpoint unusable ({e})")),
        Ok(Some(m)) if m.build_id != checkpoint::build_id() => Some(format!(
            "checkpoint at episode {} written by another build ({}, this is {})",
            m.episode,
            short_id(&m.build_id),
            short_id(checkpoint::build_id())
        )),
        Ok(_) => None,
    };
    let manifest = read.ok().flatten();
    if let Some(holder) = JobLock::holder(jd) {
        return Ok(JobState::Running {
            episode: manifest
                .as_ref()
                .filter(|m| m.test.is_some())
                .map_or(rows, |m| m.episode.max(rows)),
            test_episode: manifest
                .as_ref()
                .and_then(|m| m.test.as_ref())
                .map_or(0, |t| t.episode),
            holder,
        });
    }
    let missing = results::missing_run_files(jd);
    Ok(match results::job_status(jd)? {
        JobStatus::Done(_) if !missing.is_empty() => JobState::Incomplete {
            missing: missing.into_iter().map(str::to_string).collect(),
        },
        JobStatus::Done(s) => JobState::Done {
            test_mean: s.test_mean,
            wall_seconds: s.wall_seconds,
        },
        JobStatus::Failed(f) => JobState::Failed { reason: f.error },
        JobStatus::Unfinished => match manifest {
            Some(m) if unusable.is_some() => JobState::Interrupted {
                episode: rows.max(m.episode),
                unusable,
            },
            _ if unusable.is_some() => JobState::Interrupted {
                episode: rows,
                unusable,
            },
            Some(m) => JobState::Resumable {
                episode: m.episode,
                test_episode: m.test.as_ref().map_or(0, |t| t.episode),
                env_steps: m.env_steps,
                checkpoint_unix: m.written_unix,
            },
            _ if rows > 0 => JobState::Interrupted {
                episode: rows,
                unusable: None,
            },
            _ => JobState::NotStarted,
        },
    })
}

/// The first 12 characters of a build id.
fn short_id(id: &str) -> &str {
    id.get(..12).unwrap_or(id)
}

/// Seconds per env step and steps per episode, per (env, algo) and per env.
fn project(
    dir: &Path,
    entries: &[IndexEntry],
    states: Vec<JobState>,
    measured: Vec<Option<Measured>>,
) -> StatusReport {
    let mut by_algo: BTreeMap<(&str, &str), (f64, u64, usize)> = BTreeMap::new();
    let mut by_env: BTreeMap<&str, (f64, u64, usize)> = BTreeMap::new();
    for (e, m) in entries.iter().zip(&measured) {
        let Some(m) = m else { continue };
        for acc in [
            by_algo
                .entry((e.env.as_str(), e.algo.as_str()))
                .or_default(),
            by_env.entry(e.env.as_str()).or_default(),
        ] {
            acc.0 += m.wall();
            acc.1 += m.steps();
            acc.2 += m.episodes;
        }
    }
    let rate = |e: &IndexEntry| -> Option<(f64, f64)> {
        let (w, s, n) = by_algo
            .get(&(e.env.as_str(), e.algo.as_str()))
            .or_else(|| by_env.get(e.env.as_str()))
            .copied()?;
        (s > 0 && n > 0).then(|| (w / s as f64, s as f64 / n as f64))
    };
    let mut report = StatusReport {
        dir: dir.display().to_string(),
        jobs: Vec::new(),
        episodes_done: 0,
        episodes_total: 0,
        test_episodes_done: 0,
        test_episodes_total: 0,
        env_steps_done: 0,
        env_steps_left: 0,
        core_hours_left: 0.0,
        unprojected: 0,
        tensorboard_jobs: 0,
    };
    for ((e, state), m) in entries.iter().zip(states).zip(measured) {
        // The checkpoint's own step count: train.csv is flushed only now and then, so
        // after a kill -9 it may hold fewer rows than the checkpoint.
        let (done_eps, done_tests, steps) = match &state {
            JobState::Done { .. } => (
                m.as_ref().map_or(e.train_episodes, |m| m.episodes),
                e.test_episodes,
                m.as_ref().map_or(0, |m| m.steps()),
            ),
            JobState::Resumable {
                episode,
                test_episode,
                env_steps,
                ..
            } => (*episode, *test_episode, *env_steps),
            JobState::Running {
                episode,
                test_episode,
                ..
            } => (*episode, *test_episode, m.as_ref().map_or(0, |m| m.steps())),
            _ => (0, 0, 0),
        };
        let left_tests = e.test_episodes.saturating_sub(done_tests);
        let done = matches!(state, JobState::Done { .. });
        // Training steps left: a step budget says, an episode budget is projected at the
        // measured steps per episode. Test episodes are projected at the training rate per
        // step: an upper bound, as they make no updates.
        let nothing_left = done || (e.budget().reached(done_eps, steps) && left_tests == 0);
        let (steps_left, seconds_left) = match (e.budget(), rate(e)) {
            _ if nothing_left => (Some(0), Some(0.0)),
            (budget, Some((sps, len))) => {
                let s = match budget {
                    TrainBudget::Episodes(n) => {
                        (n.saturating_sub(done_eps) as f64 * len).round() as u64
                    }
                    TrainBudget::Steps(n) => n.saturating_sub(steps),
                };
                let t = (left_tests as f64 * len).round() as u64;
                (Some(s + t), Some((s + t) as f64 * sps))
            }
            (_, None) => (None, None),
        };
        report.episodes_done += done_eps;
        report.episodes_total += match e.budget() {
            TrainBudget::Episodes(n) => n,
            // Not known before the run: the episodes done count once done.
            TrainBudget::Steps(_) => done_eps,
        };
        report.test_episodes_done += done_tests;
        report.test_episodes_total += e.test_episodes;
        report.env_steps_done += steps;
        match (steps_left, seconds_left) {
            (Some(s), Some(t)) => {
                report.env_steps_left += s;
                report.core_hours_left += t / 3600.0;
            }
            _ => report.unprojected += 1,
        }
        let jd = results::job_dir(dir, &e.env, &e.algo, e.seed);
        if jd
            .join(crate::run::tensorboard::DIR)
            .join(crate::run::tensorboard::FILE)
            .is_file()
        {
            report.tensorboard_jobs += 1;
        }
        report.jobs.push(JobLine {
            key: e.key.clone(),
            train_episodes: e.train_episodes,
            train_steps: e.train_steps,
            episodes_done: done_eps,
            test_episodes: e.test_episodes,
            env_steps: steps,
            steps_left,
            seconds_left,
            state,
        });
    }
    report
}

impl StatusReport {
    /// The table `abq-bench status` prints.
    pub fn render(&self) -> String {
        let mut out = String::new();
        let w = self
            .jobs
            .iter()
            .map(|j| j.key.len())
            .max()
            .unwrap_or(3)
            .max(3);
        out.push_str(&format!(
            "{:<w$}  {:<11}  {:>13}  {:>9}  {:>10}  detail\n",
            "job", "state", "episodes", "tests", "left"
        ));
        for j in &self.jobs {
            let (name, eps, tests, detail) = match &j.state {
                JobState::Done {
                    test_mean,
                    wall_seconds,
                } => (
                    "done",
                    j.train_episodes,
                    j.test_episodes,
                    format!("test mean {test_mean:.1}, {}", duration(*wall_seconds)),
                ),
                JobState::Running {
                    episode,
                    test_episode,
                    holder,
                } => (
                    "running",
                    *episode,
                    *test_episode,
                    holder
                        .as_ref()
                        .map_or("by another process".into(), |h| format!("by {h}")),
                ),
                JobState::Resumable {
                    episode,
                    test_episode,
                    checkpoint_unix,
                    ..
                } => (
                    "resumable",
                    *episode,
                    *test_episode,
                    format!("checkpoint written {}", ago(*checkpoint_unix)),
                ),
                JobState::Failed { reason } => ("failed", 0, 0, reason.clone()),
                JobState::Interrupted { episode, unusable } => (
                    "restart",
                    *episode,
                    0,
                    match unusable {
                        Some(why) => format!("{why}: starts over"),
                        None => "interrupted without a checkpoint: starts over".into(),
                    },
                ),
                JobState::Incomplete { missing } => (
                    "incomplete",
                    0,
                    0,
                    format!(
                        "summary.json without {}: the next run runs it again",
                        missing.join(", ")
                    ),
                ),
                JobState::NotStarted => ("not started", 0, 0, String::new()),
            };
            let left = j.seconds_left.map_or("?".into(), duration);
            // A step budget: the episodes so far, then the steps against the budget.
            let (eps, of, detail) = match j.train_steps {
                None => (eps, j.train_episodes.to_string(), detail),
                Some(n) => (
                    eps,
                    "-".to_string(),
                    format!("{} of {n} env steps; {detail}", j.env_steps),
                ),
            };
            out.push_str(&format!(
                "{:<w$}  {:<11}  {:>6}/{:<6}  {:>4}/{:<4}  {:>10}  {detail}\n",
                j.key, name, eps, of, tests, j.test_episodes, left
            ));
        }
        let count = |f: fn(&JobState) -> bool| self.jobs.iter().filter(|j| f(&j.state)).count();
        out.push_str(&format!(
            "\n{} jobs: {} done, {} running, {} resumable, {} failed, {} to (re)start\n",
            self.jobs.len(),
            count(|s| matches!(s, JobState::Done { .. })),
            count(|s| matches!(s, JobState::Running { .. })),
            count(|s| matches!(s, JobState::Resumable { .. })),
            count(|s| matches!(s, JobState::Failed { .. })),
            count(|s| matches!(
                s,
                JobState::NotStarted | JobState::Interrupted { .. } | JobState::Incomplete { .. }
            )),
        ));
        out.push_str(&format!(
            "training episodes: {} of {} done; test episodes: {} of {} done; env steps: {} done, about {} left\n",
            self.episodes_done,
            self.episodes_total,
            self.test_episodes_done,
            self.test_episodes_total,
            self.env_steps_done,
            self.env_steps_left
        ));
        out.push_str(&format!(
            "projected: {:.2} core-hours left (from the seconds per env step measured so far, test steps at the training rate{})\n",
            self.core_hours_left,
            if self.unprojected > 0 {
                format!(
                    "; {} jobs of envs not measured yet are not counted",
                    self.unprojected
                )
            } else {
                String::new()
            }
        ));
        if self.tensorboard_jobs > 0 {
            out.push_str(&format!(
                "TensorBoard: {} jobs write <job>/tb/; watch them with `tensorboard --logdir {}`\n",
                self.tensorboard_jobs, self.dir
            ));
        }
        out
    }
}
